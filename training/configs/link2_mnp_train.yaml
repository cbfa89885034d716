# Training of the shipped link2 mnp model. Rebuild with:
#   mnp-drake train --data data/link2 --config training/configs/link2_mnp_train.yaml --out runs/link2_mnp
kind: mnp
preset: small
epochs: 60
envs_per_batch: 4
tuples_per_env: 128
learning_rate: 0.001
validation_fraction: 0.1
patience: 12
max_step: 4.0
seed: 0
threads: 1
