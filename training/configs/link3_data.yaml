# Expert data for the shipped link3 model: 80 environments x 10 paths (the paper: 900 x 400), BIT* at 0.3 s a run,
# best of two runs. Rebuild with: mnp-drake generate --config training/configs/link3_data.yaml --out data/link3
robot: link3
family: simple2d
env_start: 0
env_stop: 80
paths_per_env: 10
planner: bitstar
time_limit: 0.3
runs: 2
max_ratio: 1.3
envs_per_shard: 10
seed: 0
workers: 2
