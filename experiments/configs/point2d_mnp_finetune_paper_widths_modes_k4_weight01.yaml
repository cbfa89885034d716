# Pilot: point2d_mnp_finetune_paper_widths_modes_k4.yaml with the mode objective at weight 0.1, not 1, and 4 epochs: at weight 1
# the stage took the paper-width model's two-sided share from 50 % to 28 %; does a lighter objective keep it?
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_finetune_paper_widths_modes_k4_weight01.yaml --init-from runs/point2d_paper_k4_s1/best.pt --seed 1 --out runs/point2d_paper_k4_finetune_w01_s1
kind: mnp
preset: paper
epochs: 4
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.0003
validation_fraction: 0.1
patience: 4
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
num_components: 4
