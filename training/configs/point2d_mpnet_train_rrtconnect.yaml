# MPNet trained as the shipped point2d MPNet, on data/point2d_rrtconnect (RRT-Connect's 900 x 40 paths): the MPNet
# the multimodality study compares a model trained on that data against. Rebuild with:
#   mnp-drake train --data data/point2d_rrtconnect --config training/configs/point2d_mpnet_train_rrtconnect.yaml --out runs/point2d_rrtconnect_mpnet
# Result: 55.8 % of its next configurations collide on the unseen study's states (the MPNet from BIT*'s paths: 59.5 %).
# Shipped as robots/point2d/mpnet_simple2d.pt since the twenty-eighth stop, beside the model of
# point2d_mnp_finetune_modes_k4_rrtconnect_keep_sides_sigma_w1.yaml.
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
