# Pilot (docs/learning.md): the point2d MNP on data/point2d with the expert paths
# resampled into steps of at most 2 m. Rebuild with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train_steps2m.yaml --out runs/point2d_mnp_step2
kind: mnp
preset: small
epochs: 8
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.001
validation_fraction: 0.1
patience: 8
max_step: 2.0
point_frequencies: 6
occupancy_weight: 1.0
occupancy_points: 2048
occupancy_batch: 256
seed: 0
threads: 1
