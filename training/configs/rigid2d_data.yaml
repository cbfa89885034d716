# Expert data for the shipped rigid2d model: 80 environments x 12 paths (the paper: 900 x 400), BIT* at 0.2 s a run,
# best of two runs. Rebuild with: mnp-drake generate --config training/configs/rigid2d_data.yaml --out data/rigid2d
robot: rigid2d
family: simple2d
env_start: 0
env_stop: 80
paths_per_env: 12
planner: bitstar
time_limit: 0.2
runs: 2
max_ratio: 1.3
envs_per_shard: 10
seed: 0
workers: 2
