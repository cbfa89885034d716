"""Smooth trajectories against stopping at every waypoint, on planned queries (not a test).

    python scripts/trajectory_study.py [--robot panda --family panda_cubes] [--envs 10 --queries 3]
        [--planner mnp] [--deviation 0.1 ...]
    python scripts/trajectory_study.py --problems mbm.json --planner mnp_rrtconnect --model panda_shelves

For each query (the family's unseen split, or each problem of a problem file such as `mnp-drake import-mbm`
writes): the planner's path, timed both ways; the smooth one's duration ratio, its largest limit ratio (exact
on its pieces, and at 1 kHz), the blends it shrank or dropped, the time it took against the planning time, and
its configurations at 1 kHz re-checked unpadded at a tenth of the edge step (Drake), and the least time any
trajectory from rest at the start to rest at the goal can take (each joint alone, bang-bang, obstacles
ignored) against stopping at every waypoint: the bound no timing of any path can beat. One row per deviation.
"""

from __future__ import annotations

import argparse
import logging

import numpy as np
from tqdm import tqdm

from mnp_drake.benchmark import family_environment
from mnp_drake.collision import make_world
from mnp_drake.planners import make_planner
from mnp_drake.problems import load_problems
from mnp_drake.robot import get_robot
from mnp_drake.scenes import get_family
from mnp_drake.trajectory import SmoothOptions, smooth_trajectory, timed_trajectory


def _queries(args):
    """(world, point cloud or None, query) for each query of the study."""
    if args.problems:
        problem_set = load_problems(args.problems)
        spec = problem_set.robot_spec()
        for problem in problem_set.problems[: args.limit]:
            world = make_world(spec, problem.scene)
            for q in problem.queries:
                yield world, problem.point_cloud, q
        return
    spec = get_robot(args.robot)
    family = args.family or spec.default_family
    for env in list(get_family(family).indices("unseen"))[: args.envs]:
        world, cloud, queries = family_environment(spec, family, env, args.queries, seed=0)
        for q in queries:
            yield world, cloud, q


def _limit_ratio_at(trajectory, world, rate=1000.0) -> float:
    ts = np.append(np.arange(0.0, trajectory.end_time(), 1.0 / rate), trajectory.end_time())
    v, a = np.asarray(world.robot.velocity_limits), np.asarray(world.robot.acceleration_limits)
    qd = np.abs(trajectory.MakeDerivative(1).vector_values(ts)) / v[:, None]
    qdd = np.abs(trajectory.MakeDerivative(2).vector_values(ts)) / a[:, None]
    return float(max(qd.max(), qdd.max()))


def _least_time(start: np.ndarray, goal: np.ndarray, world) -> float:
    """The rest-to-rest time of the slowest joint moving alone from start to goal under its limits (s)."""
    d = np.abs(goal - start)
    v, a = np.asarray(world.robot.velocity_limits), np.asarray(world.robot.acceleration_limits)
    return float(np.max(np.where(d * a >= v**2, d / v + v / a, 2 * np.sqrt(d / a))))


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--robot", default="panda")
    parser.add_argument("--family", default=None)
    parser.add_argument("--envs", type=int, default=10)
    parser.add_argument("--queries", type=int, default=3)
    parser.add_argument("--problems", help="a problem file instead of a family")
    parser.add_argument("--limit", type=int, default=None, help="the problem file's first N problems")
    parser.add_argument("--planner", default="mnp")
    parser.add_argument("--model", default=None)
    parser.add_argument("--deviation", type=float, nargs="+", default=[0.1])
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    rows = {d: [] for d in args.deviation}
    planners, fine = {}, {}
    for world, cloud, q in tqdm(list(_queries(args)), desc="queries"):
        if id(world) not in planners:
            planners[id(world)] = make_planner(args.planner, world, model=args.model, seed=0, time_limit=1.0)
            fine[id(world)] = make_world(
                world.robot,
                world.scene,
                edge_step_size=world.robot.edge_step_size / 10,
                env_collision_padding=0.0,
                self_collision_padding=0.0,
                collision="drake",
            )
        result = planners[id(world)].plan(q.start, q.goal, point_cloud=cloud)
        if not result:
            continue
        stop = timed_trajectory(result.path, world.robot).end_time()
        straight = _least_time(q.start, q.goal, world)
        for deviation in args.deviation:
            trajectory, report = smooth_trajectory(
                result.path, world.robot, world, SmoothOptions(deviation=deviation)
            )
            ts = np.append(np.arange(0.0, trajectory.end_time(), 1e-3), trajectory.end_time())
            qs = np.asarray(trajectory.vector_values(ts)).T
            collisions = int(np.sum(~fine[id(world)].edges_are_free(qs[:-1], qs[1:])))
            rows[deviation].append(
                (
                    report.duration / stop,
                    max(report.velocity_ratio, report.acceleration_ratio),
                    _limit_ratio_at(trajectory, world),
                    report.shrunk,
                    report.stopped,
                    report.corners,
                    report.compute_time,
                    result.planning_time,
                    collisions,
                    stop,
                    report.duration,
                    straight / stop,
                )
            )
    source = args.problems or f"{args.robot} / {args.family or get_robot(args.robot).default_family}"
    print(f"{source}, {args.planner}: {len(rows[args.deviation[0]])} solved queries")
    print(
        "| deviation | median duration smooth / stop | median duration (s), smooth / stop "
        "| largest limit ratio, exact / at 1 kHz | blends shrunk / dropped / corners "
        "| median compute time / planning time | "
        "collisions re-checked | median least time / stop |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for deviation, r in rows.items():
        a = np.array(r, dtype=float)
        print(
            f"| {deviation:g} | {np.median(a[:, 0]):.2f} "
            f"| {np.median(a[:, 10]):.2f} / {np.median(a[:, 9]):.2f} | "
            f"{a[:, 1].max():.6f} / {a[:, 2].max():.6f} | "
            f"{int(a[:, 3].sum())} / {int(a[:, 4].sum())} / {int(a[:, 5].sum())} | "
            f"{np.median(a[:, 6] / a[:, 7]):.2f} "
            f"({1e3 * np.median(a[:, 6]):.1f} ms / {1e3 * np.median(a[:, 7]):.1f} ms) "
            f"| {int(a[:, 8].sum())} | {np.median(a[:, 11]):.2f} |"
        )


if __name__ == "__main__":
    main()
