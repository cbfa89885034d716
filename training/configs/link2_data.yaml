# Expert paths for the shipped `link2` model (link2, scene family simple2d). Build or resume with:
#   mnp-drake generate --config training/configs/link2_data.yaml --out data/link2
robot: link2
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
