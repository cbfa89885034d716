# Study: does the converged expert make the next waypoint near a block one-sided? Two small point2d datasets on the
# same 200 seen environments and queries: this one from the shipped data's expert (BIT* with the convergence stop,
# point2d_data.yaml), point2d_sides_rrtconnect_data.yaml from RRT-Connect's first solution, simplified, which goes
# round a block on whichever side its tree reached first. Each trains point2d_mnp_train_cspace_k4_sides.yaml:
#   mnp-drake generate --config training/configs/point2d_sides_bitstar_data.yaml --out data/point2d_sides_bitstar
robot: point2d
family: simple2d
env_start: 0
env_stop: 200
paths_per_env: 20
planner: bitstar
time_limit: 1.0
convergence:
  rel_improvement: 0.005
  window: 0.5
  min_time: 0.01
runs: 1
envs_per_shard: 50
store_clouds: false
seed: 0
workers: 1
