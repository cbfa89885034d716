"""Certified edge checks: the bounds from the plant hold, a graze between fixed steps is caught, nothing
called free collides when re-checked finely, and planners on a certified world give paths that re-check
free."""

import numpy as np
import pytest
from pydrake.geometry import Box, Convex, Mesh, Sphere
from pydrake.multibody.tree import BodyIndex

from mnp_drake.certified import fuzz_edges
from mnp_drake.collision import EdgeCheck, make_world, recheck_world
from mnp_drake.ompl_planners import OmplOptions, RRTConnect
from mnp_drake.paths import is_feasible
from mnp_drake.planning import PlanningProblem
from mnp_drake.queries import sample_queries
from mnp_drake.robot import available_robots, get_robot
from mnp_drake.scenes import Scene, box_obstacle, make_scene


def _geometry_points(shape) -> np.ndarray:
    """Points of a shape's surface in its own frame: box corners, hull vertices, or 26 points on a sphere-like
    shape's bounding sphere."""
    if isinstance(shape, Box):
        h = np.array([shape.width(), shape.depth(), shape.height()]) / 2
        return np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * h
    if isinstance(shape, (Convex, Mesh)):
        hull = shape.GetConvexHull()
        return np.array([hull.vertex(i) for i in range(hull.num_vertices())])
    r = shape.radius() if isinstance(shape, Sphere) else max(shape.radius(), 0.5 * shape.length())
    dirs = np.array(
        [[x, y, z] for x in (-1, 0, 1) for y in (-1, 0, 1) for z in (-1, 0, 1) if (x, y, z) != (0, 0, 0)],
        dtype=float,
    )
    return r * dirs / np.linalg.norm(dirs, axis=1, keepdims=True)


@pytest.mark.parametrize("robot", sorted(available_robots()))
def test_bounds_from_the_plant_exceed_finite_difference_speeds(robot):
    world = make_world(robot, None, edge_check="certified")
    bounds = world.certified_checker().bounds
    plant, inspector = world.plant, world.diagram.scene_graph().model_inspector()
    context = plant.CreateDefaultContext()
    points = {}
    for row, b in enumerate(bounds.bodies):
        body = plant.get_body(BodyIndex(int(b)))
        pts = [
            inspector.GetPoseInFrame(g).multiply(_geometry_points(inspector.GetShape(g)).T).T
            for g in plant.GetCollisionGeometriesForBody(body)
        ]
        points[row] = (body, np.concatenate(pts))
    rng = np.random.default_rng(0)
    spec, h = world.robot, 1e-6
    for q in spec.sample_uniform(rng, 20):
        for i in range(spec.dim):
            dq = np.zeros(spec.dim)
            dq[i] = h if q[i] + h <= spec.upper[i] else -h
            for row, (body, pts) in points.items():
                plant.SetPositions(context, q)
                before = plant.EvalBodyPoseInWorld(context, body).multiply(pts.T).T
                plant.SetPositions(context, q + dq)
                after = plant.EvalBodyPoseInWorld(context, body).multiply(pts.T).T
                speed = np.linalg.norm(after - before, axis=1).max() / h
                assert speed <= bounds.rates[row, i] * (1 + 1e-6) + 1e-6, (
                    robot,
                    row,
                    i,
                    speed,
                    bounds.rates[row, i],
                )
                if not bounds.ancestors[row, i]:
                    assert speed < 1e-6


def test_a_graze_between_fixed_steps_is_caught():
    # a 0.2 m wall half-way between two samples of a 1 m edge step: the fixed-step check misses it
    scene = Scene((box_obstacle("wall", (0.5, 0.0, 0.0), (0.2, 4.0, 1.0)),))
    fixed = make_world("point2d", scene, edge_step_size=1.0, env_collision_padding=0.0)
    certified = make_world("point2d", scene, edge_step_size=1.0, edge_check="certified")
    a, b = np.array([-3.0, 0.0]), np.array([3.0, 0.0])
    assert fixed.edge_is_free(a, b)
    assert not certified.edge_is_free(a, b)
    assert certified.edge_is_free(np.array([-3.0, 0.0]), np.array([-3.0, 1.5]))  # beside the wall
    assert certified.edge_check is EdgeCheck.CERTIFIED
    with pytest.raises(ValueError, match="safety_margin"):
        make_world("point2d", scene, edge_check="certified", safety_margin=-1.0)


