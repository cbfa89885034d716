# Pilot: the point2d MPNet on the same padded paths and blocked-state tuples as point2d_mnp_train_padded.yaml. Rebuild with:
#   mnp-drake train --data runs/point2d_padded --config training/configs/point2d_mpnet_train_padded.yaml --out runs/point2d_mpnet_padded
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
