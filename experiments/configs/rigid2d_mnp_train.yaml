# Training of the shipped rigid2d MNP model on data/rigid2d (900 x 40 converged BIT* paths; the paper's tuples:
# consecutive waypoints, both directions, of blocked states only, as point2d). The encoder gets Fourier features
# of the points and the occupancy objective, as point2d's. Rebuild with:
#   mnp-drake train --data data/rigid2d --config training/configs/rigid2d_mnp_train.yaml --out runs/rigid2d_mnp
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
