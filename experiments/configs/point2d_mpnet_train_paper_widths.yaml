# Pilot: the point2d MPNet at the paper's widths (MPNet's own), on the blocked-state tuples of point2d_mpnet_train.yaml (18 min). Rebuild with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mpnet_train_paper_widths.yaml --out runs/point2d_mpnet_paper
kind: mpnet
preset: paper
epochs: 20
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.001
validation_fraction: 0.1
patience: 6
blocked_only: true
seed: 0
threads: 1
