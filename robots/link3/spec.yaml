name: link3
model: link3.urdf
workspace_dim: 2
edge_step_size: 0.02
# Padding covers the motion of the robot between two checked configurations (at least half of it), so that a
# path free at this edge step is free when re-checked unpadded at a finer one: tip 7.5 m from the base: at most 9.46 x step (0.19 m) between checks.
env_collision_padding: 0.1
self_collision_padding: 0.02
acceleration_limits: [20.0, 20.0, 6.0, 6.0, 6.0]
default_family: simple2d
# Half-width of the square (cube) the robot works in (m): the networks divide obstacle clouds by it.
workspace_extent: 20.0
