# Pilot: the mode objective as a fine-tuning stage. The point2d model shipped until the twenty-first stop
# (point2d_mnp_train_cspace.yaml, its NLL converged) trained 15 epochs more with the cross-entropy mode objective at 16 points an edge
# (point2d_mnp_train_modes_cross_entropy_points16.yaml), from a third of the learning rate; the NLL and the
# encoder's objectives keep their weights; best.pt by the held-out NLL plus the held-out mode objective (epoch 2).
# From that run (the shipped point2d model is now the 4-component one, point2d_mnp_finetune_modes_k4.yaml):
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train_cspace.yaml --out runs/point2d_cspace
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_finetune_modes.yaml --init-from runs/point2d_cspace/best.pt --out runs/point2d_finetune_modes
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
init_from: runs/point2d_cspace/best.pt
