# The shipped fine-tuning stage (point2d_mnp_finetune_modes_k4.yaml) on the RRT-Connect base
# (point2d_mnp_train_cspace_k4_rrtconnect.yaml: early stopping ends it at epoch 39, its best.pt is epoch 27), every
# epoch kept for scripts/select_epoch.py:
#   mnp-drake train --data data/point2d_rrtconnect --config training/configs/point2d_mnp_finetune_modes_k4_rrtconnect.yaml --out runs/point2d_rrtconnect_finetune
#   python scripts/select_epoch.py runs/point2d_rrtconnect_finetune --data data/point2d_rrtconnect
#   mnp-drake multimodality --model runs/point2d_rrtconnect_finetune/best.pt --mpnet-model robots/point2d/mpnet_simple2d.pt
# Result (docs/learning.md; the run read the same checkpoint from a copy): held-out ratio 0.47-0.52 and 34-44 %
# two-sided over the 15 epochs; best.pt (epoch 7) 0.53 and 30 % on the unseen study. Lighter weights:
# point2d_mnp_finetune_modes_k4_rrtconnect_w0{1,3,5,7}.yaml.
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
