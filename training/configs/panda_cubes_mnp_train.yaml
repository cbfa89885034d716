# Training of the shipped panda_cubes mnp model. Rebuild with:
#   mnp-drake train --data data/panda_cubes --config training/configs/panda_cubes_mnp_train.yaml --out runs/panda_cubes_mnp
kind: mnp
preset: small
epochs: 60
envs_per_batch: 4
tuples_per_env: 128
learning_rate: 0.001
validation_fraction: 0.1
patience: 12
max_step: 1.0
seed: 0
threads: 1
