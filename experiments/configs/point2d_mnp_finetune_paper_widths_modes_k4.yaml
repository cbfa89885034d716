# Pilot: the fine-tuning stage of the shipped point2d model (point2d_mnp_finetune_modes_k4.yaml: 15 epochs of the
# cross-entropy mode objective at 16 points an edge, a third of the learning rate) on the 4-component paper-width
# model of point2d_mnp_train_paper_widths_k4.yaml, 8 epochs, not 15 (the small model's stage picked epoch 4 of 15; at
# the paper's widths an epoch costs about four times as much):
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_finetune_paper_widths_modes_k4.yaml --init-from runs/point2d_paper_k4_s0/best.pt --seed 0 --out runs/point2d_paper_k4_finetune_s0
kind: mnp
preset: paper
epochs: 8
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.0003
validation_fraction: 0.1
patience: 8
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
num_components: 4
