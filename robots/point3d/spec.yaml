name: point3d
model: point3d.urdf
workspace_dim: 3
edge_step_size: 0.05
env_collision_padding: 0.0
self_collision_padding: 0.0
acceleration_limits: [20.0, 20.0, 20.0]
default_family: complex3d
