# Pilot: the point2d MNP by the NLL alone (Fourier point features, no occupancy objective). Rebuild with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train_nll_only.yaml --out runs/point2d_mnp_nll
kind: mnp
preset: small
epochs: 30
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.001
validation_fraction: 0.1
patience: 8
point_frequencies: 6
occupancy_weight: 0.0
occupancy_points: 2048
occupancy_batch: 256
seed: 0
threads: 1
