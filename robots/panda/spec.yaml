name: panda
model: panda.urdf
workspace_dim: 3
edge_step_size: 0.05
env_collision_padding: 0.0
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
