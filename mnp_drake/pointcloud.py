"""Obstacle point clouds: area-weighted samples on obstacle surfaces read from SceneGraph, or a simulated
depth camera (``RgbdSensor`` with a headless VTK renderer) with the robot's own points removed.

A cloud is an array of shape (N, 2) for planar robots (the boundary of the obstacles' cross-section with the
z = 0 plane the robot moves in) or (N, 3), in metres, world frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.geometry import (
    Box,
    Capsule,
    Cylinder,
    GeometryInstance,
    ProximityProperties,
    Role,
    SceneGraph,
    Shape,
    Sphere,
)
from pydrake.math import RigidTransform

from mnp_drake.collision import CollisionWorld, add_robot_and_scene


def default_num_points(world: CollisionWorld) -> int:
    """The robot's ``cloud_points`` (the paper's sizes: 1400 planar, 1000 in 3-D, 500 for the Panda)."""
    return world.robot.cloud_points


def obstacle_geometries(world: CollisionWorld) -> list[tuple[Shape, RigidTransform]]:
    """(shape, X_WG) of every proximity geometry that is not part of the robot, read from SceneGraph."""
    plant, checker = world.plant, world.checker
    inspector = world.diagram.scene_graph().model_inspector()
    plant_context = plant.CreateDefaultContext()
    out = []
    for gid in inspector.GetAllGeometryIds(Role.kProximity):
        body = plant.GetBodyFromFrameId(inspector.GetFrameId(gid))
        if body is not None and checker.IsPartOfRobot(body):
            continue
        X_FG = inspector.GetPoseInFrame(gid)
        X_WF = RigidTransform() if body is None else plant.EvalBodyPoseInWorld(plant_context, body)
        out.append((inspector.GetShape(gid), X_WF @ X_FG))
    return out


def _box_faces(size: np.ndarray) -> tuple[np.ndarray, list[tuple[int, float, int, int]]]:
    """Areas and (normal axis, sign, u axis, v axis) of a box's six faces."""
    faces, areas = [], []
    for axis in range(3):
        u, v = [a for a in range(3) if a != axis]
        for sign in (-1.0, 1.0):
            faces.append((axis, sign, u, v))
            areas.append(size[u] * size[v])
    return np.asarray(areas), faces


def _area(shape: Shape) -> float:
    if isinstance(shape, Box):
        return float(_box_faces(np.array([shape.width(), shape.depth(), shape.height()]))[0].sum())
    if isinstance(shape, Sphere):
        return 4 * math.pi * shape.radius() ** 2
    if isinstance(shape, Cylinder):
        r, h = shape.radius(), shape.length()
        return 2 * math.pi * r * h + 2 * math.pi * r**2
    if isinstance(shape, Capsule):
        r, h = shape.radius(), shape.length()
        return 2 * math.pi * r * h + 4 * math.pi * r**2
    raise ValueError(
        f"obstacle shape: {type(shape).__name__} is not supported; expected Box, Sphere, Cylinder or Capsule"
    )


