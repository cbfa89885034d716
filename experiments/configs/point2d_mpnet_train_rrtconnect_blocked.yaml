# The shipped MPNet's recipe (point2d_mpnet_train.yaml) on RRT-Connect's paths with the blocked queries' paths beside
# them, the MPNet the blocked-query MNP stages are compared against (the paper trains both on the same paths):
#   mnp-drake train --data data/point2d_rrtconnect data/point2d_blocked_rrtconnect --config training/configs/point2d_mpnet_train_rrtconnect_blocked.yaml --out RUN
# Result (docs/learning.md, the twenty-seventh stop): 3.7 min beside another run. Not shipped.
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
