# Expert paths for the shipped `point3d` model (point3d, scene family complex3d). Build or resume with:
#   mnp-drake generate --config training/configs/point3d_data.yaml --out data/point3d
robot: point3d
family: complex3d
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
