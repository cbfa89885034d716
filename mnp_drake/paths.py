"""Path tools shared by every planner: length, interpolation, feasibility and the paper's PathSimplify.

A path is an array (K, d) of waypoints joined by straight segments. Collision checks go to Drake's batch calls
(one call per feasibility test; one call per anchor in PathSimplify), never a Python loop over interpolated
configurations.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from mnp_drake.collision import CollisionWorld


def as_path(path: object, dim: int, field: str = "path") -> np.ndarray:
    """``path`` as a finite float array (K, dim) with K >= 1, or ValueError naming ``field``."""
    arr = np.asarray(path, dtype=float)
    if arr.ndim != 2 or arr.shape[1] != dim or len(arr) == 0:
        raise ValueError(f"{field}: expected shape (K, {dim}) with K >= 1, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{field}: contains NaN or inf")
    return arr


def path_length(path: np.ndarray) -> float:
    """Sum of the segment lengths in the (Euclidean) configuration metric."""
    path = np.asarray(path, dtype=float)
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum()) if len(path) > 1 else 0.0


def interpolate(path: np.ndarray, step: float) -> np.ndarray:
    """The path resampled so that consecutive configurations are at most ``step`` apart; waypoints are kept.

    Returns (M, d) with M >= K.
    """
    if step <= 0:
        raise ValueError(f"step: expected a positive distance, got {step}")
    path = np.asarray(path, dtype=float)
    if len(path) < 2:
        return path.copy()
    pieces = []
    for a, b in zip(path[:-1], path[1:]):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
        pieces.append(a + np.linspace(0.0, 1.0, n, endpoint=False)[:, None] * (b - a))
    pieces.append(path[-1:])
    return np.concatenate(pieces)


def segment_feasibility(world: CollisionWorld, path: np.ndarray) -> np.ndarray:
    """Flags (K - 1,) bool: whether each segment (ends included) is free at the checker's edge step."""
    path = np.asarray(path, dtype=float)
    if len(path) < 2:
        return np.zeros(0, dtype=bool)
    return world.edges_are_free(path[:-1], path[1:])


def is_feasible(world: CollisionWorld, path: np.ndarray) -> bool:
    """The paper's IsFeasible: every waypoint and every segment collision-free (a single waypoint: it is
    free)."""
    path = np.asarray(path, dtype=float)
    if len(path) == 1:
        return world.is_free(path[0])
    return bool(segment_feasibility(world, path).all())


def simplify(
    world: CollisionWorld,
    path: np.ndarray,
    *,
    count_edges: Callable[[int], None] | None = None,
    out_of_time: Callable[[], bool] | None = None,
) -> np.ndarray:
    """The paper's PathSimplify (lazy vertex contraction): from each kept waypoint, jump to the farthest later
    waypoint it connects to by a free straight segment, dropping those in between.

    Never lengthens the path (triangle inequality) and keeps both ends. A colliding segment with no shortcut
    around it is kept as it is, so that Replan can repair it. One batch edge check per kept waypoint;
    ``count_edges`` is told how many edges each batch checks. ``out_of_time`` is asked before each batch: once
    it answers True, the waypoints not yet passed are kept as they are (a planner's budget bounds the pass).
    """
    path = np.asarray(path, dtype=float)
    if len(path) <= 2:
        return path.copy()
    keep = [0]
    a = 0
    while a < len(path) - 1:
        if out_of_time is not None and out_of_time():
            keep.extend(range(a + 1, len(path)))
            break
        candidates = path[a + 1 :]
        free = world.edges_are_free(np.repeat(path[a : a + 1], len(candidates), axis=0), candidates)
        if count_edges is not None:
            count_edges(len(candidates))
        hits = np.flatnonzero(free)
        a = a + 1 + int(hits[-1]) if hits.size else a + 1
        keep.append(a)
    return path[keep]


def remove_duplicates(path: np.ndarray, tol: float = 1e-12) -> np.ndarray:
    """Drop consecutive waypoints closer than ``tol``."""
    path = np.asarray(path, dtype=float)
    if len(path) < 2:
        return path.copy()
    keep = np.concatenate([[True], np.linalg.norm(np.diff(path, axis=0), axis=1) > tol])
    keep[-1] = True
    out = path[keep]
    if len(out) >= 2 and np.linalg.norm(out[-1] - out[-2]) <= tol:
        out = np.delete(out, -2, axis=0)
    return out
