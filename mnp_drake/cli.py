"""The ``mnp-drake`` command: thin wrappers that parse arguments and call the library."""

from __future__ import annotations

import argparse
import logging
import sys
from typing import Callable

import numpy as np

Command = Callable[[argparse.Namespace], int]
_COMMANDS: dict[str, tuple[Callable[[argparse.ArgumentParser], None], Command, str]] = {}


def command(name: str, help_text: str, add_arguments: Callable[[argparse.ArgumentParser], None]) -> Callable[[Command], Command]:
    """Register a subcommand: ``add_arguments`` fills its parser; the function runs it and returns the exit code."""

    def register(fn: Command) -> Command:
        _COMMANDS[name] = (add_arguments, fn, help_text)
        return fn

    return register


def _robots_args(p: argparse.ArgumentParser) -> None:
    pass


@command("robots", "list the robots with their dimension and joint limits", _robots_args)
def _robots(args: argparse.Namespace) -> int:
    from mnp_drake.robot import available_robots, get_robot

    for name in available_robots():
        spec = get_robot(name)
        print(f"{name}: d = {spec.dim}, workspace {spec.workspace_dim}-D, edge step {spec.edge_step_size}, family {spec.default_family}")
        for j, lo, hi, v in zip(spec.joint_names, spec.lower, spec.upper, spec.velocity_limits):
            print(f"  {j:<14} [{lo:+9.4f}, {hi:+9.4f}]  |v| <= {v:g}")
    return 0


def _scene_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--family", required=True, help="scene family (simple2d, complex3d, panda_cubes, panda_shelves)")
    p.add_argument("--index", type=int, required=True, help="environment index in the family")
    p.add_argument("--robot", help="robot (default: the family's first robot)")
    p.add_argument("--queries", type=int, default=3, help="number of sampled non-trivial queries to draw")
    p.add_argument("--seed", type=int, default=0, help="seed for the cloud and the queries")
    p.add_argument("--points", type=int, help="point-cloud size (default: the paper's for the robot)")
    p.add_argument("--png", help="write a matplotlib PNG (planar robots)")
    p.add_argument("--html", help="write a Meshcat HTML view")
    p.add_argument("--problems", help="also export the scene and its queries as a problem file (JSON)")


@command("scene", "draw a scene with its point cloud and sampled queries", _scene_args)
def _scene(args: argparse.Namespace) -> int:
    from mnp_drake.collision import make_world
    from mnp_drake.pointcloud import sample_surface_points
    from mnp_drake.problems import Problem, ProblemSet, save_problems
    from mnp_drake.queries import sample_queries
    from mnp_drake.scenes import get_family

    family = get_family(args.family)
    robot = args.robot or family.robots[0]
    if robot not in family.robots:
        raise ValueError(f"--robot: family {family.name} is meant for {', '.join(family.robots)}, got {robot}")
    scene = family.make(args.index)
    world = make_world(robot, scene)
    rng = np.random.default_rng(args.seed)
    cloud = sample_surface_points(world, args.points, seed=rng)
    queries = sample_queries(world, args.queries, rng)
    print(f"{scene.name} ({family.split(args.index)}): {len(scene.obstacles)} obstacles, {len(cloud)} cloud points, robot {robot}")
    for i, q in enumerate(queries):
        print(f"  query {i}: start {np.round(q.start, 3).tolist()} goal {np.round(q.goal, 3).tolist()}")
    if args.png:
        from mnp_drake.visualization import plot_scene_2d

        plot_scene_2d(world, args.png, point_cloud=cloud, queries=queries)
        print(f"wrote {args.png}")
    if args.html:
        from mnp_drake.visualization import write_scene_html

        write_scene_html(world, args.html, point_cloud=cloud, queries=queries)
        print(f"wrote {args.html}")
    if args.problems:
        save_problems(ProblemSet(robot, (Problem(scene.name, scene, tuple(queries), None),)), args.problems)
        print(f"wrote {args.problems}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="mnp-drake", description=__doc__)
    parser.add_argument("-v", "--verbose", action="store_true", help="log at INFO level")
    sub = parser.add_subparsers(dest="command", required=True)
    for name, (add_arguments, fn, help_text) in _COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        add_arguments(p)
        p.set_defaults(func=fn)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    import pydrake  # noqa: F401  (pydrake sets the "drake" logger's level on import; override it after)

    logging.getLogger("drake").setLevel(logging.INFO if args.verbose else logging.WARNING)
    try:
        return int(args.func(args))
    except ValueError as exc:
        print(f"mnp-drake {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
