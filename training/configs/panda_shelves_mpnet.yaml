# The MPNet network of the shipped `panda_shelves` model. Train with:
#   mnp-drake train --data data/panda_shelves --config training/configs/panda_shelves_mpnet.yaml --out runs/panda_shelves_mpnet
kind: mpnet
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
