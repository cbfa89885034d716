# The keep-sides stage (point2d_mnp_finetune_modes_k4_rrtconnect_keep_sides_w075.yaml) with the mode objective
# scored at each mode's sigma points too (mode_sigma_points): the study counts the collisions of the mixture's
# samples, and a free mean with a wide spread near a block collides there while the means-only objective sees none.
#   mnp-drake train --data data/point2d_rrtconnect --config training/configs/point2d_mnp_finetune_modes_k4_rrtconnect_keep_sides_sigma_w075.yaml --out RUN
#   python scripts/select_epoch.py RUN --data data/point2d_rrtconnect --blocked-states 1000
# Result (docs/learning.md, the twenty-eighth stop): held out 0.62-0.64 and 50-54 %, the sides kept in every epoch
# (the stage without the sigma points falls to 42-44 % by epoch 5); weight 1 (..._sigma_w1.yaml) ships.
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
mode_sigma_points: true
mode_edge_points: 16
mode_batch: 64
mode_cross_entropy: true
init_from: runs/point2d_rrtconnect_cspace_k4/best.pt
num_components: 4
keep_epochs: true
