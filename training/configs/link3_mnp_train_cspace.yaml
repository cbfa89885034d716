# Training of the shipped link3 MNP model: the first round-2 recipe (link3_mnp_train.yaml) with the encoder's
# configuration-space objective: a head predicts from [Z, configuration] whether the arm collides there, 4096
# labelled configurations per environment, uniform in the joint limits; the planner screens its candidates
# with the head. Rebuild with:
#   mnp-drake train --data data/link3 --config training/configs/link3_mnp_train_cspace.yaml --out runs/link3_cspace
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
seed: 0
threads: 1
