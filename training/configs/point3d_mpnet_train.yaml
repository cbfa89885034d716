# Training of the shipped point3d mpnet model. Rebuild with:
#   mnp-drake train --data data/point3d --config training/configs/point3d_mpnet_train.yaml --out runs/point3d_mpnet
kind: mpnet
preset: small
epochs: 60
envs_per_batch: 4
tuples_per_env: 128
learning_rate: 0.001
validation_fraction: 0.1
patience: 12
max_step: 6.0
seed: 0
threads: 1
