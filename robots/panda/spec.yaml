name: panda
model: panda.urdf
workspace_dim: 3
edge_step_size: 0.01
# With Franka's collision meshes and MotionBenchMaker's finger opening, 999 of the 1000 shared MotionBenchMaker
# start/goal states are free with no padding and with 2 mm, but only 995 with 5 mm (grasp goals leave millimetres
# between the fingers and the object; scripts/mbm_validity.py). So the padding is 2 mm: it does not cover the
# motion between two checked configurations (a fingertip moves up to ~1.6 cm per 0.01 rad step); plans are
# re-checked unpadded at a quarter step in the tests.
env_collision_padding: 0.002
# OMPL's tree planners extend by at most 0.5 rad (OMPL's default, a fifth of the joint-limit box's diagonal, is
# 2.6 rad). On 20 MotionBenchMaker problems of each bookshelf set, RRT-Connect at 10 s solved 13, 18 and 19 of 20
# (small, thin, tall) at the default and 20, 19 and 19 at 0.5 rad, in less time (0.25 rad: no better).
planner_range: 0.5
self_collision_padding: 0.0
# Franka's published joint acceleration limits (rad/s^2).
acceleration_limits: [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0]
default_family: panda_cubes
# The Panda's scenes are sampled with 500 obstacle points (the paper's), and the networks divide clouds by the
# half-width of its workspace (m).
cloud_points: 500
workspace_extent: 1.0
# Body pairs never checked against each other: the Panda's MoveIt allowed-collision matrix (as shipped with
# the MotionBenchMaker scenes). Bodies next to each other in the kinematic tree are filtered by Drake already.
collision_filters:
  - [panda_link0, panda_link1]
  - [panda_link0, panda_link2]
  - [panda_link0, panda_link3]
  - [panda_link0, panda_link4]
  - [panda_link1, panda_link2]
  - [panda_link1, panda_link3]
  - [panda_link1, panda_link4]
  - [panda_link2, panda_link3]
  - [panda_link2, panda_link4]
  - [panda_link2, panda_link6]
  - [panda_link3, panda_link4]
  - [panda_link3, panda_link5]
  - [panda_link3, panda_link6]
  - [panda_link3, panda_link7]
  - [panda_link3, panda_hand]
  - [panda_link3, panda_leftfinger]
  - [panda_link3, panda_rightfinger]
  - [panda_link4, panda_link5]
  - [panda_link4, panda_link6]
  - [panda_link4, panda_link7]
  - [panda_link4, panda_hand]
  - [panda_link4, panda_leftfinger]
  - [panda_link4, panda_rightfinger]
  - [panda_link5, panda_link6]
  - [panda_link6, panda_link7]
  - [panda_link6, panda_hand]
  - [panda_link6, panda_leftfinger]
  - [panda_link6, panda_rightfinger]
  - [panda_link7, panda_hand]
  - [panda_link7, panda_leftfinger]
  - [panda_link7, panda_rightfinger]
  - [panda_hand, panda_leftfinger]
  - [panda_hand, panda_rightfinger]
  - [panda_leftfinger, panda_rightfinger]
# Joints welded when the robot is built: the real hand fully open (0.04 m per finger). A MotionBenchMaker problem
# file records its own opening (0.065 m, MotionBenchMaker's robot), and its worlds are built at that.
welded_joints:
  panda_finger_joint1: 0.04
  panda_finger_joint2: 0.04
