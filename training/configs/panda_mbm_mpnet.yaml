# The MPNet network of the shipped `panda_mbm` model. Train with:
#   mnp-drake train --data data/panda_mbm data/panda_mbm_envs20_200 --config training/configs/panda_mbm_mpnet.yaml --out runs/panda_mbm_mpnet
kind: mpnet
preset: small
epochs: 30
envs_per_batch: 4
tuples_per_env: 128
learning_rate: 0.001
validation_fraction: 0.1
patience: 8
blocked_only: true
seed: 0
threads: 1
