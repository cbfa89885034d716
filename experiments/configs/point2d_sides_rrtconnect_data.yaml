# Study (see point2d_sides_bitstar_data.yaml): the same 200 seen environments and queries, each path RRT-Connect's
# first solution shortened by OMPL's PathSimplifier (which keeps the side of each block it went round):
#   mnp-drake generate --config training/configs/point2d_sides_rrtconnect_data.yaml --out data/point2d_sides_rrtconnect
robot: point2d
family: simple2d
env_start: 0
env_stop: 200
paths_per_env: 20
planner: rrtconnect
time_limit: 1.0
convergence: null
runs: 1
envs_per_shard: 50
store_clouds: false
seed: 0
workers: 1
