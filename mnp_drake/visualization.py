"""Pictures people look at: matplotlib PNGs of planar scenes, Meshcat HTML views of 3-D scenes and robots."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from pydrake.geometry import (
    CollisionFilterDeclaration,
    GeometrySet,
    Meshcat,
    MeshcatVisualizer,
    MeshcatVisualizerParams,
    Rgba,
    Role,
    Sphere,
)
from pydrake.math import RigidTransform
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, MultibodyPlant
from pydrake.multibody.tree import ModelInstanceIndex
from pydrake.perception import PointCloud as DrakePointCloud
from pydrake.systems.framework import Diagram, DiagramBuilder

from mnp_drake.collision import CollisionWorld, add_robot_and_scene
from mnp_drake.files import atomic_write_text
from mnp_drake.pointcloud import sample_surface_points
from mnp_drake.robot import RobotSpec
from mnp_drake.scenes import Scene, ShapeKind


def _robot_outline_2d(world: CollisionWorld, q: np.ndarray) -> list[np.ndarray]:
    """Polygons (k, 2) of the robot's collision boxes and circles at ``q``, projected on the xy plane."""
    from pydrake.geometry import Box

    plant = world.plant
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q)
    inspector = world.diagram.scene_graph().model_inspector()
    outlines = []
    for body_index in plant.GetBodyIndices(world.model_instance):
        body = plant.get_body(body_index)
        X_WB = plant.EvalBodyPoseInWorld(context, body)
        for gid in plant.GetCollisionGeometriesForBody(body):
            shape, X_WG = inspector.GetShape(gid), X_WB @ inspector.GetPoseInFrame(gid)
            if isinstance(shape, Box):
                w, d = shape.width() / 2, shape.depth() / 2
                local = np.array([[-w, -d, 0], [w, -d, 0], [w, d, 0], [-w, d, 0], [-w, -d, 0]])
                outlines.append((local @ X_WG.rotation().matrix().T + X_WG.translation())[:, :2])
            elif isinstance(shape, Sphere):
                t = np.linspace(0, 2 * math.pi, 24)
                r = max(shape.radius(), 0.15)
                outlines.append(X_WG.translation()[:2] + r * np.column_stack([np.cos(t), np.sin(t)]))
    return outlines


def plot_scene_2d(
    world: CollisionWorld,
    path: str | Path,
    *,
    point_cloud: np.ndarray | None = None,
    queries: Sequence | None = None,
    paths: Sequence[np.ndarray] = (),
    title: str | None = None,
) -> None:
    """Draw a planar scene (obstacles, cloud, query robots, planned paths) to a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.patches as mpatches
    import matplotlib.pyplot as plt

    spec = world.robot
    if spec.workspace_dim != 2:
        raise ValueError(
            f"robot: plot_scene_2d draws planar robots; {spec.name} is 3-D (use write_scene_html)"
        )
    fig, ax = plt.subplots(figsize=(6, 6))
    for ob in world.scene.obstacles if world.scene is not None else ():
        if ob.kind is ShapeKind.BOX:
            w, x, y, z = ob.quaternion
            yaw = math.degrees(2 * math.atan2(z, w))
            sx, sy = ob.size[0], ob.size[1]
            c, s = math.cos(math.radians(yaw)), math.sin(math.radians(yaw))
            corner = np.array(ob.position[:2]) - np.array([c * sx / 2 - s * sy / 2, s * sx / 2 + c * sy / 2])
            ax.add_patch(mpatches.Rectangle(corner, sx, sy, angle=yaw, color="0.6"))
        else:
            ax.add_patch(mpatches.Circle(ob.position[:2], ob.size[0], color="0.6"))
    if point_cloud is not None and len(point_cloud):
        ax.scatter(point_cloud[:, 0], point_cloud[:, 1], s=1.5, c="k", label="point cloud")
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, q in enumerate(queries or ()):
        col = colors[i % len(colors)]
        for end, style in ((q.start, "-"), (q.goal, "--")):
            for poly in _robot_outline_2d(world, end):
                ax.plot(poly[:, 0], poly[:, 1], style, color=col, lw=1.2)
        ax.plot(*q.start[:2], "o", color=col)
        ax.plot(*q.goal[:2], "*", color=col, ms=10)
    for i, p in enumerate(paths):
        ax.plot(p[:, 0], p[:, 1], "-", color=colors[i % len(colors)], lw=2)
    ax.set_xlim(spec.lower[0], spec.upper[0])
    ax.set_ylim(spec.lower[1], spec.upper[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title or (world.scene.name if world.scene is not None else spec.name))
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)


def build_visual_diagram(
    spec: RobotSpec, scene: Scene | None, meshcat: Meshcat | None, *, time_step: float = 0.0
) -> tuple[DiagramBuilder, MultibodyPlant, ModelInstanceIndex]:
    """A builder with the robot (every planned joint actuated), the obstacles and, given ``meshcat``, a
    MeshcatVisualizer (illustration role); plant finalized. The robot's collision filters (its SRDF's pairs)
    are applied to the plant's contact too: pairs a description declares never to collide often overlap (a
    shoulder's housing and its upper arm), and a simulation that let them touch would push them apart."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, time_step)
    instance = add_robot_and_scene(plant, spec, scene, actuated=True)
    declaration = CollisionFilterDeclaration()
    for a, b in spec.collision_filters:
        declaration.ExcludeBetween(
            GeometrySet(plant.GetCollisionGeometriesForBody(plant.GetBodyByName(a, instance))),
            GeometrySet(plant.GetCollisionGeometriesForBody(plant.GetBodyByName(b, instance))),
        )
    scene_graph.collision_filter_manager().Apply(declaration)
    if meshcat is not None:
        MeshcatVisualizer.AddToBuilder(
            builder, scene_graph, meshcat, MeshcatVisualizerParams(role=Role.kIllustration)
        )
    return builder, plant, instance


