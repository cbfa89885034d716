# Robot spec: what planners, trajectories and training read. Joint names, position and velocity limits come
# from the URDF; everything here is in SI units (m, rad, s).
name: point2d
model: point2d.urdf
workspace_dim: 2
edge_step_size: 0.3
# Padding covers the motion of the robot between two checked configurations (at least half of it), so that a
# path free at this edge step is free when re-checked unpadded at a finer one: a point moves at most one step (0.3 m) between checks.
env_collision_padding: 0.15
self_collision_padding: 0.0
acceleration_limits: [20.0, 20.0]
default_family: simple2d
# Half-width of the square (cube) the robot works in (m): the networks divide obstacle clouds by it.
workspace_extent: 20.0
