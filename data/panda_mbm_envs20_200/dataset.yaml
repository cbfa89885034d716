config:
  robot: panda
  family: panda_mbm
  env_start: 20
  env_stop: 200
  paths_per_env: 25
  planner: rrtconnect
  time_limit: 10.0
  simplify_time: 0.5
  contract_first: true
  convergence: null
  runs: 1
  max_ratio: 1.3
  num_points: null
  envs_per_shard: 5
  store_clouds: false
  seed: 0
  workers: 1
  query_batch: 5
  expert_padding: null
versions:
  mnp-drake: 0.1.0
  drake: 1.51.1
  ompl: 2.0.1
  numpy: 2.4.6
  torch: 2.13.0+cpu
