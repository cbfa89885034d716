# Training of the point2d MPNet shipped until the twenty-eighth stop, on data/point2d (the same 900 x 40 expert paths and the same
# blocked-state tuples as MNP). Rebuild with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mpnet_train.yaml --out runs/point2d_mpnet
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
