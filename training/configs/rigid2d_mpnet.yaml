# The MPNet network of the shipped `rigid2d` model. Train with:
#   mnp-drake train --data data/rigid2d --config training/configs/rigid2d_mpnet.yaml --out runs/rigid2d_mpnet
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
