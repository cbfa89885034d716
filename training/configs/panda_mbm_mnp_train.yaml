# Training of the panda_mbm MNP model (data/panda_mbm and data/panda_mbm_envs20_200: simplified RRT-Connect
# paths to grasp goals in 200 of the family's seen environments; the paper's tuples: consecutive waypoints, both
# directions, of blocked states only), with point2d's recipe: Fourier features of the points and the occupancy
# objective for the encoder; 60 epochs as panda_cubes' (chosen there by held-out NLL). Train and ship with:
#   mnp-drake train --data data/panda_mbm data/panda_mbm_envs20_200 --config training/configs/panda_mbm_mnp_train.yaml --out runs/panda_mbm_mnp
#   mnp-drake publish --run runs/panda_mbm_mnp --name panda_mbm --mpnet-run runs/panda_mbm_mpnet --eval-envs 30 --tune-envs 10 --robots-dir robots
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
