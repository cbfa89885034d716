# Expert data for the panda_cubes model on the mesh Panda: the family's 10 seen environments (the paper's Panda
# protocol: 10 environments) x 250 paths; a second job at seed 1 (panda_cubes_seed1_data.yaml) adds 250 more per
# environment, 5,000 paths in all. BIT* stops each run once its length has improved by less than 0.5 % over the
# last half of its elapsed time (at most 2 s). Queries are drawn 16 at a time. Rebuild or resume with:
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
