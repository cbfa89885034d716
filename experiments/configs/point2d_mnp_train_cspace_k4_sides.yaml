# Study (see point2d_sides_bitstar_data.yaml): the shipped point2d base recipe (point2d_mnp_train_cspace_k4.yaml),
# 40 epochs, on either 200-environment dataset, then the multimodality study of each:
#   mnp-drake train --data data/point2d_sides_bitstar --config training/configs/point2d_mnp_train_cspace_k4_sides.yaml --out runs/sides_bitstar
#   mnp-drake train --data data/point2d_sides_rrtconnect --config training/configs/point2d_mnp_train_cspace_k4_sides.yaml --out runs/sides_rrtconnect
#   mnp-drake multimodality --model runs/sides_bitstar/best.pt --mpnet-model robots/point2d/mpnet_simple2d.pt
kind: mnp
preset: small
epochs: 40
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.001
validation_fraction: 0.1
patience: 12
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
num_components: 4
