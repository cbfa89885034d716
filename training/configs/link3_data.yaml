# Expert paths for the shipped `link3` model (link3, scene family simple2d). Build or resume with:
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
