# The MPNet network of the shipped `link3` model. Train with:
#   mnp-drake train --data data/link3 --config training/configs/link3_mpnet.yaml --out runs/link3_mpnet
kind: mpnet
preset: small
epochs: 20
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.001
validation_fraction: 0.1
patience: 6
blocked_only: true
seed: 0
threads: 1