def _unit_vectors(rng: np.random.Generator, n: int) -> np.ndarray:
    v = rng.normal(size=(n, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def _sample_shape(shape: Shape, n: int, rng: np.random.Generator) -> np.ndarray:
    """``n`` points uniform by area on ``shape`` 's surface, in the geometry frame, shape (n, 3)."""
    if isinstance(shape, Box):
        size = np.array([shape.width(), shape.depth(), shape.height()])
        areas, faces = _box_faces(size)
        which = rng.choice(6, size=n, p=areas / areas.sum())
        pts = (rng.random((n, 3)) - 0.5) * size
        for k, (axis, sign, _, _) in enumerate(faces):
            pts[which == k, axis] = sign * size[axis] / 2
        return pts
    if isinstance(shape, Sphere):
        return shape.radius() * _unit_vectors(rng, n)
    if isinstance(shape, (Cylinder, Capsule)):
        r, h = shape.radius(), shape.length()
        side = 2 * math.pi * r * h
        ends = 2 * math.pi * r**2 if isinstance(shape, Cylinder) else 4 * math.pi * r**2
        on_side = rng.random(n) < side / (side + ends)
        pts = np.empty((n, 3))
        k = int(on_side.sum())
        phi = rng.uniform(0, 2 * math.pi, k)
        pts[on_side] = np.column_stack([r * np.cos(phi), r * np.sin(phi), rng.uniform(-h / 2, h / 2, k)])
        m = n - k
        if isinstance(shape, Cylinder):
            rad = r * np.sqrt(rng.random(m))
            phi = rng.uniform(0, 2 * math.pi, m)
            z = np.where(rng.random(m) < 0.5, -h / 2, h / 2)
            pts[~on_side] = np.column_stack([rad * np.cos(phi), rad * np.sin(phi), z])
        else:
            u = r * _unit_vectors(rng, m)
            u[:, 2] += np.sign(u[:, 2]) * h / 2
            pts[~on_side] = u
        return pts
    raise ValueError(
        f"obstacle shape: {type(shape).__name__} is not supported; expected Box, Sphere, Cylinder or Capsule"
    )


def _cross_section(shape: Shape, X_WG: RigidTransform) -> tuple[str, np.ndarray, float] | None:
    """The boundary of the shape's section with z = 0: ("polygon", corners (4, 2), perimeter) or ("circle",
    centre, radius); None when the shape does not reach the plane. Shapes must stand upright (their z axis
    along the world's)."""
    R, p = X_WG.rotation().matrix(), X_WG.translation()
    upright = abs(abs(R[2, 2]) - 1.0) < 1e-9
    if isinstance(shape, Sphere):
        r2 = shape.radius() ** 2 - p[2] ** 2
        return ("circle", p[:2], math.sqrt(r2)) if r2 > 0 else None
    if not upright:
        raise ValueError("obstacle pose: a planar scene needs upright obstacles (z axis along the world's z)")
    if isinstance(shape, Box):
        w, d, h = shape.width(), shape.depth(), shape.height()
        if abs(p[2]) >= h / 2:
            return None
        local = np.array([[-w, -d], [w, -d], [w, d], [-w, d]]) / 2
        corners = p[:2] + local @ R[:2, :2].T
        return ("polygon", corners, 2 * (w + d))
    if isinstance(shape, (Cylinder, Capsule)):
        r, h = shape.radius(), shape.length()
        reach = h / 2 + (r if isinstance(shape, Capsule) else 0.0)
        if abs(p[2]) >= reach:
            return None
        if isinstance(shape, Capsule) and abs(p[2]) > h / 2:
            r = math.sqrt(r**2 - (abs(p[2]) - h / 2) ** 2)
        return ("circle", p[:2], r)
    raise ValueError(f"obstacle shape: {type(shape).__name__} is not supported in a planar scene")


def _section_length(section: tuple[str, np.ndarray, float]) -> float:
    kind, _, size = section
    return size if kind == "polygon" else 2 * math.pi * size


def _sample_section(section: tuple[str, np.ndarray, float], n: int, rng: np.random.Generator) -> np.ndarray:
    kind, data, size = section
    if kind == "circle":
        phi = rng.uniform(0, 2 * math.pi, n)
        return data + size * np.column_stack([np.cos(phi), np.sin(phi)])
    edges = np.roll(data, -1, axis=0) - data
    lengths = np.linalg.norm(edges, axis=1)
    which = rng.choice(4, size=n, p=lengths / lengths.sum())
    t = rng.random(n)[:, None]
    return data[which] + t * edges[which]


def sample_surface_points(
    world: CollisionWorld, num_points: int | None = None, *, seed: int | np.random.Generator = 0
) -> np.ndarray:
    """Area-weighted samples on the obstacles' surfaces (or, for planar robots, on the boundary of their
    section with z = 0).

    Args:
        world: the robot and its obstacles; obstacle geometry is read from its SceneGraph.
        num_points: N; default :func:`default_num_points`.
        seed: a seed or a numpy Generator.

    Returns:
        (N, 2) for planar robots, (N, 3) otherwise (m, world frame). An empty scene gives an (0, dim) array.
    """
    rng = np.random.default_rng(seed)
    n = default_num_points(world) if num_points is None else int(num_points)
    if n < 0:
        raise ValueError(f"num_points: expected a non-negative count, got {num_points}")
    geoms = obstacle_geometries(world)
    dim = world.robot.workspace_dim
    if dim == 2:
        sections = [s for s in (_cross_section(shape, X) for shape, X in geoms) if s is not None]
        if not sections:
            return np.zeros((0, 2))
        weights = np.array([_section_length(s) for s in sections])
        counts = rng.multinomial(n, weights / weights.sum())
        return np.concatenate([_sample_section(s, c, rng) for s, c in zip(sections, counts)])
    if not geoms:
        return np.zeros((0, 3))
    weights = np.array([_area(shape) for shape, _ in geoms])
    counts = rng.multinomial(n, weights / weights.sum())
    parts = []
    for (shape, X_WG), c in zip(geoms, counts):
        local = _sample_shape(shape, int(c), rng)
        parts.append(local @ X_WG.rotation().matrix().T + X_WG.translation())
    return np.concatenate(parts)


@dataclass(frozen=True)
class DepthCameraOptions:
    """A simulated depth camera looking at the scene.

    Attributes:
        position: camera position in the world (m).
        target: the point it looks at (m).
        width, height: image size (pixels).
        fov_y: vertical field of view (rad).
        depth_range: (near, far) clipping of the depth sensor (m).
    """

    position: tuple[float, float, float] = (1.6, 0.0, 1.0)
    target: tuple[float, float, float] = (0.4, 0.0, 0.2)
    width: int = 320
    height: int = 240
    fov_y: float = math.pi / 3
    depth_range: tuple[float, float] = (0.1, 5.0)


def depth_camera_points(
    world: CollisionWorld,
    q: np.ndarray,
    options: DepthCameraOptions = DepthCameraOptions(),
    *,
    num_points: int | None = None,
    seed: int | np.random.Generator = 0,
) -> np.ndarray:
    """Points seen by a headless depth camera (VTK renderer), with the robot's own points removed.

    The robot stands at configuration ``q``; pixels whose render label belongs to a robot body are dropped.
    Only for 3-D scenes. When ``num_points`` is given the cloud is subsampled to that many points.

    Returns:
        (N, 3) points in the world frame (m).
    """
    from pydrake.geometry import (
        ClippingRange,
        ColorRenderCamera,
        DepthRange,
        DepthRenderCamera,
        MakeRenderEngineVtk,
        RenderCameraCore,
        RenderEngineVtkParams,
    )
    from pydrake.math import RotationMatrix
    from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
    from pydrake.perception import BaseField, DepthImageToPointCloud
    from pydrake.systems.framework import DiagramBuilder
    from pydrake.systems.sensors import CameraInfo, RgbdSensor

    if world.robot.workspace_dim != 3:
        raise ValueError(f"robot: a depth camera needs a 3-D scene; {world.robot.name} is planar")
    if world.scene is None:
        raise ValueError("world: a depth camera needs the CollisionWorld's scene (build it with make_world)")
    q = world.robot.validate_configuration(q, "q")
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
    instance = add_robot_and_scene(plant, world.robot, world.scene)
    scene_graph.AddRenderer("vtk", MakeRenderEngineVtk(RenderEngineVtkParams()))
    info = CameraInfo(options.width, options.height, options.fov_y)
    core = RenderCameraCore("vtk", info, ClippingRange(0.01, 10.0), RigidTransform())
    depth_camera = DepthRenderCamera(core, DepthRange(*options.depth_range))
    color_camera = ColorRenderCamera(core, False)
    eye, target = np.asarray(options.position, float), np.asarray(options.target, float)
    z = (target - eye) / np.linalg.norm(target - eye)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x = x / np.linalg.norm(x) if np.linalg.norm(x) > 1e-9 else np.array([0.0, 1.0, 0.0])
    y = np.cross(z, x)
    X_WC = RigidTransform(RotationMatrix(np.column_stack([x, y, z])), eye)
    sensor = builder.AddSystem(RgbdSensor(scene_graph.world_frame_id(), X_WC, color_camera, depth_camera))
    builder.Connect(scene_graph.get_query_output_port(), sensor.query_object_input_port())
    to_cloud = builder.AddSystem(DepthImageToPointCloud(info, fields=BaseField.kXYZs))
    builder.Connect(sensor.depth_image_32F_output_port(), to_cloud.depth_image_input_port())
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant.SetPositions(plant.GetMyMutableContextFromRoot(context), instance, q)
    label = (
        sensor.label_image_output_port().Eval(sensor.GetMyContextFromRoot(context)).data[:, :, 0].reshape(-1)
    )
    to_cloud_context = to_cloud.GetMyContextFromRoot(context)
    to_cloud.camera_pose_input_port().FixValue(to_cloud_context, X_WC)
    xyz = to_cloud.point_cloud_output_port().Eval(to_cloud_context).xyzs().T
    robot_labels = {int(b) for b in plant.GetBodyIndices(instance)}
    keep = np.isfinite(xyz).all(axis=1) & ~np.isin(label, list(robot_labels))
    pts = xyz[keep]
    if num_points is not None and len(pts) > num_points:
        pts = pts[np.random.default_rng(seed).choice(len(pts), size=num_points, replace=False)]
    return pts


def obstacle_occupancy(world: CollisionWorld, points: np.ndarray) -> np.ndarray:
    """Whether each workspace point lies inside an obstacle (not the robot): (n,) bool, for points (n, wd) in
    metres (planar points lie in the z = 0 plane). Asks SceneGraph for the signed distance to each point, in a
    SceneGraph that holds the world's obstacles only."""
    points = np.asarray(points, dtype=float)
    dim = world.robot.workspace_dim
    if points.ndim != 2 or points.shape[1] != dim:
        raise ValueError(f"points: expected shape (n, {dim}), got {points.shape}")
    scene_graph = SceneGraph()
    source = scene_graph.RegisterSource("obstacles")
    for i, (shape, X_WG) in enumerate(obstacle_geometries(world)):
        geometry = GeometryInstance(X_WG, shape, f"obstacle_{i}")
        geometry.set_proximity_properties(ProximityProperties())
        scene_graph.RegisterAnchoredGeometry(source, geometry)
    query = scene_graph.get_query_output_port().Eval(scene_graph.CreateDefaultContext())
    p3 = points if dim == 3 else np.column_stack([points, np.zeros(len(points))])
    return np.array([bool(query.ComputeSignedDistanceToPoint(p, 0.0)) for p in p3], dtype=bool)
