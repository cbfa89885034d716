# Pilot: point2d_mnp_train_modes.yaml at mode_weight 5, 30 epochs (the held-out NLL stalls after three; README,
# "The multimodality study on 5,000 states"). Rebuild with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train_modes_weight5.yaml --out runs/point2d_modes5
kind: mnp
preset: small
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
threads: 2
cspace_weight: 1.0
cspace_points: 4096
cspace_batch: 256
mode_weight: 5.0
mode_edge_points: 4
mode_batch: 64
