# Pilot (docs/learning.md, "The multimodality study on 5,000 states"): the shipped point2d recipe (point2d_mnp_train_cspace.yaml)
# with the mode objective (mode_weight: the mixture weight on modes whose edge the configuration-space head predicts
# colliding). Rebuild with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train_modes.yaml --out runs/point2d_modes
kind: mnp
preset: small
epochs: 45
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
threads: 2
cspace_weight: 1.0
cspace_points: 4096
cspace_batch: 256
mode_weight: 1.0
mode_edge_points: 4
mode_batch: 64
