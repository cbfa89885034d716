"""Trajectories through a planned path, as Drake ``PiecewisePolynomial`` s.

- :func:`path_trajectory`: untimed, parameterized by arc length (a first-order hold through the waypoints).
- :func:`timed_trajectory`: timed under the robot's velocity and acceleration limits, stopping at every waypoint
  (the time-optimal rest-to-rest profile of each straight segment: trapezoidal, or triangular when the segment
  is short). It stays exactly on the collision-checked polyline.

Why not Toppra on the whole path: Toppra on a first-order hold does not stop at corners (the velocity jumps),
and a C² spline through the waypoints leaves the checked polyline. Toppra on a path that does stop at corners
(a cubic Hermite with zero tangents at the waypoints) was measured here to exceed the acceleration limits by
1.6x to 2.5x between its grid points near the corners, however dense the grid. The per-segment profile is the
exact time-optimal solution for a path that must stop at its corners, so it is computed in closed form.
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
        return [(0.0, 0.0, 0.0), (t_acc, d_acc, v_max), (t_acc + t_cruise, length - d_acc, v_max), (2 * t_acc + t_cruise, length, 0.0)]
    v_peak = math.sqrt(length * a_max)
    t_acc = v_peak / a_max
    return [(0.0, 0.0, 0.0), (t_acc, length / 2, v_peak), (2 * t_acc, length, 0.0)]


def timed_trajectory(path: np.ndarray, robot: RobotSpec, options: TrajectoryOptions = TrajectoryOptions()) -> PiecewisePolynomial:
    """A trajectory q(t) that follows the path's straight segments and stops at each waypoint, within the
    robot's (scaled) joint velocity and acceleration limits. Starts at t = 0.

    The pieces are cubic Hermite polynomials through the profile's knots, which reproduce the quadratic and
    linear phases exactly, so q(t) stays on the polyline and is C¹ (velocity continuous, zero at waypoints).
    """
    path = remove_duplicates(as_path(path, robot.dim))
    if len(path) == 1:
        return PiecewisePolynomial.CubicHermite([0.0, 1e-6], np.repeat(path.T, 2, axis=1), np.zeros((robot.dim, 2)))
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
    return PiecewisePolynomial.CubicHermite(np.asarray(times), np.asarray(positions).T, np.asarray(velocities).T)


def sample_trajectory(traj: PiecewisePolynomial, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Times (M,) every ``dt`` seconds (end included) and q(t) (M, d)."""
    ts = np.append(np.arange(traj.start_time(), traj.end_time(), dt), traj.end_time())
    return ts, np.asarray([traj.value(t).ravel() for t in ts])
