# Expert data for the link3 model: the whole seen split, 900 environments x 20 paths (the issue's allowance of
# 900 x 20 where 40 would take more than three hours: these 18,000 took 8.15 worker-hours here, 0.61 paths/s per
# worker, one or two workers beside other jobs; a median run of 1.1-1.6 s). BIT* stops each run once its length
# has improved by less than 0.5 % over the last half of its elapsed time (at most 2 s). Clouds are remade from the
# seeds when the data is read, so the shards are small enough to commit (data/link3, 3.7 MB). Rebuild or resume with:
#   mnp-drake generate --config training/configs/link3_data.yaml --out data/link3
robot: link3
family: simple2d
env_start: 0
env_stop: 900
paths_per_env: 20
planner: bitstar
time_limit: 2.0
convergence:
  rel_improvement: 0.005
  window: 0.5
  min_time: 0.02
runs: 1
envs_per_shard: 25
store_clouds: false
seed: 0
workers: 1
