"""The compiled sphere check: its sphere model covers the robot's collision geometry, and its answers are
Drake's."""

import importlib.resources

import numpy as np
import pytest
from pydrake.geometry import Box, Capsule, Convex, Cylinder, Ellipsoid, Sphere
from pydrake.math import RigidTransform
from pydrake.multibody.plant import CoulombFriction
from pydrake.planning import RobotDiagramBuilder, SceneGraphCollisionChecker

from mnp_drake.collision import Collision, make_world, world_from_checker
from mnp_drake.fastcheck import COLLIDING, FREE, UNKNOWN
from mnp_drake.robot import get_robot, robots_root
from mnp_drake.scenes import Scene, box_obstacle, make_scene
from mnp_drake.spheres import SphereFit, cover_shape

SMALL_ROBOTS = [
    ("point2d", "simple2d"),
    ("rigid2d", "simple2d"),
    ("link2", "simple2d"),
    ("link3", "simple2d"),
    ("point3d", "complex3d"),
]


def _surface(shape, rng: np.random.Generator, n: int = 4000) -> np.ndarray:
    """Points on the surface of a Drake shape (and, for meshes, of the convex hull Drake collides), shape (n',
    3)."""
    u = rng.normal(size=(n, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    if isinstance(shape, Sphere):
        return u * shape.radius()
    if isinstance(shape, Ellipsoid):
        return u * np.array([shape.a(), shape.b(), shape.c()])
    if isinstance(shape, Box):
        half = 0.5 * np.array([shape.width(), shape.depth(), shape.height()])
        p = rng.uniform(-1, 1, (n, 3))
        face = rng.integers(0, 3, n)
        p[np.arange(n), face] = np.sign(p[np.arange(n), face])
        return p * half
    if isinstance(shape, Capsule):
        h, r = 0.5 * shape.length(), shape.radius()
        angle = rng.uniform(0, 2 * np.pi, n)
        side = np.c_[r * np.cos(angle), r * np.sin(angle), rng.uniform(-h, h, n)]
        caps = u * r + np.c_[np.zeros((n, 2)), np.where(u[:, 2] >= 0, h, -h)]
        return np.concatenate([side, caps])
    if isinstance(shape, Cylinder):
        angle = rng.uniform(0, 2 * np.pi, n)
        z = rng.uniform(-0.5, 0.5, n) * shape.length()
        r = shape.radius() * np.sqrt(rng.uniform(0, 1, n))
        side = rng.uniform(0, 1, n) < 0.6
        r[side] = shape.radius()
        z[~side] = np.sign(z[~side]) * 0.5 * shape.length()
        return np.c_[r * np.cos(angle), r * np.sin(angle), z]
    hull = shape.GetConvexHull()
    vertices = np.array([hull.vertex(i) for i in range(hull.num_vertices())])
    points = [vertices]
    for f in range(hull.num_faces()):
        polygon = hull.element(f)
        ids = [polygon.vertex(k) for k in range(polygon.num_vertices())]
        for k in range(1, len(ids) - 1):
            a, b, c = vertices[ids[0]], vertices[ids[k]], vertices[ids[k + 1]]
            s, t = rng.uniform(0, 1, (2, 20))
            flip = s + t > 1
            s[flip], t[flip] = 1 - s[flip], 1 - t[flip]
            points.append(a + np.outer(s, b - a) + np.outer(t, c - a))
    return np.concatenate(points)


PANDA_MESHES = ["link0", "link5", "hand", "finger"]


@pytest.mark.parametrize(
    "shape",
    [
        Box(2.5, 0.1, 0.1),
        Box(0.3, 0.2, 0.1),
        Cylinder(0.05, 0.3),
        Capsule(0.05, 0.4),
        Ellipsoid(0.1, 0.2, 0.3),
        Sphere(0.1),
    ]
    + PANDA_MESHES,
    ids=lambda s: s if isinstance(s, str) else type(s).__name__,
)
def test_sphere_cover_contains_each_shapes_surface(shape, tmp_path, monkeypatch):
    monkeypatch.setenv("MNP_DRAKE_CACHE", str(tmp_path))
    if isinstance(shape, str):
        with importlib.resources.as_file(
            robots_root() / "panda" / "meshes" / "collision" / f"{shape}.obj"
        ) as path:
            shape = Convex(str(path))
    rng = np.random.default_rng(0)
    fit = SphereFit(max_spheres_per_shape=8, levels=2)
    cover = cover_shape(shape, fit)
    points = _surface(shape, rng)
    for level_spheres in (cover.leaves, cover.spheres[: cover.roots, :4]):
        gap = (
            np.linalg.norm(points[:, None, :] - level_spheres[None, :, :3], axis=2)
            - level_spheres[None, :, 3]
        )
        assert np.all(gap.min(axis=1) <= 0.0), "a surface point lies outside every sphere"
    inner = cover.spheres[cover.spheres[:, 7] >= 0][:, 4:]
    if len(inner) and not isinstance(shape, (Convex,)):
        # inner spheres lie inside the shape: no surface point strictly inside one of them
        depth = inner[None, :, 3] - np.linalg.norm(points[:, None, :] - inner[None, :, :3], axis=2)
        assert depth.max() <= 1e-6
    assert cover_shape(shape, fit).spheres.shape == cover.spheres.shape  # read back from the cache
    assert any(tmp_path.rglob("*.npz"))


@pytest.mark.parametrize("robot,family", SMALL_ROBOTS + [("panda", "panda_cubes")])
def test_fast_answers_equal_drakes_on_random_configurations_and_edges(robot, family):
    scene = make_scene(family, 3)
    fast = make_world(robot, scene, parallelism=1)
    drake = make_world(robot, scene, parallelism=1, collision=Collision.DRAKE)
    assert fast.sphere_checker() is not None and drake.sphere_checker() is None
    rng = np.random.default_rng(7)
    n = 300 if robot == "panda" else 2000
    qs = fast.robot.sample_uniform(rng, n)
    np.testing.assert_array_equal(fast.are_free(qs), drake.are_free(qs))
    codes = fast.sphere_checker().classify(qs)
    assert (codes == FREE).any() and (codes == COLLIDING).any()
    m = 60 if robot == "panda" else 300
    starts = fast.robot.sample_uniform(rng, m)
    span = fast.robot.upper_array - fast.robot.lower_array
    ends = np.clip(
        starts + rng.normal(size=starts.shape) * 0.05 * span, fast.robot.lower_array, fast.robot.upper_array
    )
    expected_edges = drake.edges_are_free(starts, ends)
    np.testing.assert_array_equal(fast.edges_are_free(starts, ends), expected_edges)
    assert fast.drake_configurations < fast.configurations_checked
    # the one-query paths (what OMPL's callbacks call) answer and count as the batch does
    counted = fast.configurations_checked
    one = [fast.is_free(q) for q in qs[:100]]
    np.testing.assert_array_equal(one, drake.are_free(qs[:100]))
    assert fast.configurations_checked == counted + 100
    counted = fast.configurations_checked
    one = [fast.edge_is_free(a, b) for a, b in zip(starts, ends)]
    np.testing.assert_array_equal(one, expected_edges)
    assert fast.configurations_checked <= counted + drake._edge_configurations(starts, ends)


def test_configurations_in_contact_are_left_to_drake_and_answered_as_drake_does():
    """A point robot moved across a box's face in 0.1 mm steps: the spheres leave the contact band to Drake,
    and every answer there is Drake's."""
    scene = Scene((box_obstacle("block", (0.0, 0.0, 0.0), (5.0, 5.0, 1.0)),))
    fast = make_world("point2d", scene, parallelism=1)
    drake = make_world("point2d", scene, parallelism=1, collision="drake")
    radius, pad = 0.01, fast.robot.env_collision_padding
    xs = 2.5 + radius + pad + np.linspace(-2e-3, 2e-3, 41)
    qs = np.c_[xs, np.zeros_like(xs)]
    codes = fast.sphere_checker().classify(qs)
    assert (codes == UNKNOWN).any() and (codes == FREE).any() and (codes == COLLIDING).any()
    np.testing.assert_array_equal(fast.are_free(qs), drake.are_free(qs))
    np.testing.assert_array_equal([fast.is_free(q) for q in qs], drake.are_free(qs))
    before = fast.drake_configurations
    fast.is_free(qs[np.flatnonzero(codes == UNKNOWN)[0]])
    assert fast.drake_configurations == before + 1


def test_a_configuration_of_the_wrong_size_is_a_value_error_naming_it():
    world = make_world("point2d", make_scene("simple2d", 0), parallelism=1)
    with pytest.raises(ValueError, match=r"q: expected a configuration of shape \(2,\)"):
        world.is_free(np.zeros(3))
    with pytest.raises(ValueError, match="b: expected a configuration"):
        world.edge_is_free(np.zeros(2), np.zeros(1))


def test_an_edge_that_crosses_an_obstacle_between_its_ends_is_not_free():
    world = make_world(
        "point2d", Scene((box_obstacle("wall", (0.0, 0.0, 0.0), (0.4, 10.0, 1.0)),)), parallelism=1
    )
    a, b = np.array([-3.0, 0.0]), np.array([3.0, 0.0])
    assert world.is_free(a) and world.is_free(b)
    assert not world.edge_is_free(a, b)
    assert world.edge_is_free(a, np.array([-3.0, 4.0]))


def test_forward_kinematics_matches_drakes_body_poses():
    world = make_world("panda", make_scene("panda_mbm", 0), parallelism=1)
    fast = world.sphere_checker()
    plant = world.plant
    context = plant.CreateDefaultContext()
    for q in world.robot.sample_uniform(np.random.default_rng(2), 5):
        plant.SetPositions(context, q)
        rotations, translations = fast.body_poses(q)
        for name, R, p in zip(fast.body_names, rotations, translations):
            X = plant.EvalBodyPoseInWorld(context, plant.GetBodyByName(name))
            np.testing.assert_allclose(X.translation(), p, atol=1e-9)
            np.testing.assert_allclose(X.rotation().matrix(), R, atol=1e-9)


def test_a_users_own_checker_gets_the_fast_path_with_drakes_answers():
    builder = RobotDiagramBuilder(time_step=0.0)
    spec = get_robot("link2")
    spec.add_to_plant(builder.plant())
    plant = builder.plant()
    for k, (x, y) in enumerate([(4.0, 0.0), (-3.0, 5.0), (0.0, -6.0)]):
        plant.RegisterCollisionGeometry(
            plant.world_body(),
            RigidTransform([x, y, 0.0]),
            Cylinder(1.5, 2.0),
            f"post{k}",
            CoulombFriction(0.9, 0.8),
        )
    plant.Finalize()
    diagram = builder.Build()
    checker = SceneGraphCollisionChecker(
        model=diagram,
        robot_model_instances=[plant.GetModelInstanceByName("link2")],
        edge_step_size=0.05,
        env_collision_padding=0.01,
        self_collision_padding=0.0,
    )
    world = world_from_checker(None, checker)
    assert world.collision is Collision.SPHERES and world.sphere_checker().num_obstacles == 3
    qs = world.robot.sample_uniform(np.random.default_rng(4), 2000)
    expected = np.asarray(checker.CheckConfigsCollisionFree(list(qs), parallelize=False), dtype=bool)
    np.testing.assert_array_equal(world.are_free(qs), expected)
    assert 0 < expected.mean() < 1


def test_a_checker_with_its_own_metric_is_checked_by_drake_alone():
    builder = RobotDiagramBuilder(time_step=0.0)
    get_robot("point2d").add_to_plant(builder.plant())
    builder.plant().Finalize()
    diagram = builder.Build()
    checker = SceneGraphCollisionChecker(
        model=diagram,
        robot_model_instances=[diagram.plant().GetModelInstanceByName("point2d")],
        edge_step_size=0.1,
        env_collision_padding=0.0,
        self_collision_padding=0.0,
        configuration_distance_function=lambda a, b: 2.0 * float(np.linalg.norm(b - a)),
    )
    world = world_from_checker(None, checker)
    assert world.sphere_checker() is None and world.collision is Collision.DRAKE
    assert world.is_free(np.zeros(2))


def test_a_certified_edge_that_crosses_a_thin_wall_between_two_fixed_steps_is_not_free():
    """point2d's edge step is 0.3 m: an edge of one step over a 5 cm wall has both checked ends clear, so the
    fixed step calls it free; the certified walk on the spheres (and Drake behind it) must not."""
    scene = Scene((box_obstacle("wall", (0.0, 0.0, 0.0), (0.05, 4.0, 1.0)),))
    a, b = np.array([-0.149, 0.0]), np.array([0.149, 0.0])
    fixed = make_world("point2d", scene, env_collision_padding=0.0)
    assert fixed.edge_is_free(a, b)
    certified = make_world("point2d", scene, edge_check="certified")
    assert certified.sphere_checker().can_certify
    assert not certified.edge_is_free(a, b)
    beside = np.array([-0.149, 3.0]), np.array([0.149, 3.0])
    assert certified.edge_is_free(*beside)
    codes = certified.sphere_checker().certify_edges(np.stack([beside[0]]), np.stack([beside[1]]), 2e-5)
    assert codes[0] == FREE  # proven by the spheres alone
