import numpy as np
import pytest

from mnp_drake.cli import main
from mnp_drake.collision import make_world, recheck_world
from mnp_drake.ompl_planners import RRT, BITStar, InformedRRTStar, OmplOptions, RRTConnect
from mnp_drake.paths import interpolate, is_feasible, path_length, segment_feasibility, simplify
from mnp_drake.planfile import PlanRecord, load_plan, save_plan
from mnp_drake.planners import PLANNERS, ompl_planner_names
from mnp_drake.planning import PlanningProblem, PlanStatus
from mnp_drake.problems import SceneProblem
from mnp_drake.queries import sample_queries
from mnp_drake.robot import available_robots, get_robot
from mnp_drake.scenes import make_scene
from mnp_drake.simulation import simulate
from mnp_drake.trajectory import path_trajectory, timed_trajectory

WORLDS = {}


def world_for(robot, index=1, **kw):
    key = (robot, index, tuple(sorted(kw.items())))
    if key not in WORLDS:
        WORLDS[key] = make_world(robot, make_scene(get_robot(robot).default_family, index), **kw)
    return WORLDS[key]


def fine_world(robot, index=1):
    """The unpadded world at a quarter of the planning edge step."""
    key = ("fine", robot, index)
    if key not in WORLDS:
        WORLDS[key] = recheck_world(world_for(robot, index))
    return WORLDS[key]


def query_for(robot, index=1, seed=0):
    return sample_queries(world_for(robot, index), 1, seed)[0]


@pytest.mark.parametrize("robot", sorted(available_robots()))
@pytest.mark.parametrize("planner", ompl_planner_names())
def test_baselines_solve_every_robot(robot, planner):
    q = query_for(robot)
    # a huge cost threshold stops the optimizing planners at their first solution
    result = (
        PLANNERS[planner]
        .planner_class()(OmplOptions(time_limit=10.0, cost_threshold=1e9))
        .plan(PlanningProblem(world_for(robot), q.start, q.goal))
    )
    assert result, result.status
    np.testing.assert_array_equal(result.path[0], q.start)
    np.testing.assert_array_equal(result.path[-1], q.goal)
    assert is_feasible(fine_world(robot), result.path)
    assert is_feasible(fine_world(robot), result.raw_path)
    assert result.stats.time_to_first_solution is not None and result.stats.collision_checks > 0
    assert result.length <= result.stats.raw_length + 1e-9


@pytest.mark.parametrize("cls", [BITStar, InformedRRTStar])
def test_cost_threshold_stops_optimizing_planners_early(cls):
    world, q = world_for("point2d"), query_for("point2d")
    problem = PlanningProblem(world, q.start, q.goal)
    full = cls(OmplOptions(time_limit=1.0)).plan(problem)
    assert full
    stopped = cls(OmplOptions(time_limit=1.0, cost_threshold=1.1 * full.stats.raw_length)).plan(problem)
    assert stopped and stopped.stats.time_to_threshold is not None
    assert stopped.stats.iterations < full.stats.iterations
    assert stopped.planning_time < full.planning_time


def test_the_robots_planner_range_bounds_the_tree_steps():
    from dataclasses import replace

    spec = replace(get_robot("point2d"), planner_range=1.5)
    world = make_world(spec, make_scene("simple2d", 1))
    q = sample_queries(world, 1, seed=3)[0]
    steps = {}
    for name, options in (
        ("robot's", OmplOptions(seed=1, simplify_time=0.0)),
        ("option's", OmplOptions(seed=1, simplify_time=0.0, range=4.0)),
    ):
        result = RRTConnect(options, world=world).plan(PlanningProblem(world, q.start, q.goal))
        assert result, result.status
        steps[name] = np.linalg.norm(np.diff(result.raw_path, axis=0), axis=1)
    assert steps["robot's"].max() <= 1.5 + 1e-9 < steps["option's"].max() <= 4.0 + 1e-9
    with pytest.raises(ValueError, match="planner_range"):
        replace(spec, planner_range=-1.0)