@pytest.mark.parametrize("robot, edges", [("link2", 75), ("rigid2d", 75), ("panda", 30)])
def test_seeded_mini_fuzz_no_edge_called_free_collides(robot, edges):
    spec = get_robot(robot)
    rng = np.random.default_rng(1)
    called_free = 0
    for env in (0, 1):
        scene = make_scene(spec.default_family, env)
        certified = make_world(spec, scene, edge_check="certified")
        reference = make_world(
            spec,
            scene,
            edge_step_size=spec.edge_step_size / 10,
            env_collision_padding=0.0,
            self_collision_padding=0.0,
        )
        result = fuzz_edges(certified, reference, edges, rng)
        assert result.false_free == 0, (robot, env)
        called_free += result.called_free
    assert called_free >= 5  # the check is not vacuous


def test_planning_on_a_certified_world_rechecks_free():
    world = make_world("link2", make_scene("simple2d", 950), edge_check="certified")
    fine = recheck_world(world)
    planner = RRTConnect(OmplOptions(time_limit=20.0, seed=1))
    for q in sample_queries(world, 2, seed=3):
        result = planner.plan(PlanningProblem(world, q.start, q.goal))
        assert result, result.status
        assert is_feasible(fine, result.path)
    assert world.certified_checker().stats.queries > world.certified_checker().stats.edges > 0


def test_planners_on_certified_edges_report_no_path_solved_that_collides_when_rechecked_finely():
    """The small seeded version of scripts/fuzz_planning.py: OMPL, MNP and its ablation on certified edges."""
    from mnp_drake.audit import certified_planning_fuzz

    planners = ["rrtconnect", "mnp", "uninformed_origin"]
    # each planner returns at its first solution; the long limit only keeps a loaded machine from timing one
    # out
    result = certified_planning_fuzz(
        "link2", planners, envs=1, queries_per_env=3, time_limit=20.0, seed=1, progress=False
    )
    assert result.queries == {name: 3 for name in planners}
    assert result.solved["rrtconnect"] == 3 and result.solved.get("mnp", 0) == 3
    assert sum(result.false_solved.values()) == 0


def test_where_drake_cannot_measure_a_distance_the_walk_measures_beside_it_or_calls_the_edge_colliding(
    monkeypatch,
):
    from mnp_drake.collision import make_world
    from mnp_drake.queries import sample_queries
    from mnp_drake.scenes import make_scene

    world = make_world(
        "link2", make_scene("simple2d", 2), edge_check="certified", collision="drake"
    )  # the Drake walk itself
    certified = world.certified_checker()
    queries = sample_queries(world, 6, seed=3)
    expected = [world.edge_is_free(q.start, q.goal) for q in queries]
    real = certified.clearances
    calls = []

    def every_other(q, influence):  # Drake fails at every second configuration
        calls.append(1)
        return None if len(calls) % 2 else real(q, influence)

    monkeypatch.setattr(certified, "clearances", every_other)
    assert [world.edge_is_free(q.start, q.goal) for q in queries] == expected
    assert certified.stats.fallbacks >= 6
    monkeypatch.setattr(certified, "clearances", lambda q, influence: None)
    assert not any(world.edge_is_free(q.start, q.goal) for q in queries)


# A link2 edge in simple2d environment 907 (found by scripts/fuzz_planning.py, Informed-RRT*): the arm's last
# link slides along a block and grazes it from t = 0.56 to 0.71, while at the end Drake's box-box distance
# reports 1.19 m where the gap is about 0.56 m, so a walk that trusted Drake jumped from the end over the
# collision.
_LINK2_GRAZE = (
    np.array([-8.576756736274568, 3.367948239892324, 1.8886861007220188, 0.39436624934587716]),
    np.array([-6.566643488722252, 3.2566672402966828, 1.8849293531591083, 0.30390461843868505]),
)


def test_an_edge_where_drakes_box_distance_is_too_large_is_not_called_free():
    world = make_world("link2", make_scene("simple2d", 907), edge_check="certified")
    a, b = _LINK2_GRAZE
    assert not recheck_world(world).edge_is_free(a, b)  # the reference: it collides
    assert not world.edge_is_free(a, b)
    checker = world.certified_checker()
    end = np.concatenate(checker.clearances(b, 3.0))
    drake = world.checker.CalcRobotClearance(b, 3.0).distances()
    assert drake.min() > 1.1  # what Drake says at the end
    # the link touches the block by t = 0.72, so its clearance at the end is at most the motion bound of that
    # stretch
    reach = float(checker.bounds.rates[-1] @ np.abs(b - a)) * (1.0 - 0.72)
    assert drake.min() > reach > end.min()
