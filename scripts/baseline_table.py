"""BIT* and Informed-RRT* on every robot: time to the first solution, the length reached in 1 s and 10 s,
and the time to reach 1.1x the best length seen (not a test). Each run is its own process, so OMPL's seed
applies to it exactly.

    python scripts/baseline_table.py --queries 10 --time-limit 10 --workers 2 --out baseline.json
"""

from __future__ import annotations

import argparse
import json
import logging

import numpy as np
from tqdm import tqdm

from mnp_drake.processes import run_in_processes


def run_one(task: tuple[str, int, int, str, float]) -> dict:
    import pydrake  # noqa: F401

    logging.getLogger("drake").setLevel(logging.WARNING)
    from mnp_drake.collision import make_world
    from mnp_drake.ompl_planners import OmplOptions
    from mnp_drake.planners import PLANNERS
    from mnp_drake.planning import PlanningProblem
    from mnp_drake.queries import sample_queries
    from mnp_drake.robot import get_robot
    from mnp_drake.scenes import get_family

    robot, env, query, planner, limit = task
    spec = get_robot(robot)
    family = get_family(spec.default_family)
    world = make_world(spec, family.make(family.indices("unseen")[env]))
    q = sample_queries(world, query + 1, seed=env)[query]
    result = (
        PLANNERS[planner]
        .planner_class()(OmplOptions(time_limit=limit, seed=1 + query, simplify_time=0.0))
        .plan(PlanningProblem(world, q.start, q.goal))
    )
    return {
        "robot": robot,
        "env": env,
        "query": query,
        "planner": planner,
        "solved": bool(result),
        "first": result.stats.time_to_first_solution,
        "history": result.stats.cost_history,
    }


def length_at(history: list, t: float) -> float:
    best = [c for s, c in history if s <= t]
    return min(best) if best else float("nan")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument(
        "--robots", nargs="*", default=["point2d", "rigid2d", "link2", "link3", "point3d", "panda"]
    )
    parser.add_argument(
        "--queries", type=int, default=10, help="queries per robot (one per unseen environment)"
    )
    parser.add_argument("--time-limit", type=float, default=10.0)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", help="write the per-run records (JSON)")
    args = parser.parse_args()
    tasks = [
        (r, e, 0, p, args.time_limit)
        for r in args.robots
        for e in range(args.queries)
        for p in ("bitstar", "informed_rrtstar")
    ]
    done = dict(
        tqdm(
            run_in_processes(run_one, [(t,) for t in tasks], args.workers),
            total=len(tasks),
            desc="baseline runs",
        )
    )
    records = [done[(t,)] for t in tasks]
    if args.out:
        with open(args.out, "w") as f:
            json.dump(records, f)
    print(
        "| robot | planner | solved | first solution (s, median) | length @1 s / best | length "
        f"@{args.time_limit:g} s / best | time to 1.1x best (s, median) |"
    )
    print("|---|---|---|---|---|---|---|")
    for robot in args.robots:
        best = {}
        for r in records:
            if r["robot"] == robot and r["history"]:
                best[r["env"]] = min(best.get(r["env"], np.inf), min(c for _, c in r["history"]))
        for planner in ("bitstar", "informed_rrtstar"):
            rs = [r for r in records if r["robot"] == robot and r["planner"] == planner]
            solved = [r for r in rs if r["solved"]]
            first = np.median([r["first"] for r in solved]) if solved else float("nan")
            l1 = (
                np.nanmean([length_at(r["history"], 1.0) / best[r["env"]] for r in solved])
                if solved
                else float("nan")
            )
            l10 = (
                np.nanmean([length_at(r["history"], args.time_limit) / best[r["env"]] for r in solved])
                if solved
                else float("nan")
            )
            t11 = [next((s for s, c in r["history"] if c <= 1.1 * best[r["env"]]), np.inf) for r in solved]
            reached = [t for t in t11 if np.isfinite(t)]
            t11s = (
                f"{np.median(reached):.3f} ({len(reached)}/{len(rs)} reach it)"
                if reached
                else f"- (0/{len(rs)})"
            )
            print(
                f"| {robot} | {planner} | {len(solved)}/{len(rs)} | {first:.3f} | {l1:.3f} | {l10:.3f} | "
                f"{t11s} |"
            )


if __name__ == "__main__":
    main()
