name: panda
model: panda.urdf
workspace_dim: 3
edge_step_size: 0.01
# Padding covers most of the motion between two checked configurations: the fingertips move at most about
# 1.6 x the edge step (0.016 m) between checks. It is kept at 5 mm because MotionBenchMaker's grasp goals leave
# only millimetres between the fingers and the object (5 mm puts 36 of its 1000 states in collision, 10 mm many
# more), so a graze of up to about 3 mm between two checks can in principle be missed.
env_collision_padding: 0.005
self_collision_padding: 0.0
# Franka's published joint acceleration limits (rad/s^2).
acceleration_limits: [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0]
default_family: panda_cubes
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
