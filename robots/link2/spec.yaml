name: link2
model: link2.urdf
workspace_dim: 2
edge_step_size: 0.04
# Padding covers the motion of the robot between two checked configurations (at least half of it), so that a
# path free at this edge step is free when re-checked unpadded at a finer one: tip 5 m from the base: at most 5.77 x step (0.23 m) between checks.
env_collision_padding: 0.12
self_collision_padding: 0.02
acceleration_limits: [20.0, 20.0, 6.0, 6.0]
default_family: simple2d
# Half-width of the square (cube) the robot works in (m): the networks divide obstacle clouds by it.
workspace_extent: 20.0
