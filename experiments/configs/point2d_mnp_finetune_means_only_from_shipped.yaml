# Study: point2d_mnp_finetune_modes_means_only_k4.yaml's objective (the modes moved, not their weights) continued
# from the shipped point2d model for 6 epochs, every epoch kept: does it hold the shipped share of two-sided blocked
# states while the collision ratio stays under 0.6?
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_finetune_means_only_from_shipped.yaml --out runs/point2d_means_only_from_shipped
#   python scripts/select_epoch.py runs/point2d_means_only_from_shipped --data data/point2d
# Result (docs/results/epoch_selection/): ratio 0.64-0.67, two-sided 33-46 % held out: no epoch within 0.6.
kind: mnp
preset: small
epochs: 6
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.0003
validation_fraction: 0.1
patience: 6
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
init_from: point2d
num_components: 4
keep_epochs: true
