# The MPNet network of the shipped `link2` model. Train with:
#   mnp-drake train --data data/link2 --config training/configs/link2_mpnet.yaml --out runs/link2_mpnet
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
