"""Smooth trajectories: corners blended within the deviation bound, every limit kept at 1 kHz, blends that
would collide shrunk or dropped, and a planned Panda query simulated collision-free."""

import numpy as np
import pytest

from mnp_drake.collision import make_world
from mnp_drake.robot import get_robot
from mnp_drake.scenes import Scene, box_obstacle
from mnp_drake.trajectory import SmoothOptions, smooth_trajectory, timed_trajectory


def _samples(trajectory, rate=1000.0):
    ts = np.append(
        np.arange(trajectory.start_time(), trajectory.end_time(), 1.0 / rate), trajectory.end_time()
    )
    return ts, np.asarray([trajectory.value(t).ravel() for t in ts])


def test_a_right_angle_is_blended_within_the_deviation_and_within_every_limit():
    spec = get_robot("point2d")
    path = np.array([[-5.0, -5.0], [5.0, -5.0], [5.0, 5.0]])
    trajectory, report = smooth_trajectory(path, spec, options=SmoothOptions(deviation=0.5))
    ts, qs = _samples(trajectory)
    assert np.allclose(qs[0], path[0]) and np.allclose(qs[-1], path[-1])
    assert (
        np.linalg.norm(trajectory.EvalDerivative(ts[0], 1)) < 1e-6
        and np.linalg.norm(trajectory.EvalDerivative(ts[-1], 1)) < 1e-6
    )
    # the closest the trajectory comes to the corner: at most the deviation, and it does cut it
    closest = np.min(np.linalg.norm(_samples(trajectory, 20000.0)[1] - path[1], axis=1))
    assert 0.3 < closest <= 0.5 + 1e-6
    # never farther from the polyline than the deviation
    off = np.minimum(
        np.abs(qs[:, 1] + 5.0) + np.maximum(qs[:, 0] - 5.0, 0),
        np.abs(qs[:, 0] - 5.0) + np.maximum(-5.0 - qs[:, 1], 0),
    )
    assert off.max() <= 0.5 + 1e-6
    v, a = np.asarray(spec.velocity_limits), np.asarray(spec.acceleration_limits)
    qd = np.asarray([trajectory.EvalDerivative(t, 1).ravel() for t in ts])
    qdd = np.asarray([trajectory.EvalDerivative(t, 2).ravel() for t in ts])
    assert np.all(np.abs(qd) <= v * (1 + 1e-6)) and np.all(np.abs(qdd) <= a * (1 + 1e-6))
    assert max(report.velocity_ratio, report.acceleration_ratio) <= 1 + 1e-6
    assert report.duration < timed_trajectory(path, spec).end_time()


def test_a_corner_whose_blend_would_hit_an_obstacle_falls_back_and_stays_free():
    spec = get_robot("point2d")
    path = np.array([[-5.0, -5.0], [5.0, -5.0], [5.0, 5.0]])
    # a block just inside the corner: a 2 m blend would cut through it, the planned segments pass beside it
    world = make_world(spec, Scene((box_obstacle("block", (3.6, -3.6, 0.0), (1.5, 1.5, 1.0)),)))
    assert all(world.edges_are_free(path[:-1], path[1:]))
    free = make_world(spec)
    _, wide = smooth_trajectory(path, spec, free, SmoothOptions(deviation=2.0))
    assert wide.shrunk == 0
    trajectory, report = smooth_trajectory(path, spec, world, SmoothOptions(deviation=2.0))
    assert report.shrunk == 1
    _, qs = _samples(trajectory, 200.0)
    assert all(world.edges_are_free(qs[:-1], qs[1:]))


@pytest.mark.parametrize("robot", ["panda"])
def test_a_planned_panda_query_simulates_collision_free_on_its_smooth_trajectory(robot):
    from mnp_drake.ompl_planners import OmplOptions, RRTConnect
    from mnp_drake.queries import family_queries
    from mnp_drake.scenes import make_scene
    from mnp_drake.simulation import simulate

    world = make_world(robot, make_scene("panda_cubes", 3))
    query = family_queries(world, 1, seed=np.random.default_rng(5))[0]
    result = RRTConnect(OmplOptions(seed=0, time_limit=5.0), world=world).plan(query.start, query.goal)
    assert result
    trajectory, report = smooth_trajectory(result.path, world.robot, world)
    assert max(report.velocity_ratio, report.acceleration_ratio) <= 1 + 1e-6
    sim = simulate(world, trajectory)
    assert sim.collision_free and sim.max_tracking_error < 0.05


def test_the_smooth_trajectory_is_never_slower_than_stopping_at_every_corner():
    spec = get_robot("point2d")  # 10 m/s, 20 m/s²: the diagonal's length times its acceleration is its speed²
    path = np.array([[-5.0, -5.0], [5.0, -5.0], [5.0, 5.0], [0.0, 0.0], [-3.0, 4.0]])
    stop = timed_trajectory(path, spec)
    assert np.all(np.diff(stop.get_segment_times()) > 0)
    for deviation in (0.0, 0.1, 0.5, 3.0):
        trajectory, report = smooth_trajectory(path, spec, options=SmoothOptions(deviation=deviation))
        assert report.duration <= stop.end_time() + 1e-9
        assert max(report.velocity_ratio, report.acceleration_ratio) <= 1 + 1e-6
        np.testing.assert_allclose(trajectory.value(trajectory.end_time()).ravel(), path[-1], atol=1e-9)
    assert (
        smooth_trajectory(path, spec, options=SmoothOptions(deviation=3.0))[1].duration
        < 0.8 * stop.end_time()
    )
