# The MNP network of the shipped `point3d` model. Train with:
#   mnp-drake train --data data/point3d --config training/configs/point3d_mnp.yaml --out runs/point3d_mnp
kind: mnp
preset: small
epochs: 40
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.001
validation_fraction: 0.1
patience: 12
blocked_only: true
point_frequencies: 6
occupancy_weight: 1.0
occupancy_points: 2048
occupancy_batch: 256
seed: 0
threads: 1
