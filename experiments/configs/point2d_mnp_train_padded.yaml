# Pilot: the point2d MNP on the padded expert's paths (point2d_padded_data.yaml), the blocked-state recipe of
# point2d_mnp_train.yaml at 30 epochs (4 min). Rebuild with:
#   mnp-drake train --data runs/point2d_padded --config training/configs/point2d_mnp_train_padded.yaml --out runs/point2d_mnp_padded
kind: mnp
preset: small
epochs: 30
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.001
validation_fraction: 0.1
patience: 8
blocked_only: true
point_frequencies: 6
occupancy_weight: 1.0
occupancy_points: 2048
occupancy_batch: 256
seed: 0
threads: 1
