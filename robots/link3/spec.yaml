name: link3
model: link3.urdf
workspace_dim: 2
edge_step_size: 0.05
env_collision_padding: 0.0
self_collision_padding: 0.0
acceleration_limits: [20.0, 20.0, 6.0, 6.0, 6.0]
default_family: simple2d
