"""Seeded sampling of valid, non-trivial (start, goal) queries, as the paper does: both ends collision-free and
the straight segment between them not."""

from __future__ import annotations

import numpy as np

from mnp_drake.collision import CollisionWorld
from mnp_drake.problems import Query


def sample_free_configurations(world: CollisionWorld, n: int, rng: np.random.Generator, *, batch: int = 256, max_batches: int = 1000) -> np.ndarray:
    """``n`` collision-free configurations uniform in the joint limits, shape (n, d); batch-checked in Drake.

    Raises ValueError if ``max_batches`` batches did not give ``n`` (the scene is almost fully blocked).
    """
    found: list[np.ndarray] = []
    total = 0
    for _ in range(max_batches):
        if total >= n:
            break
        cand = world.robot.sample_uniform(rng, batch)
        free = cand[world.are_free(cand)]
        found.append(free)
        total += len(free)
    if total < n:
        raise ValueError(f"world: found only {total} of {n} free configurations in {max_batches * batch} samples")
    return np.concatenate(found)[:n]


def sample_queries(
    world: CollisionWorld,
    num_queries: int,
    seed: int | np.random.Generator = 0,
    *,
    reject_trivial: bool = True,
    min_distance: float = 0.0,
    max_attempts: int = 100_000,
) -> list[Query]:
    """Seeded (start, goal) pairs with both ends free.

    Args:
        world: robot and obstacles.
        num_queries: how many queries.
        seed: a seed or numpy Generator.
        reject_trivial: drop pairs whose straight segment is collision-free.
        min_distance: minimum start–goal distance in configuration units.
        max_attempts: candidate pairs tried before giving up (ValueError).
    """
    rng = np.random.default_rng(seed)
    queries: list[Query] = []
    attempts = 0
    batch = max(16, 4 * num_queries)
    while len(queries) < num_queries:
        if attempts >= max_attempts:
            raise ValueError(
                f"world: found {len(queries)} of {num_queries} non-trivial queries in {max_attempts} attempts"
            )
        ends = sample_free_configurations(world, 2 * batch, rng)
        starts, goals = ends[:batch], ends[batch:]
        attempts += batch
        keep = np.linalg.norm(goals - starts, axis=1) >= min_distance
        if reject_trivial:
            keep &= ~world.edges_are_free(starts, goals)
        for s, g in zip(starts[keep], goals[keep]):
            if len(queries) < num_queries:
                queries.append(Query(s, g))
    return queries
