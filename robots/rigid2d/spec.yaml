name: rigid2d
model: rigid2d.urdf
workspace_dim: 2
edge_step_size: 0.1
# Padding covers the motion of the robot between two checked configurations (at least half of it), so that a
# path free at this edge step is free when re-checked unpadded at a finer one: corner 2.24 m from the centre: at most 2.45 x step (0.245 m) between checks.
env_collision_padding: 0.125
self_collision_padding: 0.0
acceleration_limits: [20.0, 20.0, 6.0]
default_family: simple2d
# Half-width of the square (cube) the robot works in (m): the networks divide obstacle clouds by it.
workspace_extent: 20.0
