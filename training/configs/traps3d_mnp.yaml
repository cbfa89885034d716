# The MNP network of the `traps3d` model (point3d in the traps3d family). Train with:
#   mnp-drake train --data data/traps3d --config training/configs/traps3d_mnp.yaml --out runs/traps3d_mnp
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
