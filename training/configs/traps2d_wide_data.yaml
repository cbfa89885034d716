# Expert paths for the `traps2d_wide` model (rigid2d in the traps2d_wide family: the way to the goal leads away from
# it). RRT-Connect's first solution, simplified by OMPL's PathSimplifier. Build or resume with:
#   mnp-drake generate --config training/configs/traps2d_wide_data.yaml --out data/traps2d_wide
robot: rigid2d
family: traps2d_wide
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
workers: 2
