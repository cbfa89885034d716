# Training of the shipped point2d mnp model. Rebuild with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train.yaml --out runs/point2d_mnp
kind: mnp
preset: small
epochs: 60
envs_per_batch: 4
tuples_per_env: 128
learning_rate: 0.001
validation_fraction: 0.1
patience: 12
max_step: 5.0
seed: 0
threads: 1
