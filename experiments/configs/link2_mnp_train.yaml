# Training of the first round-2 link2 MNP model (shipped until link2_mnp_train_cspace.yaml replaced it) on
# data/link2 (900 x 20 converged BIT* paths; the paper's tuples: consecutive waypoints, both directions, of
# blocked states only), with point2d's recipe: Fourier features of the points and the occupancy objective for
# the encoder. Rebuild with:
#   mnp-drake train --data data/link2 --config training/configs/link2_mnp_train.yaml --out runs/link2_mnp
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
