# Expert paths for the shipped `rigid2d` model (rigid2d, scene family simple2d). Build or resume with:
#   mnp-drake generate --config training/configs/rigid2d_data.yaml --out data/rigid2d
robot: rigid2d
family: simple2d
env_start: 0
env_stop: 900
paths_per_env: 40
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
