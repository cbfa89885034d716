# Expert paths for the shipped `panda_mbm` model (panda, scene family panda_mbm). Build or resume with:
#   mnp-drake generate --config training/configs/panda_mbm_data.yaml --out data/panda_mbm
robot: panda
family: panda_mbm
env_start: 0
env_stop: 20
paths_per_env: 25
planner: rrtconnect
time_limit: 10.0
simplify_time: 0.5
convergence: null
runs: 1
envs_per_shard: 5
store_clouds: false
query_batch: 5
seed: 0
workers: 1
