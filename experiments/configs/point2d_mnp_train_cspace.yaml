# The point2d MNP model shipped until the twenty-first stop (now the base of the pilots with fewer components,
# point2d_mnp_train_cspace_k4.yaml, the shipped one's first stage): the point2d recipe (point2d_mnp_train.yaml) with the encoder's configuration-space
# objective, as link2, link3 and rigid2d ship it: a head predicts from [Z, configuration] whether the robot collides
# there, 4096 labelled configurations per environment, uniform in the limits; the planner screens its candidates
# with the head. Shipped once publish tuned the candidate order by edge checks (README, "The tuner weighs edge
# checks"). Run and ship with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train_cspace.yaml --out runs/point2d_cspace
#   mnp-drake publish --run runs/point2d_cspace --name point2d --mpnet-run runs/point2d_mpnet --eval-envs 20 --tune-envs 10 --robots-dir robots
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
