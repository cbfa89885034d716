# The MPNet network of the `traps2d_wide` model (rigid2d in the traps2d_wide family). Train with:
#   mnp-drake train --data data/traps2d_wide --config training/configs/traps2d_wide_mpnet.yaml --out runs/traps2d_wide_mpnet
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
