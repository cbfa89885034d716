# Pilot: the point2d MPNet on the same short-step tuples as point2d_mnp_train_steps2m.yaml. Rebuild with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mpnet_train_steps2m.yaml --out runs/point2d_mpnet_step2
kind: mpnet
preset: small
epochs: 4
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.001
validation_fraction: 0.1
patience: 6
max_step: 2.0
seed: 0
threads: 1
