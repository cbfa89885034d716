# Expert data for the panda_mbm model, second part: environments 20-199 x 25 paths (4,500; with
# panda_mbm_data.yaml's 500, the issue's 200 environments and 5,000 paths). The expert is RRT-Connect, one run a
# query, whose raw path is contracted by the paper's PathSimplify and then given 0.5 s of OMPL's simplification
# (one whole pass). On 10 queries the contraction halved the simplification's time (median 3.4 s against 7.2 s
# beside two other jobs) and left the paths as short as the plain pass's (median 0.999x, p90 1.006x, max 1.030x),
# which are as short as 10 s BIT* runs. Check with:
#   python scripts/expert_quality.py --config training/configs/panda_mbm_envs20_200_data.yaml --queries 10 --reference-time 10
# Build or resume with:
#   mnp-drake generate --config training/configs/panda_mbm_envs20_200_data.yaml --out data/panda_mbm_envs20_200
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
envs_per_shard: 5
store_clouds: false
query_batch: 5
seed: 0
workers: 1
