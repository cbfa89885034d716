# The shipped fine-tuning stage on the RRT-Connect base's best checkpoint at epoch 27 of 60, copied while that base
# trained (point2d_mnp_train_cspace_k4_rrtconnect.yaml; the twenty-third stop had no time to wait for its end):
# (that best.pt a few epochs later: epoch 27, held-out NLL -0.301, as init_from records; copied to
# runs/point2d_rrtconnect_epoch27/best.pt), then:
#   mnp-drake train --data data/point2d_rrtconnect --config training/configs/point2d_mnp_finetune_modes_k4_rrtconnect_epoch27.yaml --out runs/point2d_rrtconnect_epoch27_finetune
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
init_from: runs/point2d_rrtconnect_epoch27/best.pt
num_components: 4
keep_epochs: true
