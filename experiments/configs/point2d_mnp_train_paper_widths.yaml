# Pilot (docs/learning.md, "The multimodality study on 5,000 states"): the shipped point2d recipe (point2d_mnp_train_cspace.yaml)
# at the paper's widths (preset paper: Enet to 1024 channels, Pnet 1024-1024-1024-512-256-32), 25 epochs (43 min on one
# thread beside other jobs; the held-out NLL still falling). Rebuild with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train_paper_widths.yaml --out runs/point2d_mnp_paper
kind: mnp
preset: paper
epochs: 25
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.001
validation_fraction: 0.1
patience: 6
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
