# The relaxed winner-takes-all loss of the mixture's means (wta_weight 30, relaxed_winner_takes_all in
# mnp_drake/networks.py) added to the RRT-Connect base (point2d_mnp_train_cspace_k4_rrtconnect.yaml, its best.pt,
# epoch 27) for 6 epochs, without the mode objective: does pulling the mean nearest each target toward it spread the
# modes over the two ways round a block instead of nesting them (Makansi et al., CVPR 2019)?
#   mnp-drake train --data data/point2d_rrtconnect --config training/configs/point2d_mnp_finetune_wta30_k4_rrtconnect.yaml --out RUN
#   python scripts/select_epoch.py RUN --data data/point2d_rrtconnect --mpnet-model MPNET   (MPNET: point2d_mpnet_train_rrtconnect.yaml)
# Result (docs/learning.md, the twenty-seventh stop): 5.7 min beside another run; held out, ratio 0.84-0.87 and 57-64 % two-sided against
# the base's 0.84 and 68 %. It does not lower the collisions and costs sides. Not shipped.
kind: mnp
preset: small
epochs: 6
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
mode_weight: 0.0
wta_weight: 30.0
mode_edge_points: 16
mode_batch: 64
mode_cross_entropy: true
init_from: runs/point2d_rrtconnect_cspace_k4/best.pt
num_components: 4
keep_epochs: true
