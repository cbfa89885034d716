# Expert paths for the shipped `panda_shelves` model (panda, scene family panda_shelves). Build or resume with:
#   mnp-drake generate --config training/configs/panda_shelves_data.yaml --out data/panda_shelves
robot: panda
family: panda_shelves
env_start: 0
env_stop: 40
paths_per_env: 6
planner: bitstar
time_limit: 0.5
runs: 2
max_ratio: 1.3
envs_per_shard: 5
seed: 0
workers: 2
