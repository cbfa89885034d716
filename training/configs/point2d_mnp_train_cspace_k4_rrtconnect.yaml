# The shipped point2d base recipe (point2d_mnp_train_cspace_k4.yaml) on the RRT-Connect data of the whole seen split
# (point2d_rrtconnect_data.yaml), then the fine-tuning recipe shipped at the time (point2d_mnp_finetune_modes_k4_rrtconnect.yaml):
# does the expert that does not converge give the mixture both sides of a block at full scale (docs/learning.md)?
#   mnp-drake train --data data/point2d_rrtconnect --config training/configs/point2d_mnp_train_cspace_k4_rrtconnect.yaml --out runs/point2d_rrtconnect_cspace_k4
# The shipped point2d model's data and base since the twenty-eighth stop (its stage:
# point2d_mnp_finetune_modes_k4_rrtconnect_keep_sides_sigma_w1.yaml).
kind: mnp
preset: small
epochs: 60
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
