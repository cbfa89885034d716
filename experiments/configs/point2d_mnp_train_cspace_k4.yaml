# Pilot: the shipped point2d recipe (point2d_mnp_train_cspace.yaml) with 4 mixture components, not the small preset's 20.
# In the test's two-scene task, four components for two gaps let the NLL end in a scene-blind mixture (the same
# weight on each gap in every scene) in three of six seeds, two components in none of ten: does a small K make the
# point2d mixture follow the scene and put its modes on both sides of a block?
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train_cspace_k4.yaml --out runs/point2d_cspace_k4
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
