# Expert paths for the `traps3d` model (point3d in the traps3d family: the way to the goal leads away from
# it). RRT-Connect's first solution, simplified by OMPL's PathSimplifier. Build or resume with:
#   mnp-drake generate --config training/configs/traps3d_data.yaml --out data/traps3d
robot: point3d
family: traps3d
env_start: 0
env_stop: 900
paths_per_env: 10
planner: rrtconnect
time_limit: 2.0
convergence: null
runs: 1
envs_per_shard: 50
store_clouds: false
seed: 0
workers: 1
