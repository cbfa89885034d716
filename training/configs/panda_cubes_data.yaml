# Expert data for the shipped panda_cubes model: 10 environments x 40 paths (the paper: 10 x 1000 for its Panda), BIT* at 0.5 s a run,
# best of two runs. Rebuild with: mnp-drake generate --config training/configs/panda_cubes_data.yaml --out data/panda_cubes
robot: panda
family: panda_cubes
env_start: 0
env_stop: 10
paths_per_env: 40
planner: bitstar
time_limit: 0.5
runs: 2
max_ratio: 1.3
envs_per_shard: 1
seed: 0
workers: 2
