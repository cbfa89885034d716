"""Trajectories through a planned path, as Drake trajectories.

- :func:`path_trajectory`: untimed, parameterized by arc length (a first-order hold through the waypoints).
- :func:`smooth_trajectory`: the corners blended within a deviation bound (each blend collision-checked,
  shrunk or dropped where it collides), timed by Drake's ``Toppra`` under the velocity and acceleration
  limits, and verified at 1 kHz (the time stretched uniformly where Toppra's grid lets a limit slip between
  its points).
- :func:`timed_trajectory`: timed under the limits, stopping at every waypoint (the time-optimal rest-to-rest
  profile of each straight segment, in closed form). It stays exactly on the collision-checked polyline.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.trajectories import PiecewisePolynomial

from mnp_drake.paths import as_path, remove_duplicates
from mnp_drake.robot import RobotSpec


@dataclass(frozen=True)
class TrajectoryOptions:
    """Timing options.

    Attributes:
        velocity_scale: fraction of the robot's velocity limits to use (0, 1].
        acceleration_scale: fraction of the robot's acceleration limits to use (0, 1].
    """

    velocity_scale: float = 1.0
    acceleration_scale: float = 1.0

    def __post_init__(self) -> None:
        for name in ("velocity_scale", "acceleration_scale"):
            v = getattr(self, name)
            if not (0 < v <= 1):
                raise ValueError(f"{name}: expected a fraction in (0, 1], got {v}")


def path_trajectory(path: np.ndarray) -> PiecewisePolynomial:
    """The path as a first-order hold over its arc length s (configuration units): q(s), s in [0, length]."""
    path = remove_duplicates(as_path(path, np.asarray(path).shape[-1]))
    if len(path) == 1:
        return PiecewisePolynomial(path[0].reshape(-1, 1))
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))])
    return PiecewisePolynomial.FirstOrderHold(s, path.T)


def _segment_profile(length: float, v_max: float, a_max: float) -> list[tuple[float, float, float]]:
    """Knots (t, s, ṡ) of the rest-to-rest time-optimal profile of a segment of ``length``."""
    if length * a_max >= v_max**2:  # reaches v_max: trapezoid
        t_acc = v_max / a_max
        d_acc = 0.5 * v_max * t_acc
        t_cruise = (length - 2 * d_acc) / v_max
        return [
            (0.0, 0.0, 0.0),
            (t_acc, d_acc, v_max),
            (t_acc + t_cruise, length - d_acc, v_max),
            (2 * t_acc + t_cruise, length, 0.0),
        ]
    v_peak = math.sqrt(length * a_max)
    t_acc = v_peak / a_max
    return [(0.0, 0.0, 0.0), (t_acc, length / 2, v_peak), (2 * t_acc, length, 0.0)]


def timed_trajectory(
    path: np.ndarray, robot: RobotSpec, options: TrajectoryOptions = TrajectoryOptions()
) -> PiecewisePolynomial:
    """A trajectory q(t) that follows the path's straight segments and stops at each waypoint, within the
    robot's (scaled) joint velocity and acceleration limits. Starts at t = 0.

    The pieces are cubic Hermite polynomials through the profile's knots, which reproduce the quadratic and
    linear phases exactly, so q(t) stays on the polyline and is C¹ (velocity continuous, zero at waypoints).
    """
    path = remove_duplicates(as_path(path, robot.dim))
    if len(path) == 1:
        return PiecewisePolynomial.CubicHermite(
            [0.0, 1e-6], np.repeat(path.T, 2, axis=1), np.zeros((robot.dim, 2))
        )
    v_lim = np.asarray(robot.velocity_limits) * options.velocity_scale
    a_lim = np.asarray(robot.acceleration_limits) * options.acceleration_scale
    times, positions, velocities = [0.0], [path[0]], [np.zeros(robot.dim)]
    t0 = 0.0
    for a, b in zip(path[:-1], path[1:]):
        delta = b - a
        length = float(np.linalg.norm(delta))
        u = delta / length
        moving = np.abs(u) > 1e-12
        v_max = float(np.min(v_lim[moving] / np.abs(u[moving])))
        a_max = float(np.min(a_lim[moving] / np.abs(u[moving])))
        knots = _segment_profile(length, v_max, a_max)[1:]
        for k, (t, s, sd) in enumerate(knots):
            times.append(t0 + t)
            positions.append(b if k == len(knots) - 1 else a + s * u)
            velocities.append(sd * u)
        t0 = times[-1]
    return PiecewisePolynomial.CubicHermite(
        np.asarray(times), np.asarray(positions).T, np.asarray(velocities).T
    )


@dataclass(frozen=True)
class SmoothOptions:
    """Options of :func:`smooth_trajectory`.

    Attributes:
        deviation: the most a blend may cut a corner: the distance (configuration units, the Euclidean joint
            metric) from the waypoint to the blended path.
        velocity_scale, acceleration_scale: fractions of the robot's limits to use (0, 1].
        check_rate: the rate (Hz) at which the timed result is sampled to verify the limits.
        blend_attempts: a blend that collides is tried again at half its deviation this many times, then the
            trajectory stops at that corner.
    """

    deviation: float = 0.1
    velocity_scale: float = 1.0
    acceleration_scale: float = 1.0
    check_rate: float = 1000.0
    blend_attempts: int = 3

    def __post_init__(self) -> None:
        if not (np.isfinite(self.deviation) and self.deviation >= 0):
            raise ValueError(
                f"deviation: expected a distance >= 0 in configuration units, got {self.deviation!r}"
            )
        for name in ("velocity_scale", "acceleration_scale"):
            v = getattr(self, name)
            if not (0 < v <= 1):
                raise ValueError(f"{name}: expected a fraction in (0, 1], got {v}")
        if not (self.check_rate > 0):
            raise ValueError(f"check_rate: expected Hz > 0, got {self.check_rate!r}")


@dataclass(frozen=True)
class SmoothReport:
    """What :func:`smooth_trajectory` did and verified.

    Attributes:
        duration: seconds; velocity_ratio, acceleration_ratio: the largest |q̇_j| / v_j and |q̈_j| / a_j over
            the samples at ``check_rate`` (at most 1 + 1e-6); stretch: the factor the time was stretched by
            where Toppra's grid let a limit slip between its points (1: none); corners: interior waypoints;
            shrunk: blends that collided and were made smaller; stopped: corners the trajectory stops at;
            compute_time: s.
    """

    duration: float
    velocity_ratio: float
    acceleration_ratio: float
    stretch: float
    corners: int
    shrunk: int
    stopped: int
    compute_time: float


def _blended_path(
    path: np.ndarray, lengths: np.ndarray
) -> tuple[PiecewisePolynomial, list[tuple[float, float]]]:
    """The polyline with each interior corner i replaced by a quadratic blend from p_a = q_i - ℓ_i u_in to
    p_b = q_i + ℓ_i u_out (control point q_i; its farthest point from q_i is ℓ_i |u_out - u_in| / 4 away), as
    a cubic Hermite in a path parameter of unit speed on the straight parts; ℓ_i = 0 makes the path stop at
    q_i. Returns the path and each blend's parameter interval."""
    d = path.shape[1]
    directions = np.diff(path, axis=0)
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    breaks, knots, tangents, blends = [0.0], [path[0]], [directions[0]], []
    for i in range(1, len(path) - 1):
        u_in, u_out, ell = directions[i - 1], directions[i], lengths[i]
        if ell <= 0:
            p = path[i]
            breaks.append(breaks[-1] + float(np.linalg.norm(p - knots[-1])))
            knots.append(p)
            tangents.append(np.zeros(d))
            blends.append((breaks[-1], breaks[-1]))
            continue
        p_a, p_b = path[i] - ell * u_in, path[i] + ell * u_out
        breaks.append(breaks[-1] + float(np.linalg.norm(p_a - knots[-1])))
        knots.append(p_a)
        tangents.append(u_in)
        breaks.append(breaks[-1] + 2 * ell)
        knots.append(p_b)
        tangents.append(u_out)
        blends.append((breaks[-2], breaks[-1]))
    breaks.append(breaks[-1] + float(np.linalg.norm(path[-1] - knots[-1])))
    knots.append(path[-1])
    tangents.append(directions[-1])
    return PiecewisePolynomial.CubicHermite(
        np.asarray(breaks), np.asarray(knots).T, np.asarray(tangents).T
    ), blends


