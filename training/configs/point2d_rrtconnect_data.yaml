# The whole seen split from RRT-Connect's first solution, simplified by OMPL's PathSimplifier: point2d_data.yaml's
# environments, queries and size (900 x 40) with the expert that does not converge. On 200 environments its paths
# put heavy modes on both sides of 72 % of the study's blocked states against BIT*'s 42 % (docs/learning.md, the
# twenty-third stop); this is the data to test that at full scale. Rebuild or resume with:
#   mnp-drake generate --config training/configs/point2d_rrtconnect_data.yaml --out data/point2d_rrtconnect
# The shipped point2d model's data and base since the twenty-eighth stop (its stage:
# point2d_mnp_finetune_modes_k4_rrtconnect_keep_sides_sigma_w1.yaml).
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
