# Training of the shipped panda_cubes MNP model on the mesh Panda's data (data/panda_cubes and, where made,
# data/panda_cubes_seed1: converged BIT* paths in the family's 10 seen environments; the paper's tuples:
# consecutive waypoints, both directions, of blocked states only), with point2d's recipe: Fourier features of
# the points and the occupancy objective for the encoder. Rebuild with:
#   mnp-drake train --data data/panda_cubes data/panda_cubes_seed1 --config training/configs/panda_cubes_mnp_train.yaml --out runs/panda_cubes_mnp
kind: mnp
preset: small
epochs: 60
envs_per_batch: 4
tuples_per_env: 128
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
