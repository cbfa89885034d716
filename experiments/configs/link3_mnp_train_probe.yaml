# link3 with the planning net's collision-probe objective beside the shipped recipe (link3_mnp_train.yaml, the
# same data, sizes and schedule): the planning MLP's features must also predict whether configurations around c_t
# collide (training.dataset.add_probes). Measured against the shipped model by scripts/ablation.py (README, "Does
# the network use the scene?"). Rebuild with:
#   mnp-drake train --data data/link3 --config training/configs/link3_mnp_train_probe.yaml --out runs/link3_probe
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
probe_weight: 1.0
probe_hidden: [128]
probe_per_tuple: 4
seed: 0
threads: 1
