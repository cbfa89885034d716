"""Does MNP(RRT) go round the blocks on other sides than its network-free ablation, and what does that cost in
length? On the benchmark's unseen 2-D point queries (not a test; see mnp_drake.multimodality.path_sides):

    python scripts/path_sides.py --model point2d --envs 10 --queries 10
"""

from __future__ import annotations

import argparse
import logging

import numpy as np

from mnp_drake.multimodality import path_sides
from mnp_drake.robot import get_robot
from mnp_drake.scenes import get_family


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--model", default="point2d", help="a shipped 2-D point model's name or an MNP checkpoint (.pt)"
    )
    parser.add_argument("--envs", type=int, default=10, help="the first unseen environments")
    parser.add_argument("--queries", type=int, default=10, help="queries per environment")
    parser.add_argument("--time-limit", type=float, default=1.0, help="each planner's budget a query (s)")
    parser.add_argument("--seed", type=int, default=0, help="the benchmark's seed")
    args = parser.parse_args()
    logging.basicConfig(level=logging.WARNING)
    envs = list(get_family(get_robot("point2d").default_family).indices("unseen"))[: args.envs]
    rows = path_sides(args.model, envs, args.queries, seed=args.seed, time_limit=args.time_limit)
    if not rows:
        print("no query solved by both planners")
        return 1
    ratio = np.array([r.length_ratio for r in rows])
    other = np.array([bool(r.obstacles_between) for r in rows])
    print(
        f"{len(rows)} queries solved by both MNP(RRT) and Uninformed(RRT); on another side of a block: {other.sum()}"
    )
    print(
        f"MNP's length over the Gaussian's: mean {ratio.mean():.3f}; where the sides agree {ratio[~other].mean() if (~other).any() else float('nan'):.3f}, "
        f"where they differ {ratio[other].mean() if other.any() else float('nan'):.3f}"
    )
    print(
        f"MNP's paths over 1.3x the Gaussian's: {(ratio > 1.3).sum()}, of them on another side: {(other & (ratio > 1.3)).sum()}"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