def test_endpoints_in_collision_are_statuses():
    world = world_for("point2d")
    inside = np.array(world.scene.obstacles[0].position[:2])
    free = query_for("point2d").start
    for start, goal, status in (
        (inside, free, PlanStatus.START_IN_COLLISION),
        (free, inside, PlanStatus.GOAL_IN_COLLISION),
    ):
        result = BITStar().plan(PlanningProblem(world, start, goal), time_limit=0.2)
        assert result.status is status and not result and result.path is None
        # the message names the robot body and the obstacle it is inside (negative distance)
        which = "start" if status is PlanStatus.START_IN_COLLISION else "goal"
        obstacle = world.scene.obstacles[0].name
        assert (
            result.message.startswith(f"{which} in collision: ")
            and obstacle in result.message
            and "(-" in result.message
        )


@pytest.mark.parametrize("cls", [RRTConnect, RRT])
def test_connect_plans_from_any_start_to_any_goal(cls):
    world = world_for("link2")
    queries = sample_queries(world, 3, seed=5)
    starts = np.stack([q.start for q in queries[:2]])
    goals = np.stack([q.goal for q in queries])
    result = cls(OmplOptions(seed=2, simplify_time=0.0)).connect(world, starts, goals, time_limit=10.0)
    assert result, result.status
    assert (starts == result.path[0]).all(axis=1).any() and (goals == result.path[-1]).all(axis=1).any()
    assert is_feasible(fine_world("link2"), result.path) and result.stats.edge_checks >= 1
    with pytest.raises(ValueError, match="goals"):
        cls().connect(world, starts, goals[:, :2])


def test_shortcut_shortens_a_free_path_and_keeps_its_ends():
    from mnp_drake.ompl_planners import shortcut
    from mnp_drake.planning import PlanStats

    world = world_for("link2")
    result = RRT(OmplOptions(seed=4, simplify_time=0.0)).plan(
        PlanningProblem(world, *(lambda q: (q.start, q.goal))(query_for("link2", seed=3))), time_limit=10.0
    )
    assert result and len(result.raw_path) >= 3
    stats = PlanStats()
    shorter = shortcut(world, result.raw_path, 50, stats)
    assert np.array_equal(shorter[0], result.raw_path[0]) and np.array_equal(shorter[-1], result.raw_path[-1])
    assert path_length(shorter) < path_length(result.raw_path) and 1 <= stats.edge_checks <= 50 + 50
    assert np.array_equal(shortcut(world, result.raw_path, 0, stats), result.raw_path)