def smooth_trajectory(
    path: np.ndarray, robot: RobotSpec, world=None, options: SmoothOptions = SmoothOptions()
):
    """A trajectory q(t) that blends the path's corners within ``options.deviation`` and is timed by Drake's
    ``Toppra`` under the robot's (scaled) velocity and acceleration limits, starting and ending at rest.

    With ``world`` (a :class:`~mnp_drake.collision.CollisionWorld`), every blend is collision-checked densely
    (its configurations at half the edge step, each gap an edge of the world's check); a blend that collides
    is halved up to ``blend_attempts`` times, then the trajectory stops at that corner (the straight parts are
    the planned, checked segments). The result is sampled at ``check_rate``: where a limit is exceeded between
    Toppra's grid points, the time is stretched uniformly by the smallest factor that brings every sample
    within the limits (velocity scales by 1/k, acceleration by 1/k²). Returns (trajectory,
    :class:`SmoothReport`).
    """
    import time

    from pydrake.multibody.optimization import CalcGridPointsOptions, Toppra
    from pydrake.trajectories import PathParameterizedTrajectory

    start = time.perf_counter()
    path = remove_duplicates(as_path(path, robot.dim))
    if len(path) < 2:
        return timed_trajectory(path, robot), SmoothReport(
            0.0, 0.0, 0.0, 1.0, 0, 0, 0, time.perf_counter() - start
        )
    segment = np.linalg.norm(np.diff(path, axis=0), axis=1)
    directions = np.diff(path, axis=0) / segment[:, None]
    lengths = np.zeros(len(path))
    for i in range(1, len(path) - 1):
        turn = float(np.linalg.norm(directions[i] - directions[i - 1]))
        if turn > 1e-9:
            lengths[i] = min(4 * options.deviation / turn, 0.45 * segment[i - 1], 0.45 * segment[i])
    shrunk, attempts = set(), np.zeros(len(path), dtype=int)
    while True:
        blended, blends = _blended_path(path, lengths)
        if world is None:
            break
        step = 0.5 * world.edge_step_size()
        colliding = []
        for i, (s0, s1) in enumerate(blends, start=1):
            if s1 <= s0:
                continue
            s = np.linspace(s0, s1, max(2, int(np.ceil((s1 - s0) / step)) + 1))
            qs = np.asarray(blended.vector_values(s)).T
            if not np.all(world.edges_are_free(qs[:-1], qs[1:])):
                colliding.append(i)
        if not colliding:
            break
        for i in colliding:
            shrunk.add(i)
            attempts[i] += 1
            lengths[i] = 0.5 * lengths[i] if attempts[i] <= options.blend_attempts else 0.0
    v = np.asarray(robot.velocity_limits) * options.velocity_scale
    a = np.asarray(robot.acceleration_limits) * options.acceleration_scale
    plant = world.plant if world is not None else _robot_plant(robot)
    grid = Toppra.CalcGridPoints(blended, CalcGridPointsOptions())
    toppra = Toppra(blended, plant, grid)
    toppra.AddJointVelocityLimit(-v, v)
    toppra.AddJointAccelerationLimit(-a, a)
    scaling = toppra.SolvePathParameterization()
    if scaling is None:
        raise ValueError("path: Toppra found no time parameterization under the robot's limits")
    trajectory = PathParameterizedTrajectory(blended, scaling)
    timed = trajectory
    ratios = _limit_ratios(trajectory, v, a, options.check_rate)
    stretch = 1.0
    for _ in range(5):  # the samples move with the clock: stretch again until they all keep the limits
        if max(ratios[0], ratios[1]) <= 1.0:
            break
        stretch *= max(ratios[0], np.sqrt(ratios[1])) * (1 + 1e-6)
        end = timed.end_time()
        clock = PiecewisePolynomial.FirstOrderHold([0.0, stretch * end], np.array([[0.0, end]]))
        trajectory = PathParameterizedTrajectory(timed, clock)
        ratios = _limit_ratios(trajectory, v, a, options.check_rate)
    stopped = int(sum(1 for i in range(1, len(path) - 1) if lengths[i] == 0 and segment[i - 1] > 0))
    report = SmoothReport(
        float(trajectory.end_time()),
        ratios[0],
        ratios[1],
        float(stretch),
        len(path) - 2,
        len(shrunk),
        stopped,
        time.perf_counter() - start,
    )
    return trajectory, report


def _limit_ratios(trajectory, v: np.ndarray, a: np.ndarray, rate: float) -> tuple[float, float]:
    ts = np.append(
        np.arange(trajectory.start_time(), trajectory.end_time(), 1.0 / rate), trajectory.end_time()
    )
    qd = np.asarray(trajectory.MakeDerivative(1).vector_values(ts)).T
    qdd = np.asarray(trajectory.MakeDerivative(2).vector_values(ts)).T
    return float(np.max(np.abs(qd) / v)), float(np.max(np.abs(qdd) / a))


def _robot_plant(robot: RobotSpec):
    from pydrake.multibody.plant import MultibodyPlant

    plant = MultibodyPlant(0.0)
    robot.add_to_plant(plant)
    plant.Finalize()
    return plant
