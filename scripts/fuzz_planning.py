"""Fuzz planning with certified edge checks: seeded queries on every robot with every planner, each solved
path re-checked at a tenth of the robot's edge step with no padding (not a test; the tests run a small seeded
version). Prints a Markdown table; a non-zero "solved but colliding" is a bug.

    python scripts/fuzz_planning.py --envs 10 --queries 14 [--robots point2d ...] [--planners rrtconnect mnp
    ...]
"""

from __future__ import annotations

import argparse
import json
import logging
from pathlib import Path

import pydrake  # noqa: F401  (pydrake sets the "drake" logger's level on import; quiet it after)

from mnp_drake.audit import certified_planning_fuzz
from mnp_drake.files import atomic_write_text
from mnp_drake.robot import available_robots

PLANNERS = [
    "rrtconnect",
    "rrt",
    "bitstar",
    "informed_rrtstar",
    "rrtstar",
    "mnp",
    "mnp_origin",
    "mnp_rrtconnect",
    "uninformed",
    "uninformed_origin",
    "mpnet_nr",
    "mpnet_hr",
]


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--envs", type=int, default=10, help="unseen environments per robot (default 10)")
    parser.add_argument("--queries", type=int, default=14, help="queries per environment (default 14)")
    parser.add_argument(
        "--robots", nargs="+", default=list(available_robots()), help="robots (default: all six)"
    )
    parser.add_argument(
        "--planners", nargs="+", default=PLANNERS, help="registry names (default: every distinct planner)"
    )
    parser.add_argument("--time-limit", type=float, default=0.5, help="budget per query (s; default 0.5)")
    parser.add_argument("--seed", type=int, default=0, help="seed (default 0)")
    parser.add_argument(
        "--failures", type=Path, help="write every solved-but-colliding path here (JSON), to replay"
    )
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    total, solved, false, failures = 0, 0, 0, []
    print("| robot | planner | queries | solved | solved but colliding |")
    print("|---|---|---|---|---|", flush=True)
    for robot in args.robots:  # each robot's rows as soon as it is done
        result = certified_planning_fuzz(
            robot, args.planners, args.envs, args.queries, time_limit=args.time_limit, seed=args.seed
        )
        for name in args.planners:
            n, s, f = (
                result.queries.get(name, 0),
                result.solved.get(name, 0),
                result.false_solved.get(name, 0),
            )
            print(f"| {robot} | {name} | {n} | {s} | {f} |", flush=True)
            total, solved, false = total + n, solved + s, false + f
        failures += result.failures
        if args.failures is not None:
            atomic_write_text(args.failures, json.dumps(failures))
    print(f"| all | all | {total} | {solved} | {false} |")


if __name__ == "__main__":
    main()
