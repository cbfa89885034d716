# The MPNet network of the `traps3d` model (point3d in the traps3d family). Train with:
#   mnp-drake train --data data/traps3d --config training/configs/traps3d_mpnet.yaml --out runs/traps3d_mpnet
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
