# Pilot: the expert paths resampled into steps of at most 2 m, every tuple (point2d_mnp_train_steps2m.yaml), with the
# configuration-space head and the mode objective scored by its cross-entropy (point2d_mnp_train_modes_cross_entropy.yaml),
# 8 epochs. Rebuild with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train_steps2m_modes.yaml --out runs/point2d_mnp_step2_modes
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
cspace_weight: 1.0
cspace_points: 4096
cspace_batch: 256
mode_weight: 1.0
mode_edge_points: 4
mode_batch: 64
mode_cross_entropy: true
