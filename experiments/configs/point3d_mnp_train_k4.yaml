# Pilot: the shipped point3d recipe (point3d_mnp_train.yaml) with 4 mixture components, not the small preset's 20, as point2d
# ships since the twenty-first stop (point2d_mnp_train_cspace_k4.yaml): does the planner then read the cloud more?
#   mnp-drake train --data data/point3d --config training/configs/point3d_mnp_train_k4.yaml --out runs/point3d_mnp_train_k4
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
num_components: 4
