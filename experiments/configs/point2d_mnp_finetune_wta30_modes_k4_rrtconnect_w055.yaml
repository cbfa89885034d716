# The weight-0.55 mode-objective stage (point2d_mnp_finetune_modes_k4_rrtconnect_w055.yaml) with the relaxed
# winner-takes-all loss of the means at weight 30 beside it, 6 epochs from the RRT-Connect base:
#   mnp-drake train --data data/point2d_rrtconnect --config training/configs/point2d_mnp_finetune_wta30_modes_k4_rrtconnect_w055.yaml --out RUN
#   python scripts/select_epoch.py RUN --data data/point2d_rrtconnect --mpnet-model MPNET   (MPNET: point2d_mpnet_train_rrtconnect.yaml)
# Result (docs/learning.md, the twenty-seventh stop): 7.5 min beside another run; held out, ratio 0.71-0.73 and 49-54 %
# two-sided, against 0.62-0.64 and 44-51 % for the stage without it against the same MPNet. The loss pulls the modes
# onto the expert's corners, where a misplaced mode clips the block: 0.09 more ratio for 3 points of sides. Not shipped.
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
wta_weight: 30.0
mode_edge_points: 16
mode_batch: 64
mode_cross_entropy: true
init_from: runs/point2d_rrtconnect_cspace_k4/best.pt
num_components: 4
keep_epochs: true
