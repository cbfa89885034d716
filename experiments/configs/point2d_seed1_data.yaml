# 40 more expert paths in each of point2d's 900 seen environments: data/point2d's job with another seed (other
# queries). `mnp-drake train --data data/point2d data/point2d_seed1` trains on both (900 x 80). BIT* stops each
# run once its length has improved by less than 0.5 % over the last half of its elapsed time (at most 1 s). Clouds are remade from the seeds when the data is read, so the shards are small
# enough to commit (data/point2d_seed1). Rebuild or resume with:
#   mnp-drake generate --config training/configs/point2d_seed1_data.yaml --out data/point2d_seed1
robot: point2d
family: simple2d
env_start: 0
env_stop: 900
paths_per_env: 40
planner: bitstar
time_limit: 1.0
convergence:
  rel_improvement: 0.005
  window: 0.5
  min_time: 0.01
runs: 1
envs_per_shard: 50
store_clouds: false
seed: 1
workers: 1
