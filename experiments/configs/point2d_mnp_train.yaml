# Training of the point2d MNP model shipped before the configuration-space objective (point2d_mnp_train_cspace.yaml)
# on data/point2d (900 x 40 converged BIT* paths; the paper's tuples: consecutive waypoints, both directions, of
# blocked states only: each path's last straight segment, where the target is the goal itself and the planner
# never asks the network, is left out). The encoder gets Fourier features of the points and the occupancy
# objective (without them Z is nearly the same in every environment).
# 60 epochs (35 min on one thread beside other jobs); the held-out NLL was still falling at 30. Rebuild with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train.yaml --out runs/point2d_mnp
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
