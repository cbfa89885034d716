import numpy as np
import pytest
from pydrake.geometry import Role

from mnp_drake.collision import make_world
from mnp_drake.pointcloud import depth_camera_points, sample_surface_points
from mnp_drake.scenes import Obstacle, Scene, ShapeKind, box_obstacle, make_scene


def signed_distances(world, points):
    """Distance of each point to the nearest obstacle surface, by Drake's signed-distance query (asked of the
    obstacles beside a point robot: the query does not handle every robot mesh)."""
    if world.robot.workspace_dim == 3:
        world = make_world("point3d", world.scene)
    diagram = world.diagram
    context = diagram.CreateDefaultContext()
    sg = diagram.scene_graph()
    query = sg.get_query_output_port().Eval(sg.GetMyContextFromRoot(context))
    inspector = query.inspector()
    robot_geoms = {
        g
        for b in world.plant.GetBodyIndices(world.model_instance)
        for g in world.plant.GetCollisionGeometriesForBody(world.plant.get_body(b))
    }
    out = []
    for p in points:
        p3 = np.append(p, 0.0) if len(p) == 2 else p
        ds = [
            r.distance
            for r in query.ComputeSignedDistanceToPoint(p3, threshold=10.0)
            if r.id_G not in robot_geoms
        ]
        out.append(min(ds, key=abs))
    assert inspector.NumGeometriesWithRole(Role.kProximity) > 0
    return np.asarray(out)


MIXED = Scene(
    (
        box_obstacle("box", (0.5, 0.2, 0.3), (0.2, 0.3, 0.1), yaw=0.4),
        Obstacle(ShapeKind.SPHERE, (0.1,), (0.0, 0.5, 0.5), name="ball"),
        Obstacle(ShapeKind.CYLINDER, (0.05, 0.3), (-0.4, 0.0, 0.4), (0.92, 0.38, 0.0, 0.0), name="can"),
        Obstacle(ShapeKind.CAPSULE, (0.04, 0.2), (0.0, -0.5, 0.6), (0.7, 0.0, 0.7, 0.0), name="pill"),
    )
)


def test_surface_points_lie_on_every_primitive():
    world = make_world("point3d", MIXED)
    pts = sample_surface_points(world, 400, seed=3)
    assert pts.shape == (400, 3)
    assert np.abs(signed_distances(world, pts)).max() < 1e-6


@pytest.mark.parametrize(
    "robot, family, n",
    [("point2d", "simple2d", 1400), ("point3d", "complex3d", 1000), ("panda", "panda_shelves", 500)],
)
def test_family_clouds_default_size_reproducible_on_surfaces(robot, family, n):
    world = make_world(robot, make_scene(family, 7))
    a = sample_surface_points(world, seed=11)
    assert a.shape == (n, world.robot.workspace_dim)
    np.testing.assert_array_equal(a, sample_surface_points(world, seed=11))
    assert not np.array_equal(a, sample_surface_points(world, seed=12))
    assert np.abs(signed_distances(world, a[:150])).max() < 1e-6


def test_planar_cloud_is_the_section_boundary():
    world = make_world("point2d", make_scene("simple2d", 1))
    pts = sample_surface_points(world, 300, seed=0)
    # every point is on a block's edge: distance 2.5 from its centre along one axis, at most 2.5 along the
    # other
    centres = np.array([o.position[:2] for o in world.scene.obstacles])
    d = np.abs(pts[:, None, :] - centres[None])
    on_edge = (np.isclose(d.max(axis=2), 2.5, atol=1e-9)).any(axis=1)
    assert on_edge.all()


def test_depth_camera_sees_obstacles_not_the_robot():
    scene = Scene(
        (
            box_obstacle("table", (0.5, 0.0, -0.02), (1.0, 1.0, 0.04)),
            box_obstacle("cube", (0.5, 0.3, 0.3), (0.1, 0.1, 0.1)),
        )
    )
    world = make_world("panda", scene)
    q = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
    pts = depth_camera_points(world, q, num_points=300, seed=0)
    assert len(pts) == 300
    # each point is on an obstacle surface, up to the depth image's resolution
    assert np.abs(signed_distances(world, pts)).max() < 0.01
    with pytest.raises(ValueError, match="3-D"):
        depth_camera_points(make_world("point2d", make_scene("simple2d", 0)), np.zeros(2))
