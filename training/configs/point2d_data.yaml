# Expert paths for the shipped `point2d` model (point2d, scene family simple2d). Build or resume with:
#   mnp-drake generate --config training/configs/point2d_data.yaml --out data/point2d
robot: point2d
family: simple2d
env_start: 0
env_stop: 900
paths_per_env: 40
planner: rrtconnect
time_limit: 1.0
convergence: null
runs: 1
envs_per_shard: 50
store_clouds: false
seed: 0
workers: 2
