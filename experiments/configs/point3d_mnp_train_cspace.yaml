# The point3d recipe (point3d_mnp_train.yaml) with the encoder's configuration-space objective, as link2 and link3 ship it:
# a head predicts from [Z, configuration] whether the robot collides there, 4096 labelled configurations per
# environment, uniform in the limits; the planner screens its candidates with the head. Run with:
#   mnp-drake train --data data/point3d --config training/configs/point3d_mnp_train_cspace.yaml --out runs/point3d_cspace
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
