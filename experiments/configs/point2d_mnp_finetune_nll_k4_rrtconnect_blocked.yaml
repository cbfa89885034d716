# The RRT-Connect base continued for 6 epochs by the NLL and its heads alone (no mode objective) on RRT-Connect's
# paths with the blocked queries' paths beside them (point2d_blocked_rrtconnect_data.yaml): what the data alone does.
#   mnp-drake train --data data/point2d_rrtconnect data/point2d_blocked_rrtconnect --config training/configs/point2d_mnp_finetune_nll_k4_rrtconnect_blocked.yaml --out RUN
#   python scripts/select_epoch.py RUN --data data/point2d_rrtconnect data/point2d_blocked_rrtconnect --mpnet-model MPNET   (MPNET: point2d_mpnet_train_rrtconnect_blocked.yaml)
# Result (docs/learning.md, the twenty-seventh stop): 6.5 min beside another run; held out, ratio 0.85-0.86 and 48-56 %
# two-sided, against the base's 0.84 and 68 %: these paths make the mixture less two-sided. Not shipped.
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
mode_weight: 0.0
mode_edge_points: 16
mode_batch: 64
mode_cross_entropy: true
init_from: runs/point2d_rrtconnect_cspace_k4/best.pt
num_components: 4
keep_epochs: true
