# Study (see point2d_sides_bitstar_data.yaml): the shipped fine-tuning stage (point2d_mnp_finetune_modes_k4.yaml) on the
# base trained on data/point2d_sides_bitstar:
#   mnp-drake train --data data/point2d_sides_bitstar --config training/configs/point2d_mnp_finetune_modes_k4_sides_bitstar.yaml --out runs/sides_bitstar_finetune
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
init_from: runs/sides_bitstar/best.pt
num_components: 4
