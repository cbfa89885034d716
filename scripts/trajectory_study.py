"""Smooth trajectories against stopping at every waypoint, on planned queries (not a test).

    python scripts/trajectory_study.py [--robot panda --family panda_cubes] [--envs 10 --queries 3] [--planner
    mnp]

For each query of the family's unseen split: the planner's path, timed both ways; the smooth one's duration
ratio, its largest limit ratio at 1 kHz, the blends it shrank or dropped, the time it took against the
planning time, and its configurations at 1 kHz re-checked unpadded at a tenth of the edge step (Drake).
"""

from __future__ import annotations

import argparse
import logging

import numpy as np

from mnp_drake.benchmark import family_environment
from mnp_drake.collision import make_world
from mnp_drake.planners import make_planner
from mnp_drake.robot import get_robot
from mnp_drake.scenes import get_family
from mnp_drake.trajectory import smooth_trajectory, timed_trajectory


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--robot", default="panda")
    parser.add_argument("--family", default=None)
    parser.add_argument("--envs", type=int, default=10)
    parser.add_argument("--queries", type=int, default=3)
    parser.add_argument("--planner", default="mnp")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    spec = get_robot(args.robot)
    family = args.family or spec.default_family
    rows = []
    for env in list(get_family(family).indices("unseen"))[: args.envs]:
        world, cloud, queries = family_environment(spec, family, env, args.queries, seed=0)
        fine = make_world(
            spec,
            world.scene,
            edge_step_size=spec.edge_step_size / 10,
            env_collision_padding=0.0,
            self_collision_padding=0.0,
            collision="drake",
        )
        planner = make_planner(args.planner, world, seed=0, time_limit=1.0)
        for q in queries:
            result = planner.plan(q.start, q.goal, point_cloud=cloud)
            if not result:
                continue
            stop = timed_trajectory(result.path, spec).end_time()
            trajectory, report = smooth_trajectory(result.path, spec, world)
            ts = np.append(np.arange(0.0, trajectory.end_time(), 1e-3), trajectory.end_time())
            qs = np.asarray([trajectory.value(t).ravel() for t in ts])
            collisions = int(np.sum(~fine.edges_are_free(qs[:-1], qs[1:])))
            rows.append(
                (
                    report.duration / stop,
                    max(report.velocity_ratio, report.acceleration_ratio),
                    report.shrunk,
                    report.stopped,
                    report.corners,
                    report.compute_time,
                    result.planning_time,
                    collisions,
                    stop,
                    report.duration,
                )
            )
    a = np.array(rows, dtype=float)
    print(f"{spec.name} / {family}, {args.planner}: {len(a)} solved queries")
    print(
        "| median duration smooth / stop | median duration (s), smooth / stop | largest limit ratio at 1 kHz "
        "| "
        "blends shrunk / dropped / corners | median compute time / planning time | collisions re-checked |"
    )
    print("|---|---|---|---|---|---|")
    print(
        f"| {np.median(a[:, 0]):.2f} | {np.median(a[:, 9]):.2f} / {np.median(a[:, 8]):.2f} | "
        f"{a[:, 1].max():.6f} | "
        f"{int(a[:, 2].sum())} / {int(a[:, 3].sum())} / {int(a[:, 4].sum())} | "
        f"{np.median(a[:, 5] / a[:, 6]):.2f} "
        f"({1e3 * np.median(a[:, 5]):.0f} ms / {1e3 * np.median(a[:, 6]):.0f} ms) | {int(a[:, 7].sum())} |"
    )


if __name__ == "__main__":
    main()
