# Pilot: the mode objective as a fine-tuning stage of the paper-width model (point2d_mnp_train_paper_widths.yaml,
# its NLL converged), as point2d_mnp_finetune_modes.yaml does for the shipped small one: 12 epochs more with the
# cross-entropy mode objective at 16 points an edge, from a third of the learning rate. Rebuild with:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train_paper_widths.yaml --out runs/point2d_paper
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_finetune_paper_widths_modes.yaml --init-from runs/point2d_paper/best.pt --out runs/point2d_paper_finetune_modes
kind: mnp
preset: paper
epochs: 12
envs_per_batch: 8
tuples_per_env: 64
learning_rate: 0.0003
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
mode_weight: 1.0
mode_edge_points: 16
mode_batch: 64
mode_cross_entropy: true
