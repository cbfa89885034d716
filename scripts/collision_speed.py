"""Configuration and edge checks per second for each robot in an environment of its family (not a test).

    python scripts/collision_speed.py [--threads 1]
"""

from __future__ import annotations

import argparse
import logging
import time

import numpy as np
import pydrake  # noqa: F401

from mnp_drake.collision import make_world
from mnp_drake.robot import available_robots, get_robot
from mnp_drake.scenes import make_scene


def rate(fn, n: int, min_seconds: float = 1.0) -> float:
    calls, start = 0, time.perf_counter()
    while time.perf_counter() - start < min_seconds:
        fn()
        calls += 1
    return calls * n / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--threads", type=int, default=1, help="threads for the batch calls")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    print(f"| robot | family | edge step | single config checks/s | batch config checks/s | batch edge checks/s (edge length) |")
    print("|---|---|---|---|---|---|")
    for name in available_robots():
        spec = get_robot(name)
        world = make_world(spec, make_scene(spec.default_family, 0), parallelism=args.threads)
        rng = np.random.default_rng(0)
        qs = spec.sample_uniform(rng, 2000)
        single = rate(lambda: [world.is_free(q) for q in qs[:200]], 200)
        batch = rate(lambda: world.are_free(qs), len(qs))
        # edges of 10 edge steps (so each edge check is about 11 configuration checks)
        length = 10 * spec.edge_step_size
        d = rng.normal(size=qs.shape)
        ends = np.clip(qs + length * d / np.linalg.norm(d, axis=1, keepdims=True), spec.lower_array, spec.upper_array)
        edges = rate(lambda: world.edges_are_free(qs[:500], ends[:500]), 500)
        print(f"| {name} | {spec.default_family} | {spec.edge_step_size} | {single:,.0f} | {batch:,.0f} | {edges:,.0f} ({length:g}) |")


if __name__ == "__main__":
    main()
