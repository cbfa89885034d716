# The shipped point2d MNP model from the twenty-first to the twenty-seventh stop: the fine-tuning stage of point2d_mnp_finetune_modes.yaml
# (15 epochs of the cross-entropy mode objective at 16 points an edge, a third of the learning rate) on the
# 4-component model of point2d_mnp_train_cspace_k4.yaml, which puts modes on both sides of more blocks than the
# 20-component one. Run and ship with (the MPNet is the one shipped before, in a run folder of its own):
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_train_cspace_k4.yaml --out runs/point2d_cspace_k4
#   mnp-drake train --data data/point2d --config training/configs/point2d_mnp_finetune_modes_k4.yaml --out runs/point2d_finetune_modes_k4
#   mnp-drake publish --run runs/point2d_finetune_modes_k4 --name point2d --mpnet-run runs/point2d_mpnet --eval-envs 20 --tune-envs 10 --robots-dir robots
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
init_from: runs/point2d_cspace_k4/best.pt
num_components: 4
