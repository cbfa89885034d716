# Pilot (docs/learning.md, "The multimodality study on 5,000 states"): point2d expert paths planned with a 1 m collision padding
# (expert_padding), 10 a seen environment, so that the next configurations a network learns keep off the blocks.
# 14 min on one worker beside training jobs. Rebuild with:
#   mnp-drake generate --config training/configs/point2d_padded_data.yaml --out runs/point2d_padded
robot: point2d
family: simple2d
env_start: 0
env_stop: 900
paths_per_env: 10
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
expert_padding: 1.0
