# Pilot: the paper-width model (point2d_mnp_train_paper_widths.yaml, the only recipe that has put modes on both sides
# of at least half the study's blocks) with 4 mixture components, as the shipped small model has; then fine-tuned by
# the mode objective (point2d_mnp_finetune_paper_widths_modes_k4.yaml). Trained twice (seeds 0 and 1), since the
# two-sided share moves ~10 points between two trainings of one recipe:
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train_paper_widths_k4.yaml --seed 0 --out runs/point2d_paper_k4_s0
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
num_components: 4