def test_a_simplified_path_that_collides_is_not_returned(monkeypatch):
    """OMPL's PathSimplifier can return a path it failed to repair ("may slightly touch on an invalid
    region"); the planner then keeps the path before it, which is free edge by edge."""
    from mnp_drake import ompl_planners
    from mnp_drake.scenes import Scene, box_obstacle

    world = make_world(
        "point2d", Scene((box_obstacle("wall", (0.0, 0.0, 0.0), (1.0, 12.0, 1.0)),)), parallelism=1
    )
    real = ompl_planners.og.PathSimplifier

    class IntoTheWall:  # the real simplifier, then a waypoint moved into the wall
        def __init__(self, si):
            self._simplifier = real(si)

        def simplify(self, path, seconds):
            self._simplifier.simplify(path, seconds)
            state = path.getState(path.getStateCount() // 2)
            state[0], state[1] = 0.0, 0.0
            return True

    monkeypatch.setattr(ompl_planners.og, "PathSimplifier", IntoTheWall)
    result = RRTConnect(OmplOptions(seed=1)).plan(
        PlanningProblem(world, [-4.0, 0.0], [4.0, 0.0]), time_limit=5.0
    )
    assert result and is_feasible(world, result.path)
    assert np.array_equal(result.path, result.raw_path)


def test_bad_time_limit_raises():
    q = query_for("point2d")
    with pytest.raises(ValueError, match="time_limit"):
        RRTConnect().plan(PlanningProblem(world_for("point2d"), q.start, q.goal), time_limit=-1)


@pytest.mark.parametrize("robot", ["point2d", "link3", "panda"])
def test_simplify_never_lengthens_and_stays_feasible(robot):
    world = world_for(robot)
    for seed in range(3):
        q = query_for(robot, seed=seed)
        # RRT returns at its first solution; the long limit only keeps a loaded machine from timing it out
        raw = (
            RRT(OmplOptions(simplify_time=0.0))
            .plan(PlanningProblem(world, q.start, q.goal), time_limit=60.0)
            .path
        )
        dense = interpolate(raw, 4 * world.robot.edge_step_size)
        short = simplify(world, dense)
        assert path_length(short) <= path_length(dense) + 1e-9
        assert len(short) <= len(dense)
        np.testing.assert_array_equal(short[[0, -1]], dense[[0, -1]])
        assert is_feasible(fine_world(robot), short)


@pytest.mark.parametrize("robot", ["link3", "panda"])
def test_contract_first_keeps_raw_waypoints_and_ompl_simplifies_after_it(robot):
    world = world_for(robot)
    for seed in range(2):
        q = query_for(robot, seed=seed)
        problem = PlanningProblem(world, q.start, q.goal)
        planner = RRTConnect(OmplOptions(seed=seed, simplify_time=0.0, contract_first=True))
        contracted = planner.plan(problem, time_limit=60.0)
        assert contracted
        raw = contracted.raw_path
        # the contraction alone keeps a subsequence of the raw path's waypoints, ends included
        kept = [int(np.flatnonzero((raw == p).all(axis=1))[0]) for p in contracted.path]
        assert kept == sorted(kept) and kept[0] == 0 and kept[-1] == len(raw) - 1
        assert contracted.length <= path_length(raw) + 1e-9
        assert is_feasible(fine_world(robot), contracted.path)
        both = planner.with_options(simplify_time=0.05).plan(problem, time_limit=60.0)
        assert both and is_feasible(fine_world(robot), both.path)
        np.testing.assert_array_equal(both.path[[0, -1]], np.stack([q.start, q.goal]))
        assert both.length <= path_length(both.raw_path) + 1e-9


def test_simplify_stops_contracting_when_out_of_time():
    world = world_for("point2d")
    line = np.linspace([-15.0, -19.5], [15.0, -19.5], 7)  # along the free bottom edge: every shortcut is free
    assert is_feasible(world, line[[0, -1]])
    np.testing.assert_array_equal(simplify(world, line), line[[0, -1]])
    np.testing.assert_array_equal(
        simplify(world, line, out_of_time=lambda: True), line
    )  # no time: nothing dropped
    batches = []
    one_batch = simplify(world, line, count_edges=batches.append, out_of_time=lambda: len(batches) >= 1)
    np.testing.assert_array_equal(one_batch, line[[0, -1]])  # the first batch already reached the goal
    q = query_for(
        "point2d"
    )  # non-trivial: the straight line collides, so the first jump stops short of the goal
    raw = (
        RRT(OmplOptions(simplify_time=0.0))
        .plan(PlanningProblem(world, q.start, q.goal), time_limit=60.0)
        .path
    )
    dense = interpolate(raw, 4 * world.robot.edge_step_size)
    batches.clear()
    out = simplify(world, dense, count_edges=batches.append, out_of_time=lambda: len(batches) >= 1)
    assert len(batches) == 1 and len(out) >= 3
    passed = int(np.flatnonzero((dense == out[1]).all(axis=1))[0])
    np.testing.assert_array_equal(
        out, np.concatenate([dense[:1], dense[passed:]])
    )  # after one jump, every waypoint kept
    assert is_feasible(fine_world("point2d"), out)


def test_simplify_keeps_a_colliding_segment_for_replanning():
    world = world_for("point2d")
    q = query_for("point2d")
    straight = np.stack([q.start, (q.start + q.goal) / 2, q.goal])  # non-trivial query: this path collides
    out = simplify(world, straight)
    assert not segment_feasibility(world, out).all()
    np.testing.assert_array_equal(out[[0, -1]], straight[[0, -1]])


def test_untimed_trajectory_is_arc_length_polyline():
    path = np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 10.0]])
    traj = path_trajectory(path)
    assert traj.end_time() == pytest.approx(11.0)
    np.testing.assert_allclose(traj.value(5.0).ravel(), [3.0, 4.0])
    np.testing.assert_allclose(traj.value(8.0).ravel(), [3.0, 7.0])


