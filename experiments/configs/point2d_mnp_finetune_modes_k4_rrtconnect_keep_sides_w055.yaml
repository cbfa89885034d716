# The weight-0.55 mode-objective stage (point2d_mnp_finetune_modes_k4_rrtconnect_w055.yaml) with mode_keep_sides:
# each side's total weight (left and right of the line c_t -> goal) enters the objective detached, so it gives no
# gradient that hands a clipping mode's weight to the other side of a block. 6 epochs from the RRT-Connect base:
#   mnp-drake train --data data/point2d_rrtconnect --config training/configs/point2d_mnp_finetune_modes_k4_rrtconnect_keep_sides_w055.yaml --out RUN
#   python scripts/select_epoch.py RUN --data data/point2d_rrtconnect --mpnet-model MPNET   (MPNET: point2d_mpnet_train_rrtconnect.yaml)
# Result (docs/learning.md, the twenty-seventh stop): 6.3 min beside another run; held out, ratio 0.63-0.65 and 50-54 %
# two-sided, against 0.62-0.64 and 44-51 % without keeping the sides; the chosen epoch 1 on the unseen study (1000
# blocked states) 0.638 (0.609-0.671) and 53.4 %, as without keeping them (0.640 and 52.3 %). Not shipped.
kind: mnp
preset: small
epochs: 6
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
mode_weight: 0.55
mode_keep_sides: true
mode_edge_points: 16
mode_batch: 64
mode_cross_entropy: true
init_from: runs/point2d_rrtconnect_cspace_k4/best.pt
num_components: 4
keep_epochs: true
