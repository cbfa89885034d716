"""Trajectories through a planned path, as Drake trajectories.

- :func:`path_trajectory`: untimed, parameterized by arc length (a first-order hold through the waypoints).
- :func:`smooth_trajectory`: the corners blended within a deviation bound (each blend collision-checked,
  shrunk or dropped where it collides), timed by TOPP-RA (the ``toppra`` library) under the velocity and
  acceleration limits, composed into one exact piecewise polynomial q(t) and verified on every piece (the
  time stretched uniformly where the TOPP-RA grid lets a limit slip between its points).
- :func:`timed_trajectory`: timed under the limits, stopping at every waypoint (the time-optimal rest-to-rest
  profile of each straight segment, in closed form). It stays exactly on the collision-checked polyline.
"""

from __future__ import annotations

import functools
import math
import time
from dataclasses import dataclass

import numpy as np
from pydrake.polynomial import Polynomial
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
    if length * a_max > v_max**2 * (1 + 1e-9):  # reaches v_max with time to cruise: trapezoid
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
        blend_attempts: a blend that collides is tried again at half its deviation this many times, then the
            trajectory stops at that corner.
        segment_points, blend_points: TOPP-RA grid intervals on each straight part and on each blend. On a
            straight part the limits are constant; on a blend they vary, and a limit can slip between grid
            points there (the stretch corrects it).
    """

    deviation: float = 0.1
    velocity_scale: float = 1.0
    acceleration_scale: float = 1.0
    blend_attempts: int = 3
    segment_points: int = 12
    blend_points: int = 16

    def __post_init__(self) -> None:
        if not (np.isfinite(self.deviation) and self.deviation >= 0):
            raise ValueError(
                f"deviation: expected a distance >= 0 in configuration units, got {self.deviation!r}"
            )
        for name in ("velocity_scale", "acceleration_scale"):
            v = getattr(self, name)
            if not (0 < v <= 1):
                raise ValueError(f"{name}: expected a fraction in (0, 1], got {v}")
        for name in ("blend_attempts", "segment_points", "blend_points"):
            if not (isinstance(getattr(self, name), int) and getattr(self, name) >= 1):
                raise ValueError(f"{name}: expected an integer >= 1, got {getattr(self, name)!r}")


@dataclass(frozen=True)
class SmoothReport:
    """What :func:`smooth_trajectory` did and verified.

    Attributes:
        duration: seconds; velocity_ratio, acceleration_ratio: the largest |q̇_j| / v_j and |q̈_j| / a_j of
            the result, exact on every polynomial piece (at most 1 + 1e-9); stretch: the factor the time was
            stretched by where the TOPP-RA grid let a limit slip between its points (1: none); corners:
            interior waypoints; shrunk: blends that collided and were made smaller; stopped: corners the
            trajectory stops at; compute_time: s (not counting the first call's import of ``toppra``).
    """

    duration: float
    velocity_ratio: float
    acceleration_ratio: float
    stretch: float
    corners: int
    shrunk: int
    stopped: int
    compute_time: float


@dataclass(frozen=True)
class _Pieces:
    """A path q(s) = c0 + c1 (s - start) + c2 (s - start)² on each piece [start, start + length]: straight
    parts (c2 = 0, unit speed) and quadratic corner blends."""

    start: np.ndarray  # (P,)
    length: np.ndarray  # (P,)
    c: np.ndarray  # (P, 3, d)
    blend: np.ndarray  # (P,) bool

    @property
    def end(self) -> float:
        return float(self.start[-1] + self.length[-1])

    def __call__(self, s: np.ndarray, order: int = 0) -> np.ndarray:
        s = np.atleast_1d(np.asarray(s, dtype=float))
        i = np.clip(np.searchsorted(self.start, s, side="right") - 1, 0, len(self.start) - 1)
        sigma = (s - self.start[i])[:, None]
        c0, c1, c2 = self.c[i, 0], self.c[i, 1], self.c[i, 2]
        if order == 0:
            return c0 + c1 * sigma + c2 * sigma**2
        if order == 1:
            return c1 + 2 * c2 * sigma
        return 2 * c2


def _blended_pieces(path: np.ndarray, lengths: np.ndarray) -> _Pieces:
    """The polyline with each interior corner i replaced by a quadratic blend from p_a = q_i - ℓ_i u_in to
    p_b = q_i + ℓ_i u_out (control point q_i; its farthest point from q_i is ℓ_i |u_out - u_in| / 4 away), in
    a path parameter of unit speed on the straight parts; ℓ_i = 0 leaves the corner sharp (a stop)."""
    d = path.shape[1]
    directions = np.diff(path, axis=0)
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    start, length, coeffs, blend = [], [], [], []
    s, here = 0.0, path[0]

    def add(p: np.ndarray, ell: float, c1: np.ndarray, c2: np.ndarray, is_blend: bool) -> None:
        nonlocal s
        if ell > 1e-12:
            start.append(s)
            length.append(ell)
            coeffs.append(np.stack([p, c1, c2]))
            blend.append(is_blend)
            s += ell

    for i in range(1, len(path)):
        ell_out = lengths[i] if i < len(path) - 1 else 0.0
        u = directions[i - 1]
        p_a = path[i] - ell_out * u
        add(here, float(np.linalg.norm(p_a - here)), u, np.zeros(d), False)
        here = p_a
        if ell_out > 0:
            u_out = directions[i]
            add(here, 2 * ell_out, u, (u_out - u) / (4 * ell_out), True)
            here = path[i] + ell_out * u_out
    return _Pieces(np.asarray(start), np.asarray(length), np.asarray(coeffs), np.asarray(blend))


def _checked_blend_lengths(
    path: np.ndarray, lengths: np.ndarray, world, attempts_allowed: int
) -> tuple[np.ndarray, set[int]]:
    """The blend lengths ℓ_i after checking each blend's configurations at half the world's edge step (each
    gap an edge): a blend that collides is halved up to ``attempts_allowed`` times, then dropped (ℓ_i = 0, a
    stop at its corner). Returns the lengths and the corners whose blend was shrunk."""
    lengths = lengths.copy()
    shrunk, attempts = set(), np.zeros(len(path), dtype=int)
    if world is None:
        return lengths, shrunk
    step = 0.5 * world.edge_step_size()
    while True:
        pieces = _blended_pieces(path, lengths)
        corners = [i for i in range(1, len(path) - 1) if lengths[i] > 0]
        colliding = []
        for i, k in zip(corners, np.flatnonzero(pieces.blend)):
            n = max(2, int(np.ceil(pieces.length[k] / step)) + 1)
            qs = pieces(pieces.start[k] + np.linspace(0, pieces.length[k], n))
            if not np.all(world.edges_are_free(qs[:-1], qs[1:])):
                colliding.append(i)
        if not colliding:
            return lengths, shrunk
        for i in colliding:
            shrunk.add(i)
            attempts[i] += 1
            lengths[i] = 0.5 * lengths[i] if attempts[i] <= attempts_allowed else 0.0


def _toppra_grid(pieces: _Pieces, options: SmoothOptions) -> np.ndarray:
    points = [
        pieces.start[k]
        + np.linspace(0, pieces.length[k], 1 + (options.blend_points if b else options.segment_points))[:-1]
        for k, b in enumerate(pieces.blend)
    ]
    return np.append(np.concatenate(points), pieces.end)


@functools.lru_cache(maxsize=32)
def _limits(v: tuple[float, ...], a: tuple[float, ...]) -> list:
    """TOPP-RA's joint velocity and acceleration constraints (each formats its limits when made: cached)."""
    import toppra.constraint

    return [
        toppra.constraint.JointVelocityConstraint(np.stack([-np.asarray(v), np.asarray(v)], axis=1)),
        toppra.constraint.JointAccelerationConstraint(np.stack([-np.asarray(a), np.asarray(a)], axis=1)),
    ]


def _parameterize(pieces: _Pieces, v: np.ndarray, a: np.ndarray, options: SmoothOptions):
    """TOPP-RA from rest to rest on ``pieces``: the grid and ṡ at each grid point."""
    import toppra.algorithm
    import toppra.interpolator

    class _Path(toppra.interpolator.AbstractGeometricPath):
        def __call__(self, s, order=0):
            return pieces(s, order)

        @property
        def dof(self):
            return pieces.c.shape[2]

        @property
        def path_interval(self):
            return np.array([0.0, pieces.end])

    grid = _toppra_grid(pieces, options)
    instance = toppra.algorithm.TOPPRA(_limits(tuple(v), tuple(a)), _Path(), gridpoints=grid)
    _, sd, _ = instance.compute_parameterization(0.0, 0.0)
    if sd is None or not np.all(np.isfinite(sd)):
        raise ValueError("path: TOPP-RA found no time parameterization under the robot's limits")
    sd = np.maximum(sd, 0.0)
    sd[0] = sd[-1] = 0.0  # at rest exactly (the solver's end values are ~1e-9)
    return grid, sd


def _quartic_pieces(pieces: _Pieces, grid: np.ndarray, sd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """q(t) exactly, from the path's quadratic pieces and s(t) of constant s̈ between grid points: the
    breaks (N+1,) and each piece's coefficients (N, 5, d) in τ = t - break."""
    ds = np.diff(grid)
    sdd = (sd[1:] ** 2 - sd[:-1] ** 2) / (2 * ds)
    k = np.clip(np.searchsorted(pieces.start, grid[:-1], side="right") - 1, 0, len(pieces.start) - 1)
    # consecutive intervals of one path piece at the same s̈ are one polynomial piece
    new = np.ones(len(ds), dtype=bool)
    new[1:] = (k[1:] != k[:-1]) | ~np.isclose(sdd[1:], sdd[:-1], rtol=1e-9, atol=1e-12)
    first = np.flatnonzero(new)
    last = np.append(first[1:], len(ds))  # each merged piece runs from grid[first] to grid[last]
    k, span = k[first], grid[last] - grid[first]
    dt = 2 * span / np.maximum(sd[first] + sd[last], 1e-300)
    sdd = (sd[last] ** 2 - sd[first] ** 2) / (2 * span)
    a0 = (grid[first] - pieces.start[k])[:, None]
    a1, a2 = sd[first, None], 0.5 * sdd[:, None]
    c0, c1, c2 = pieces.c[k, 0], pieces.c[k, 1], pieces.c[k, 2]
    coeffs = np.stack(
        [
            c0 + c1 * a0 + c2 * a0**2,
            c1 * a1 + 2 * c2 * a0 * a1,
            c1 * a2 + c2 * (a1**2 + 2 * a0 * a2),
            2 * c2 * a1 * a2,
            c2 * a2**2,
        ],
        axis=1,
    )
    return np.concatenate([[0.0], np.cumsum(dt)]), coeffs


def _peak_ratios(breaks: np.ndarray, coeffs: np.ndarray, v: np.ndarray, a: np.ndarray) -> tuple[float, float]:
    """The largest |q̇_j| / v_j and |q̈_j| / a_j over every piece, exactly: q̈ is quadratic in τ (its extreme
    at the ends or its vertex), q̇ cubic (at the ends or the roots of q̈)."""
    h = np.diff(breaks)[:, None]
    c1, c2, c3, c4 = (coeffs[:, i] for i in range(1, 5))

    def qd(t):
        return c1 + 2 * c2 * t + 3 * c3 * t**2 + 4 * c4 * t**3

    def qdd(t):
        return 2 * c2 + 6 * c3 * t + 12 * c4 * t**2

    def inside(t):
        return np.where(np.isfinite(t) & (t > 0) & (t < h), t, 0.0)

    vertex = inside(-6 * c3 / np.where(c4 != 0, 24 * c4, np.inf))
    acc = np.max(np.maximum.reduce([np.abs(qdd(0 * h)), np.abs(qdd(h + 0 * c4)), np.abs(qdd(vertex))]) / a)
    disc = (6 * c3) ** 2 - 4 * (12 * c4) * (2 * c2)
    root = np.sqrt(np.maximum(disc, 0.0))
    linear = -2 * c2 / np.where(c3 != 0, 6 * c3, np.inf)
    with np.errstate(divide="ignore", invalid="ignore"):
        r1 = np.where(c4 != 0, (-6 * c3 + root) / (24 * c4), linear)
        r2 = np.where(c4 != 0, (-6 * c3 - root) / (24 * c4), linear)
    r1, r2 = np.where(disc >= 0, r1, 0.0), np.where(disc >= 0, r2, 0.0)
    vel = np.max(
        np.maximum.reduce(
            [np.abs(qd(0 * h)), np.abs(qd(h + 0 * c4)), np.abs(qd(inside(r1))), np.abs(qd(inside(r2)))]
        )
        / v
    )
    return float(vel), float(acc)


def _piecewise_polynomial(breaks: np.ndarray, coeffs: np.ndarray) -> PiecewisePolynomial:
    d = coeffs.shape[2]
    return PiecewisePolynomial(
        [np.array([[Polynomial(coeffs[k, :, j])] for j in range(d)]) for k in range(len(coeffs))],
        breaks,
    )


def smooth_trajectory(
    path: np.ndarray, robot: RobotSpec, world=None, options: SmoothOptions = SmoothOptions()
) -> tuple[PiecewisePolynomial, SmoothReport]:
    """A trajectory q(t), t in seconds from 0, that blends the path's corners within ``options.deviation``
    and is timed by TOPP-RA under the robot's (scaled) velocity and acceleration limits, from rest to rest.

    With ``world`` (a :class:`~mnp_drake.collision.CollisionWorld`), every blend is collision-checked densely
    (its configurations at half the edge step, each gap an edge of the world's check); a blend that collides
    is halved up to ``blend_attempts`` times, then the trajectory stops at that corner (the straight parts are
    the planned, checked segments). The result is one ``PiecewisePolynomial`` of degree 4 (the quadratic
    blends composed with the quadratic s(t) of each grid interval), C¹. Its largest velocity and
    acceleration are found exactly on every piece; where a limit slips between the TOPP-RA grid points, the
    time is stretched uniformly by the factor that brings it back (velocity scales by 1/k, acceleration by
    1/k²). Where that is slower than stopping at every corner (blends so tight that TOPP-RA's grid costs
    more than they save), the result is :func:`timed_trajectory` 's, every corner a stop. Returns
    (trajectory, :class:`SmoothReport`).
    """
    import toppra.algorithm  # noqa: F401  (about a second on first import, with scipy and matplotlib; not timed)

    start = time.perf_counter()
    path = remove_duplicates(as_path(path, robot.dim))
    if len(path) < 2:
        return timed_trajectory(path, robot), SmoothReport(
            0.0, 0.0, 0.0, 1.0, 0, 0, 0, time.perf_counter() - start
        )
    segment = np.linalg.norm(np.diff(path, axis=0), axis=1)
    directions = np.diff(path, axis=0) / segment[:, None]
    turns = np.zeros(len(path))
    turns[1:-1] = np.linalg.norm(np.diff(directions, axis=0), axis=1)
    lengths = np.zeros(len(path))
    for i in range(1, len(path) - 1):
        if turns[i] > 1e-9:
            lengths[i] = min(4 * options.deviation / turns[i], 0.45 * segment[i - 1], 0.45 * segment[i])
    lengths[lengths < 1e-9] = 0.0  # a blend too small to matter is a sharp corner
    lengths, shrunk = _checked_blend_lengths(path, lengths, world, options.blend_attempts)
    sharp = [i for i in range(1, len(path) - 1) if lengths[i] == 0 and turns[i] > 1e-9]
    v = np.asarray(robot.velocity_limits) * options.velocity_scale
    a = np.asarray(robot.acceleration_limits) * options.acceleration_scale
    breaks, coeffs = [np.zeros(1)], []
    for first, last in zip([0, *sharp], [*sharp, len(path) - 1]):  # rest to rest between the sharp corners
        section = _blended_pieces(
            path[first : last + 1], np.concatenate([[0.0], lengths[first + 1 : last], [0.0]])
        )
        grid, sd = _parameterize(section, v, a, options)
        b, c = _quartic_pieces(section, grid, sd)
        breaks.append(breaks[-1][-1] + b[1:])
        coeffs.append(c)
    breaks, coeffs = np.concatenate(breaks), np.concatenate(coeffs)
    ratios = _peak_ratios(breaks, coeffs, v, a)
    stretch = max(1.0, ratios[0], math.sqrt(ratios[1]))
    if stretch > 1.0:
        stretch *= 1 + 1e-9
        breaks = breaks * stretch
        coeffs = coeffs / stretch ** np.arange(5)[None, :, None]
        ratios = _peak_ratios(breaks, coeffs, v, a)
    stop = timed_trajectory(
        path, robot, TrajectoryOptions(options.velocity_scale, options.acceleration_scale)
    )
    if stop.end_time() < breaks[-1]:  # blends too tight to pay for the grid's slack: stop at the corners
        ts = np.asarray(stop.get_segment_times())
        peak_v = np.abs(stop.MakeDerivative(1).vector_values(ts)).max(axis=1)  # extremes at knots
        peak_a = np.abs(stop.MakeDerivative(2).vector_values((ts[:-1] + ts[1:]) / 2)).max(axis=1)  # const
        trajectory, stretch = stop, 1.0
        ratios = (float(np.max(peak_v / v)), float(np.max(peak_a / a)))
        sharp = [i for i in range(1, len(path) - 1) if turns[i] > 1e-9]
    else:
        trajectory = _piecewise_polynomial(breaks, coeffs)
    report = SmoothReport(
        float(trajectory.end_time()),
        ratios[0],
        ratios[1],
        float(stretch),
        len(path) - 2,
        len(shrunk),
        len(sharp),
        time.perf_counter() - start,
    )
    return trajectory, report
