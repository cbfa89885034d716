"""Fuzz the certified edge check: random planner-like edges per robot in several environments of its family;
every edge it calls free is re-checked at a tenth of the robot's edge step with no padding (not a test; the
tests run a small seeded version).

    python scripts/fuzz_certified.py --edges 10000 --envs 5 [--robots point2d link2 ...]
"""

from __future__ import annotations

import argparse
import logging

import numpy as np
import pydrake  # noqa: F401  (pydrake sets the "drake" logger's level on import; quiet it after)
from tqdm import tqdm

from mnp_drake.certified import fuzz_edges
from mnp_drake.collision import make_world
from mnp_drake.robot import available_robots, get_robot
from mnp_drake.scenes import make_scene


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--edges", type=int, default=10000, help="edges per robot (default 10000)")
    parser.add_argument(
        "--envs", type=int, default=5, help="environments per robot, the edges split among them (default 5)"
    )
    parser.add_argument("--robots", nargs="+", default=list(available_robots()), help="robots (default: all)")
    parser.add_argument("--seed", type=int, default=0, help="seed (default 0)")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    print("| robot | environments | edges | called free | false free |")
    print("|---|---|---|---|---|")
    for name in args.robots:
        spec = get_robot(name)
        rng = np.random.default_rng([args.seed, len(name)])
        called = false = 0
        for env in tqdm(range(args.envs), desc=name):
            scene = make_scene(spec.default_family, env)
            world = make_world(spec, scene, edge_check="certified")
            reference = make_world(
                spec,
                scene,
                edge_step_size=spec.edge_step_size / 10,
                env_collision_padding=0.0,
                self_collision_padding=0.0,
            )
            result = fuzz_edges(world, reference, args.edges // args.envs, rng)
            called, false = called + result.called_free, false + result.false_free
        print(
            f"| {name} | {args.envs} | {args.envs * (args.edges // args.envs)} | {called} | {false} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
