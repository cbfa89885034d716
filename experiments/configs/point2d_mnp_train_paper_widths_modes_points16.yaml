# Pilot: the paper's widths with the cross-entropy mode objective at 16 points an edge
# (point2d_mnp_train_paper_widths_modes.yaml with point2d_mnp_train_modes_cross_entropy_points16.yaml's edge points), 30 epochs. Rebuild with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train_paper_widths_modes_points16.yaml --out runs/point2d_mnp_paper_modes16
kind: mnp
preset: paper
epochs: 30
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
mode_weight: 1.0
mode_edge_points: 16
mode_batch: 64
mode_cross_entropy: true
