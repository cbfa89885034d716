# The mode objective that moves only the modes (mode_means_only, point2d_mnp_finetune_modes_means_only_k4.yaml) on the
# RRT-Connect base (point2d_mnp_train_cspace_k4_rrtconnect.yaml, two-sided in 68 % of the held-out blocked states):
# a base whose weights are already on both sides may keep them while the objective moves the colliding means off.
#   mnp-drake train --data data/point2d_rrtconnect --config training/configs/point2d_mnp_finetune_means_only_k4_rrtconnect.yaml --out runs/point2d_rrtconnect_finetune_means_only
#   python scripts/select_epoch.py runs/point2d_rrtconnect_finetune_means_only --data data/point2d_rrtconnect
# Result (docs/learning.md): held-out ratio 0.49-0.54, two-sided 45 % at epoch 0 falling to 11-18 % from epoch 3. Not
# shipped.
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
init_from: runs/point2d_rrtconnect_cspace_k4/best.pt
num_components: 4
keep_epochs: true
mode_means_only: true
