config:
  robot: point3d
  family: traps3d
  env_start: 0
  env_stop: 900
  paths_per_env: 10
  planner: rrtconnect
  time_limit: 2.0
  simplify_time: 0.1
  contract_first: false
  convergence: null
  runs: 1
  max_ratio: 1.3
  num_points: null
  envs_per_shard: 50
  store_clouds: false
  seed: 0
  workers: 1
  query_batch: 1
  queries: family
  expert_padding: null
  collision: spheres
versions:
  mnp-drake: 0.1.0
  drake: 1.51.1
  ompl: 2.0.1
  numpy: 2.4.6
  torch: 2.13.0+cpu
