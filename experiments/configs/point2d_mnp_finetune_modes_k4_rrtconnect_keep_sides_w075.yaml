# Mode weight 0.75 with mode_keep_sides (see point2d_mnp_finetune_modes_k4_rrtconnect_keep_sides_w055.yaml), between
# weights 0.55 and 1, 6 epochs from the RRT-Connect base:
#   mnp-drake train --data data/point2d_rrtconnect --config training/configs/point2d_mnp_finetune_modes_k4_rrtconnect_keep_sides_w075.yaml --out RUN
#   python scripts/select_epoch.py RUN --data data/point2d_rrtconnect --mpnet-model MPNET   (MPNET: point2d_mpnet_train_rrtconnect.yaml)
# Result (docs/learning.md, the twenty-seventh stop): 5.9 min beside another job; held out, ratio 0.58-0.60 and 48-52 %;
# the chosen epoch 1 on the unseen study (1000 blocked states) 0.599 (0.570-0.633) and 50.5 %, over three seeds
# 0.573-0.608 and 50.5-52.9 %: both halves at the point estimate. As a planner: cloud swap 15.5 points, paths 1.097x
# BIT*'s, MNP(Origin) 0.983. Shipped as robots/point2d early in the twenty-eighth stop, with the MPNet of the same
# paths, and replaced the same stop by point2d_mnp_finetune_modes_k4_rrtconnect_keep_sides_sigma_w1.yaml; it was
# published with:
#   mnp-drake publish --run RUN --checkpoint epoch_001.pt --name point2d --mpnet-run MPNET_RUN --tune-envs 10 --eval-envs 20 --length-tolerance 0.1
# Trained again at --seed 1 and --seed 2 (--split-seed 0), it gives 0.622/44.0 % and 0.640/49.7 % on the unseen study.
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
mode_weight: 0.75
mode_keep_sides: true
mode_edge_points: 16
mode_batch: 64
mode_cross_entropy: true
init_from: runs/point2d_rrtconnect_cspace_k4/best.pt
num_components: 4
keep_epochs: true
