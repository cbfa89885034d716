"""Configuration and edge checks per second for each robot in an environment of its family, and edge checks at
the fixed step against certified ones (Drake queries and microseconds per edge), on one thread (not a test).

    python scripts/collision_speed.py [--threads 1] [--mbm PATH/TO/motionbenchmaker/panda]

With --mbm the Panda is also measured in the first MotionBenchMaker bookshelf_tall scene, at the set's finger
opening.
"""

from __future__ import annotations

import argparse
import logging
import time
from pathlib import Path

import numpy as np
import pydrake  # noqa: F401

from mnp_drake.certified import planner_like_edges
from mnp_drake.collision import make_world
from mnp_drake.robot import available_robots, get_robot
from mnp_drake.scenes import make_scene


def rate(fn, n: int, min_seconds: float = 1.0) -> float:
    calls, start = 0, time.perf_counter()
    while time.perf_counter() - start < min_seconds:
        fn()
        calls += 1
    return calls * n / (time.perf_counter() - start)


def edge_table(label: str, spec, scene, rng: np.random.Generator, n: int = 300) -> str:
    """One row: fixed-step vs certified per-edge cost on the same planner-like edges, one edge per call."""
    fixed = make_world(spec, scene, parallelism=1)
    certified = make_world(spec, scene, parallelism=1, edge_check="certified")
    starts, ends = planner_like_edges(fixed, n, rng, oversample=20)
    t = time.perf_counter()
    fixed_free = [fixed.edge_is_free(a, b) for a, b in zip(starts, ends)]
    t_fixed = (time.perf_counter() - t) / len(starts)
    steps = np.mean([np.ceil(np.linalg.norm(b - a) / spec.edge_step_size) + 1 for a, b in zip(starts, ends)])
    stats = certified.certified_checker().stats
    t = time.perf_counter()
    cert_free = [certified.edge_is_free(a, b) for a, b in zip(starts, ends)]
    t_cert = (time.perf_counter() - t) / len(starts)
    return (
        f"| {label} | {len(starts)} | {np.mean(fixed_free):.2f} / {np.mean(cert_free):.2f} | {steps:.1f} | {1e6 * t_fixed:,.0f} | "
        f"{stats.queries / stats.edges:.1f} | {1e6 * t_cert:,.0f} | {t_fixed / t_cert:.2f}x |"
    )


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--threads", type=int, default=1, help="threads for the batch calls")
    parser.add_argument(
        "--mbm", type=Path, default=None, help="folder holding the MotionBenchMaker Panda sets"
    )
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    print(
        "| robot | family | edge step | single config checks/s | batch config checks/s | batch edge checks/s (edge length) |"
    )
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
        ends = np.clip(
            qs + length * d / np.linalg.norm(d, axis=1, keepdims=True), spec.lower_array, spec.upper_array
        )
        edges = rate(lambda: world.edges_are_free(qs[:500], ends[:500]), 500)
        print(
            f"| {name} | {spec.default_family} | {spec.edge_step_size} | {single:,.0f} | {batch:,.0f} | {edges:,.0f} ({length:g}) |"
        )
    print()
    print(
        "| robot / scene | edges | free (fixed / certified) | fixed: configurations per edge | fixed: us per edge | "
        "certified: distance queries per edge | certified: us per edge | speed-up |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for name in available_robots():
        spec = get_robot(name)
        print(
            edge_table(
                f"{name} / {spec.default_family} 0",
                spec,
                make_scene(spec.default_family, 0),
                np.random.default_rng(1),
            )
        )
    if args.mbm is not None:
        from mnp_drake.problems import load_motionbenchmaker

        problems = load_motionbenchmaker(args.mbm / "bookshelf_tall", limit=1)
        print(
            edge_table(
                "panda / MotionBenchMaker bookshelf_tall 0001",
                problems.robot_spec(),
                problems.problems[0].scene,
                np.random.default_rng(1),
            )
        )


if __name__ == "__main__":
    main()
