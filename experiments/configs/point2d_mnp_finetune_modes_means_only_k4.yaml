# Study: the shipped point2d fine-tuning stage (point2d_mnp_finetune_modes_k4.yaml) with the mode objective moving the
# modes alone (mode_means_only): a colliding mode is pushed off its block, toward the side the configuration-space
# head's gradient points to, instead of its weight going to the mode that is already free. The weight-moving
# objective lowers the collision ratio and the share of blocked states with modes on both sides together (0.91 and
# 42 % before the stage, 0.58 and 39 % after, 28 % twelve epochs later: docs/learning.md). Every epoch is kept and
# scored on the held-out environments:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train_cspace_k4.yaml --out runs/point2d_cspace_k4
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_finetune_modes_means_only_k4.yaml --out runs/point2d_finetune_means_only
#   python scripts/select_epoch.py runs/point2d_finetune_means_only --data data/point2d
# Result (docs/results/epoch_selection/): held-out ratio 0.59-0.70, two-sided 27-44 %; the chosen epoch 11 gives 0.61
# and 29 % on the unseen study. Not shipped.
kind: mnp
preset: small
epochs: 15
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.0003
validation_fraction: 0.1
patience: 15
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
mode_means_only: true
init_from: runs/point2d_cspace_k4/best.pt
num_components: 4
keep_epochs: true
