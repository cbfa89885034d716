"""Fuzz the compiled sphere check against Drake's checker (not a test).

    python scripts/fuzz_fast_collision.py [--edges 100000] [--robots point2d link3 panda] [--envs 5]

For each robot, in ``--envs`` environments of its family: random configurations and planner-like edges (free
start, 2-15 % of the joint-limit box's diagonal long), checked by ``collision="spheres"`` and by
``collision="drake"`` (the same padding and edge step). Counts the answers that differ (there must be none),
and, as a reference for what a fixed-step edge means, the edges both call free that collide when re-checked by
Drake at a tenth of the edge step with no padding.
"""

from __future__ import annotations

import argparse
import logging

import numpy as np
from tqdm import tqdm

from mnp_drake.collision import make_world
from mnp_drake.robot import get_robot
from mnp_drake.scenes import make_scene


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--robots", nargs="+", default=["point2d", "rigid2d", "link2", "link3", "point3d", "panda"]
    )
    parser.add_argument(
        "--edges", type=int, default=100_000, help="edges per robot (and as many configurations)"
    )
    parser.add_argument("--envs", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    print(
        "| robot | environments | configurations | differ | edges | free | differ | free at the step, "
        "colliding at a tenth unpadded |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for name in args.robots:
        spec = get_robot(name)
        rng = np.random.default_rng(args.seed)
        per_env = args.edges // args.envs
        totals = np.zeros(6, dtype=int)
        for env in tqdm(range(args.envs), desc=name, leave=False):
            scene = make_scene(spec.default_family, env)
            fast = make_world(spec, scene)
            drake = make_world(spec, scene, collision="drake")
            fine = make_world(
                spec,
                scene,
                edge_step_size=spec.edge_step_size / 10,
                env_collision_padding=0.0,
                self_collision_padding=0.0,
                collision="drake",
            )
            qs = spec.sample_uniform(rng, per_env)
            totals[0] += len(qs)
            totals[1] += int(np.sum(fast.are_free(qs) != drake.are_free(qs)))
            starts = qs[drake.are_free(qs)]
            direction = rng.normal(size=starts.shape)
            direction /= np.linalg.norm(direction, axis=1, keepdims=True)
            length = rng.uniform(0.02, 0.15, (len(starts), 1)) * np.linalg.norm(
                spec.upper_array - spec.lower_array
            )
            ends = np.clip(starts + length * direction, spec.lower_array, spec.upper_array)
            got, expected = fast.edges_are_free(starts, ends), drake.edges_are_free(starts, ends)
            totals[2] += len(starts)
            totals[3] += int(expected.sum())
            totals[4] += int(np.sum(got != expected))
            both = np.flatnonzero(got & expected)
            totals[5] += int(np.sum(~fine.edges_are_free(starts[both], ends[both])))
        print(
            f"| {name} | {args.envs} | {totals[0]:,} | {totals[1]} | {totals[2]:,} | {totals[3]:,} | "
            f"{totals[4]} | {totals[5]} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
