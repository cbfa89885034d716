# The second half of the panda_cubes data on the mesh Panda (the first: panda_cubes_data.yaml): the same job at
# seed 1, 250 more paths in each of the 10 seen environments. Train on both:
#   mnp-drake train --data data/panda_cubes data/panda_cubes_seed1 ...
# Rebuild or resume with:
#   mnp-drake generate --config training/configs/panda_cubes_seed1_data.yaml --out data/panda_cubes_seed1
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
seed: 1
workers: 1