def add_point_cloud(
    meshcat: Meshcat,
    points: np.ndarray,
    path: str = "point_cloud",
    rgba: Rgba = Rgba(0.1, 0.1, 0.9, 1.0),
    size: float | None = None,
) -> None:
    """Show a (N, 3) cloud; (N, 2) clouds are drawn in the z = 0 plane."""
    pts = np.asarray(points, dtype=float)
    if pts.shape[1] == 2:
        pts = np.column_stack([pts, np.zeros(len(pts))])
    cloud = DrakePointCloud(len(pts))
    cloud.mutable_xyzs()[:] = pts.T
    extent = float(np.ptp(pts, axis=0).max()) if len(pts) else 1.0
    meshcat.SetObject(path, cloud, point_size=size or max(0.005, extent / 200), rgba=rgba)


def add_polyline(
    meshcat: Meshcat, points: np.ndarray, path: str, rgba: Rgba = Rgba(0.9, 0.2, 0.1, 1.0)
) -> None:
    """A line through (K, 3) points."""
    meshcat.SetLine(path, np.asarray(points, dtype=float).T, line_width=3.0, rgba=rgba)


def body_positions(plant: MultibodyPlant, instance: ModelInstanceIndex, qs: np.ndarray) -> np.ndarray:
    """World positions (K·B, 3) of the robot's B bodies at configurations ``qs`` (K, d)."""
    context = plant.CreateDefaultContext()
    bodies = [plant.get_body(i) for i in plant.GetBodyIndices(instance)]
    out = []
    for q in qs:
        plant.SetPositions(context, instance, q)
        out.extend(plant.EvalBodyPoseInWorld(context, b).translation() for b in bodies)
    return np.asarray(out)


