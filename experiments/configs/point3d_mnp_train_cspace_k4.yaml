# Pilot: the point3d recipe with the configuration-space objective (point3d_mnp_train_cspace.yaml) with 4 mixture components, not the
# small preset's 20, as point2d ships since the twenty-first stop: does the planner then read the cloud more?
#   mnp-drake train --data data/point3d --config training/configs/point3d_mnp_train_cspace_k4.yaml --out runs/point3d_mnp_train_cspace_k4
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
cspace_weight: 1.0
cspace_points: 4096
cspace_batch: 256
num_components: 4
