# Expert data for the shipped panda_cubes model: 10 environments x 80 paths (the paper: 900 x 400), BIT* at 0.5 s a run,
# best of two runs. Rebuild with: mnp-drake generate --config training/configs/panda_cubes_data.yaml --out data/panda_cubes
robot: panda
family: panda_cubes
env_start: 0
env_stop: 10
paths_per_env: 80
planner: bitstar
time_limit: 0.5
runs: 2
max_ratio: 1.3
envs_per_shard: 1
seed: 0
workers: 2
