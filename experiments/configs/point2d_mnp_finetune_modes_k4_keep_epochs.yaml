# Study: does the two-sided share of the shipped point2d model move from epoch to epoch as the paper-width pilots'
# did, and does choosing the epoch by the multimodality study on the held-out (validation) environments of the seen
# split carry over to the unseen ones? The shipped fine-tuning recipe (point2d_mnp_finetune_modes_k4.yaml) continued
# from the shipped model for 12 more epochs, every epoch's weights kept (keep_epochs). Run and score with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_finetune_modes_k4_keep_epochs.yaml --out runs/point2d_finetune_keep
#   python scripts/select_epoch.py runs/point2d_finetune_keep --data data/point2d
# Result (docs/results/epoch_selection/): over the 12 epochs the held-out share falls from 38 % to 28 % at a ratio of
# 0.52-0.59; no epoch beats the shipped one.
kind: mnp
preset: small
epochs: 12
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.0003
validation_fraction: 0.1
patience: 12
blocked_only: true
point_frequencies: 6
occupancy_weight: 1.0
occupancy_points: 2048
occupancy_batch: 256
seed: 0
threads: 1
cspace_weight: 1.0
cspace_points: 4096
cspace_batch: 256
mode_weight: 1.0
mode_edge_points: 16
mode_batch: 64
mode_cross_entropy: true
init_from: point2d
num_components: 4
keep_epochs: true
