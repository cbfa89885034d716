# Queries straight through a block (queries: blocked): the start 0.5-3 m in front of one face of a random block, the
# goal 2-8 m behind the opposite face, in each of the seen split's 900 environments, 10 paths each, from
# point2d_rrtconnect_data.yaml's expert (RRT-Connect's first solution, simplified), which goes round either side.
# The multimodality study asks the network about such states (1.5 m in front, 5 m behind, in unseen environments);
# random queries seldom pass them, because an expert path turns before it reaches a block. Train on it beside
# data/point2d_rrtconnect (both folders, the same environments, so the same held-out split). Rebuild or resume with:
#   mnp-drake generate --config training/configs/point2d_blocked_rrtconnect_data.yaml --out data/point2d_blocked_rrtconnect
robot: point2d
family: simple2d
env_start: 0
env_stop: 900
paths_per_env: 10
planner: rrtconnect
time_limit: 1.0
convergence: null
runs: 1
envs_per_shard: 50
store_clouds: false
seed: 0
workers: 2
query_batch: 10
queries: blocked
