# The panda_mbm recipe (panda_mbm_mnp_train.yaml) with the encoder's configuration-space objective, as link2 and
# link3 ship it. Tried once: on 10 unseen scenes x 10 queries it did not help (README, "Does the network use the
# scene?"), so panda_mbm stays the model without it. Run with:
#   mnp-drake train --data data/panda_mbm data/panda_mbm_envs20_200 --config training/configs/panda_mbm_mnp_train_cspace.yaml --out runs/panda_mbm_cspace
kind: mnp
preset: small
epochs: 60
envs_per_batch: 4
tuples_per_env: 128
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
