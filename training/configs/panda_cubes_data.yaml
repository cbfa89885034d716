# Expert paths for the shipped `panda_cubes` model (panda, scene family panda_cubes). Build or resume with:
#   mnp-drake generate --config training/configs/panda_cubes_data.yaml --out data/panda_cubes
robot: panda
family: panda_cubes
env_start: 0
env_stop: 10
paths_per_env: 250
planner: bitstar
time_limit: 2.0
convergence:
  rel_improvement: 0.005
  window: 0.5
  min_time: 0.1
runs: 1
envs_per_shard: 1
store_clouds: false
query_batch: 16
seed: 0
workers: 1
