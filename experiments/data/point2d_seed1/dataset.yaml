config:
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
  max_ratio: 1.3
  num_points: null
  envs_per_shard: 50
  store_clouds: false
  seed: 1
  workers: 1
versions:
  mnp-drake: 0.1.0
  drake: 1.51.1
  ompl: 2.0.1
  numpy: 2.4.6
  torch: 2.13.0+cpu
