# Training of the point2d MNP model on data/point2d (900 x 40 converged BIT* paths; the paper's tuples: consecutive
# waypoints, both directions). The encoder gets Fourier features of the points and the occupancy objective
# (DESIGN.md round 2: without them Z is nearly the same in every environment). Rebuild with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train.yaml --out runs/point2d_mnp
kind: mnp
preset: small
epochs: 30
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.001
validation_fraction: 0.1
patience: 8
point_frequencies: 6
occupancy_weight: 1.0
occupancy_points: 2048
occupancy_batch: 256
seed: 0
threads: 1
