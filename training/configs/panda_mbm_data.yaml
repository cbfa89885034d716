# Expert data for the panda_mbm model (MotionBenchMaker-class scenes, grasp goals), first part: environments
# 0-19 x 25 paths (500). The expert is RRT-Connect with 0.5 s of OMPL's simplification, one run a query: BIT*
# within 5 s solved 2 of 9 of these queries, and the simplified RRT-Connect paths are as short as 10 s BIT* runs
# (median 1.000x, p90 1.012x, max 1.015x on 10 queries:
#   python scripts/expert_quality.py --config training/configs/panda_mbm_data.yaml --queries 10 --reference-time 10
# ), at a median 5 s a query beside three other jobs on the 2 cores. A query RRT-Connect does not solve within 10 s
# is replaced by another. Queries are drawn 5 at a time (each goal is an inverse-kinematics grasp).
# The job was started for environments 0-199 and stopped after these 20 (its first 4 shards), when contracting each
# raw path before the simplification halved the simplification's time at the same lengths (1.6x the paths per
# second): environments 20-199 are panda_mbm_envs20_200_data.yaml. Train on both folders. Rebuild with:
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
