# The MNP network of the `traps2d_wide` model (rigid2d in the traps2d_wide family). Train with:
#   mnp-drake train --data data/traps2d_wide --config training/configs/traps2d_wide_mnp.yaml --out runs/traps2d_wide_mnp
kind: mnp
preset: small
epochs: 60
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
cspace_weight: 1.0
cspace_points: 4096
cspace_batch: 256
num_components: 4