def _panda_plan():
    world, q = world_for("panda", 3), query_for("panda", 3)
    # RRT-Connect returns at its first solution (BIT* runs to its limit, which a loaded machine may not solve
    # in)
    result = RRTConnect(OmplOptions(time_limit=60.0)).plan(PlanningProblem(world, q.start, q.goal))
    assert result
    return world, result


def test_timed_panda_trajectory_respects_limits_and_rechecks_free():
    world, result = _panda_plan()
    spec = world.robot
    traj = timed_trajectory(result.path, spec)
    ts = np.linspace(traj.start_time(), traj.end_time(), 4000)
    qs = np.array([traj.value(t).ravel() for t in ts])
    vs = np.array([traj.EvalDerivative(t, 1).ravel() for t in ts])
    acc = np.array([traj.EvalDerivative(t, 2).ravel() for t in ts])
    assert np.all(np.abs(vs) <= np.asarray(spec.velocity_limits) * (1 + 1e-9))
    assert np.all(np.abs(acc) <= np.asarray(spec.acceleration_limits) * (1 + 1e-6))
    np.testing.assert_allclose(qs[0], result.path[0], atol=1e-12)
    np.testing.assert_allclose(qs[-1], result.path[-1], atol=1e-12)
    assert fine_world("panda", 3).are_free(qs).all()
    # every sample lies on the polyline: within 1e-9 of one of its segments
    a, b = result.path[:-1], result.path[1:]
    t = np.clip(np.einsum("kij,ij->ki", qs[:, None] - a[None], b - a) / np.sum((b - a) ** 2, axis=1), 0, 1)
    dist = np.linalg.norm(qs[:, None] - (a[None] + t[..., None] * (b - a)[None]), axis=2).min(axis=1)
    assert dist.max() < 1e-9


def test_simulated_panda_tracks_plan_collision_free(tmp_path):
    world, result = _panda_plan()
    traj = timed_trajectory(result.path, world.robot)
    report = simulate(world, traj, html=tmp_path / "replay.html", path=result.path)
    assert report.collision_free
    assert report.max_tracking_error < 0.01
    assert report.final_error < 1e-3
    assert 0 < report.max_torque_ratio < 1.0
    html = (tmp_path / "replay.html").read_text()
    assert "<html" in html.lower() and len(html) > 10_000


def test_plan_file_round_trips(tmp_path):
    world, result = _panda_plan()
    problem = SceneProblem("panda_cubes/3", world.scene, (sample_queries(world, 1, 0)[0],))
    save_plan(PlanRecord.from_result(world.robot, problem, result), tmp_path / "p.json")
    back = load_plan(tmp_path / "p.json")
    np.testing.assert_array_equal(back.path, result.path)
    assert back.status is PlanStatus.SOLVED and back.problem.scene == world.scene
    assert back.robot_spec() == world.robot  # the fingers' opening comes back with the plan
    assert back.duration == pytest.approx(result.trajectory.end_time()) and back.duration > 0
    wide = world.robot.with_welded_joints({"panda_finger_joint1": 0.065, "panda_finger_joint2": 0.065})
    save_plan(PlanRecord.from_result(wide, problem, result), tmp_path / "wide.json")
    assert load_plan(tmp_path / "wide.json").robot_spec() == wide
    (tmp_path / "bad.json").write_text('{"format": "mnp_drake.plan", "version": 7}')
    with pytest.raises(ValueError, match="version"):
        load_plan(tmp_path / "bad.json")


def test_plan_and_simulate_commands(tmp_path, capsys):
    plan, png = tmp_path / "plan.json", tmp_path / "plan.png"
    assert (
        main(
            [
                "plan",
                "--family",
                "simple2d",
                "--robot",
                "rigid2d",
                "--index",
                "2",
                "--planner",
                "rrtconnect",
                "--time-limit",
                "2",
                "--json",
                str(plan),
                "--png",
                str(png),
            ]
        )
        == 0
    )
    assert plan.is_file() and png.stat().st_size > 1000
    assert main(["simulate", str(plan)]) == 0
    out = capsys.readouterr().out
    assert "solved" in out and "collision-free: True" in out
    assert main(["plan", "--family", "simple2d", "--robot", "panda"]) == 2
