# The MNP network of the shipped `panda_mbm` model. Train with:
#   mnp-drake train --data data/panda_mbm data/panda_mbm_envs20_200 --config training/configs/panda_mbm_mnp.yaml --out runs/panda_mbm_mnp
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
