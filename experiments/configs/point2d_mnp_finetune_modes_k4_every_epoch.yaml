# Control for point2d_mnp_finetune_modes_means_only_k4.yaml: the shipped fine-tuning stage itself
# (point2d_mnp_finetune_modes_k4.yaml, the objective moving weights and modes) with every epoch kept, so that both
# are scored epoch by epoch on the held-out environments:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_finetune_modes_k4_every_epoch.yaml --out runs/point2d_finetune_every_epoch
#   python scripts/select_epoch.py runs/point2d_finetune_every_epoch --data data/point2d
# Result (docs/results/epoch_selection/): its epoch 4 is the shipped model bit for bit; held-out ratio 0.52-0.63,
# two-sided 26-41 %; the chosen epoch 1 gives 0.58 and 35 % on the unseen study (the shipped epoch 4: 0.58, 39 %).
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
init_from: runs/point2d_cspace_k4/best.pt
num_components: 4
keep_epochs: true
