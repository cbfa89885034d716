# Expert data for the shipped point3d model: 100 environments x 12 paths (the paper: 900 x 400), BIT* at 0.1 s a run,
# best of two runs. Rebuild with: mnp-drake generate --config training/configs/point3d_data.yaml --out data/point3d
robot: point3d
family: complex3d
env_start: 0
env_stop: 100
paths_per_env: 12
planner: bitstar
time_limit: 0.1
runs: 2
max_ratio: 1.3
envs_per_shard: 10
seed: 0
workers: 2
