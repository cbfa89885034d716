# Pilot: the shipped link2 recipe (link2_mnp_train_cspace.yaml) with the mode objective scored by the configuration-space
# head's cross-entropy (as point2d_mnp_train_modes_cross_entropy.yaml), to see whether it makes the planning net read
# the scene more (the cloud swap). Rebuild with:
#   mnp-drake train --data data/link2 --config training/configs/link2_mnp_train_modes.yaml --out runs/link2_modes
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
cspace_weight: 1.0
cspace_points: 4096
cspace_batch: 256
mode_weight: 1.0
mode_edge_points: 4
mode_batch: 64
mode_cross_entropy: true
seed: 0
threads: 1