def camera_view(world: CollisionWorld, robot_points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(camera position, target), world frame (m): the target is the middle of the world's obstacles and the
    robot's positions (N, 3); the camera looks at it from the front right and above, from a distance that
    shows them all."""

    obstacles = (
        sample_surface_points(world, 2000, seed=0)
        if world.scene is not None and world.scene.obstacles
        else np.zeros((0, 3))
    )
    if obstacles.shape[1] == 2:
        obstacles = np.column_stack([obstacles, np.zeros(len(obstacles))])
    points = np.concatenate([np.asarray(robot_points, dtype=float).reshape(-1, 3), obstacles])
    lo, hi = points.min(axis=0), points.max(axis=0)
    target = 0.5 * (lo + hi)
    radius = max(0.5 * float(np.linalg.norm(hi - lo)), 1e-3)
    direction = np.array([1.0, -0.8, 0.6]) / np.linalg.norm([1.0, -0.8, 0.6])
    return target + 1.8 * radius * direction, target


def static_html(meshcat: Meshcat, camera: tuple[np.ndarray, np.ndarray] | None = None) -> str:
    """``meshcat.StaticHtml()`` with the camera placed at ``camera`` = (position, target) (world frame, m)
    once the page has loaded (the static page does not keep a camera set through Meshcat's API)."""
    html = meshcat.StaticHtml()
    if camera is None:
        return html
    (px, py, pz), (tx, ty, tz) = (np.asarray(c, dtype=float) for c in camera)
    script = (  # three.js is y-up: world (x, y, z) is (x, z, -y) there
        "<script>window.addEventListener('load', () => setTimeout(() => {"
        f"viewer.camera.position.set({px:.4f}, {pz:.4f}, {-py:.4f});"
        f"viewer.controls.target.set({tx:.4f}, {tz:.4f}, {-ty:.4f});"
        "viewer.controls.update(); viewer.set_dirty();}, 300));</script>\n"
    )
    return html.replace("</body>", script + "</body>", 1)


def densify(path: np.ndarray, per_segment: int = 20) -> np.ndarray:
    """The path's configurations at ``per_segment`` points along each straight joint-space segment: drawn
    through forward kinematics, they give the tool's real path rather than chords between its waypoints."""
    path = np.asarray(path, dtype=float)
    if len(path) < 2:
        return path
    steps = np.linspace(0.0, 1.0, per_segment, endpoint=False)[:, None]
    return np.concatenate([a + steps * (b - a) for a, b in zip(path[:-1], path[1:])] + [path[-1:]])


def end_effector_positions(plant: MultibodyPlant, instance: ModelInstanceIndex, qs: np.ndarray) -> np.ndarray:
    """World positions (K, 3) of the last body of the robot at configurations ``qs`` (K, d)."""
    context = plant.CreateDefaultContext()
    bodies = plant.GetBodyIndices(instance)
    tip = plant.get_body(bodies[-1])
    for index in reversed(bodies):  # the last body with collision geometry is the tool
        if plant.GetCollisionGeometriesForBody(plant.get_body(index)):
            tip = plant.get_body(index)
            break
    out = []
    for q in qs:
        plant.SetPositions(context, instance, q)
        out.append(plant.EvalBodyPoseInWorld(context, tip).translation())
    return np.asarray(out)


def write_scene_html(
    world: CollisionWorld,
    path: str | Path,
    *,
    point_cloud: np.ndarray | None = None,
    queries: Sequence | None = None,
    paths: Sequence[np.ndarray] = (),
) -> None:
    """A self-contained Meshcat HTML view: obstacles, cloud, the robot at the first query's start, start/goal
    markers of each query's tool position, and the tool's trace along each path."""
    meshcat = Meshcat()
    builder, plant, instance = build_visual_diagram(world.robot, world.scene, meshcat)
    diagram: Diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    queries = list(queries or ())
    if queries:
        plant.SetPositions(plant.GetMyMutableContextFromRoot(context), instance, queries[0].start)
    diagram.ForcedPublish(context)
    if point_cloud is not None and len(point_cloud):
        add_point_cloud(meshcat, point_cloud)
    marker = 0.015 * world.robot.workspace_extent
    for i, q in enumerate(queries):
        ends = end_effector_positions(plant, instance, np.stack([q.start, q.goal]))
        for name, p, rgba in (
            ("start", ends[0], Rgba(0.1, 0.8, 0.1, 1)),
            ("goal", ends[1], Rgba(0.9, 0.6, 0.0, 1)),
        ):
            meshcat.SetObject(f"queries/{i}/{name}", Sphere(marker), rgba)
            meshcat.SetTransform(f"queries/{i}/{name}", RigidTransform(p))
    for i, p in enumerate(paths):
        add_polyline(meshcat, end_effector_positions(plant, instance, densify(p)), f"paths/{i}")
    shown = [q.start for q in queries] + [q.goal for q in queries] + [w for p in paths for w in p]
    camera = camera_view(
        world, body_positions(plant, instance, np.asarray(shown).reshape(-1, world.robot.dim))
    )
    atomic_write_text(path, static_html(meshcat, camera))
