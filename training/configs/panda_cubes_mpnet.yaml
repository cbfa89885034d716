# The MPNet network of the shipped `panda_cubes` model. Train with:
#   mnp-drake train --data data/panda_cubes --config training/configs/panda_cubes_mpnet.yaml --out runs/panda_cubes_mpnet
kind: mpnet
preset: small
epochs: 30
envs_per_batch: 4
tuples_per_env: 128
learning_rate: 0.001
validation_fraction: 0.1
patience: 8
blocked_only: true
seed: 0
threads: 1
