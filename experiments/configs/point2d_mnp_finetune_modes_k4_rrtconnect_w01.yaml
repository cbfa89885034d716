# The shipped fine-tuning stage on the RRT-Connect base (point2d_mnp_train_cspace_k4_rrtconnect.yaml, which stops
# early at epoch 39 with its best at epoch 27) with the mode objective at 0.1 of the shipped weight: does a lighter
# push keep more of the base's two-sided modes (68 % at ratio 0.77) while it brings the ratio to 0.6 or below?
#   mnp-drake train --data data/point2d_rrtconnect --config training/configs/point2d_mnp_finetune_modes_k4_rrtconnect_w01.yaml --out runs/point2d_rrtconnect_finetune_w01
#   python scripts/select_epoch.py runs/point2d_rrtconnect_finetune_w01 --data data/point2d_rrtconnect
# Result (docs/learning.md): held-out ratio 0.70-0.72, two-sided 52-57 %; no epoch within 0.6. Not shipped.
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
mode_weight: 0.1
mode_edge_points: 16
mode_batch: 64
mode_cross_entropy: true
init_from: runs/point2d_rrtconnect_cspace_k4/best.pt
num_components: 4
keep_epochs: true
