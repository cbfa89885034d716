"""The ``mnp-drake`` command: thin wrappers that parse arguments and call the library.

Each command imports what it uses inside its function, so that ``mnp-drake --help`` and a command line's
errors come back at once, without loading Drake, OMPL or torch.
"""

from __future__ import annotations

import argparse
import logging
import os
import re
import sys
from collections.abc import Callable
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

import numpy as np

Command = Callable[[argparse.Namespace], int]
_COMMANDS: dict[str, tuple[Callable[[argparse.ArgumentParser], None], Command, str]] = {}


def command(
    name: str, help_text: str, add_arguments: Callable[[argparse.ArgumentParser], None]
) -> Callable[[Command], Command]:
    """Register a subcommand: ``add_arguments`` fills its parser; the function runs it and returns the exit
    code."""

    def register(fn: Command) -> Command:
        _COMMANDS[name] = (add_arguments, fn, help_text)
        return fn

    return register


def positive_int(text: str) -> int:
    """An argparse type: a positive integer (argparse names the option in its error)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return value


def positive_float(text: str) -> float:
    """An argparse type: a positive finite number (seconds, metres ...)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}") from None
    if not (np.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}")
    return value


def add_robot_arguments(p: argparse.ArgumentParser, default: str = "the family's first robot") -> None:
    """``--robot`` (a shipped robot) or ``--robot-model`` (the user's own, with ``--srdf`` and
    ``--base-frame``)."""
    group = p.add_argument_group("robot")
    group.add_argument("--robot", help=f"a shipped robot (`mnp-drake robots` lists them); default: {default}")
    group.add_argument(
        "--robot-model",
        metavar="PATH",
        help="your own robot instead: a URDF or SDF file, or a robot YAML "
        "(the keys of robots/*/spec.yaml, only `model` required)",
    )
    group.add_argument(
        "--srdf",
        metavar="PATH",
        help="with --robot-model: an SRDF whose disable_collisions pairs are never checked",
    )
    group.add_argument(
        "--base-frame",
        metavar="NAME",
        help="with --robot-model: a frame of the model welded to the world "
        "(for a model whose base is not welded in the file)",
    )
    add_description_arguments(group)


def add_description_arguments(group) -> None:
    """What a ROS description needs: packages, xacro arguments, welds and the planning group."""
    group.add_argument(
        "--package-path",
        metavar="NAME=DIR",
        action="append",
        default=[],
        help="with --robot-model: where package NAME is (repeatable); searched before the package.xml "
        "files above the model and ROS_PACKAGE_PATH",
    )
    group.add_argument(
        "--xacro-arg",
        metavar="NAME=VALUE",
        action="append",
        default=[],
        help="with a .xacro --robot-model: a xacro argument (repeatable)",
    )
    group.add_argument(
        "--weld",
        metavar="JOINT=VALUE",
        action="append",
        default=[],
        help="with --robot-model: weld JOINT at VALUE (m or rad; repeatable); joints outside the planning "
        "group are welded at zero clipped into their limits unless given here",
    )
    group.add_argument(
        "--joints",
        metavar="JOINT",
        nargs="+",
        help="with --robot-model: the planning group (default: every movable joint but mimic joints)",
    )
    group.add_argument(
        "--group", metavar="NAME", help="with --robot-model and --srdf: the SRDF planning group to plan"
    )
    group.add_argument(
        "--collision-from-visual",
        action="store_true",
        help="with --robot-model: links without collision geometry collide with their visual geometry",
    )
    group.add_argument(
        "--auto-collision-filters",
        action="store_true",
        help="with --robot-model and no SRDF: never check the link pairs in collision at the zero "
        "configuration or in 95%% of random ones (MoveIt Setup Assistant's default and always pairs)",
    )


def _pairs(values: list[str], flag: str, number: bool) -> dict:
    out = {}
    for value in values:
        name, sep, rest = value.partition("=")
        if not sep or not name or not rest:
            raise ValueError(f"{flag}: expected NAME=VALUE, got {value!r}")
        if number:
            try:
                out[name] = float(rest)
            except ValueError:
                raise ValueError(f"{flag}: {name}={rest!r}: expected a number") from None
        else:
            out[name] = rest
    return out


def description_facts(args: argparse.Namespace) -> dict:
    """The robot-YAML keys the description flags give."""
    return {
        "package_paths": _pairs(getattr(args, "package_path", []), "--package-path", False),
        "xacro_args": _pairs(getattr(args, "xacro_arg", []), "--xacro-arg", False),
        "welded_joints": _pairs(getattr(args, "weld", []), "--weld", True),
        "joints": getattr(args, "joints", None),
        "group": getattr(args, "group", None),
        "collision_from_visual": getattr(args, "collision_from_visual", False),
        "auto_collision_filters": getattr(args, "auto_collision_filters", False),
    }


def robot_from_arguments(args: argparse.Namespace) -> str | None:
    """The robot reference that --robot / --robot-model / --srdf / --base-frame give, or None for none."""
    from mnp_drake.robot import get_robot, robot_reference

    facts = {k: v for k, v in description_facts(args).items() if v not in (None, {}, [], False)}
    if args.robot_model is None:
        if args.srdf or args.base_frame or facts:
            raise ValueError(
                f"--srdf, --base-frame{''.join(', --' + k.replace('_', '-') for k in facts)}: they go with "
                "--robot-model"
            )
        if args.robot is not None:
            get_robot(args.robot)  # an unknown name fails here, naming the shipped robots
        return args.robot
    if args.robot is not None:
        raise ValueError("--robot, --robot-model: give one of them")
    path = Path(args.robot_model)
    if path.suffix.lower() in (".yaml", ".yml"):
        if args.srdf or args.base_frame or facts:
            raise ValueError(
                "--srdf, --base-frame, the description flags: a robot YAML names its own (keys srdf, "
                "base_frame, ...)"
            )
        reference = str(path.resolve())
    else:
        reference = robot_reference(path, srdf=args.srdf, base_frame=args.base_frame, **facts)
    get_robot(reference)  # a model that cannot be planned fails here, naming the joint or body
    return reference


def family_argument(name: str | None) -> str | None:
    """A --family value as the library takes it: a built-in name as it is, a family file as an absolute
    path."""
    if name is not None and name.endswith((".yaml", ".yml")):
        return str(Path(name).resolve())
    return name


def add_collision_argument(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--collision",
        choices=["spheres", "drake"],
        default="spheres",
        help="which check answers: the compiled sphere model with Drake where it cannot decide (default), or "
        "Drake alone",
    )


def _robots_args(p: argparse.ArgumentParser) -> None:
    pass


def _planners_args(p: argparse.ArgumentParser) -> None:
    del p  # no options


@command(
    "planners",
    "list the planner registry: name, label, whether it optimizes or needs a model",
    _planners_args,
)
def _planners(args: argparse.Namespace) -> int:
    from mnp_drake.planners import PLANNERS

    print("| name | label | optimizes | needs a model | what |")
    print("|---|---|---|---|---|")
    for r in PLANNERS.values():
        print(f"| `{r.name}` | {r.label} | {r.optimizes} | {r.learned} | {r.description} |")
    return 0


def _report_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--results", default="docs/results", help="the folder of current runs (default: docs/results)"
    )
    p.add_argument("--out", default="docs/results.md", help="the page to write (default: docs/results.md)")


@command("report", "write the results page from the current runs and the shipped models' cards", _report_args)
def _report(args: argparse.Namespace) -> int:
    from mnp_drake.files import atomic_write_text
    from mnp_drake.models import pretrained_models
    from mnp_drake.reports import results_page
    from mnp_drake.robot import robots_root

    cards = [Path(str(robots_root() / e["card"])) for e in pretrained_models().values() if "card" in e]
    atomic_write_text(Path(args.out), results_page(args.results, cards))
    print(f"wrote {args.out}")
    return 0


@command("robots", "list the robots with their dimension and joint limits", _robots_args)
def _robots(args: argparse.Namespace) -> int:
    from mnp_drake.robot import available_robots, get_robot

    for name in available_robots():
        spec = get_robot(name)
        print(
            f"{name}: d = {spec.dim}, workspace {spec.workspace_dim}-D, edge step {spec.edge_step_size}, "
            f"family {spec.default_family}"
        )
        for j, lo, hi, v in zip(spec.joint_names, spec.lower, spec.upper, spec.velocity_limits):
            print(f"  {j:<14} [{lo:+9.4f}, {hi:+9.4f}]  |v| <= {v:g}")
    return 0


def _check_robot_args(p: argparse.ArgumentParser) -> None:
    add_robot_arguments(p, default="none: give --robot or --robot-model")
    p.add_argument("--seed", type=int, default=0, help="seeds the boxes, the query and the planners")
    p.add_argument(
        "--time-limit", type=positive_float, default=10.0, help="planning budget of each planner (s)"
    )
    p.add_argument("--html", help="write the simulated motion's Meshcat replay here")


@command(
    "check-robot",
    "load a robot, build its sphere model, plan among a few boxes, simulate, and report",
    _check_robot_args,
)
def _check_robot(args: argparse.Namespace) -> int:
    from mnp_drake.robot import get_robot
    from mnp_drake.robot_check import check_robot

    reference = robot_from_arguments(args)
    if reference is None:
        raise ValueError("--robot, --robot-model: give one of them")
    if not (np.isfinite(args.time_limit) and args.time_limit > 0):
        raise ValueError(f"--time-limit: expected seconds > 0, got {args.time_limit}")
    spec = get_robot(reference)
    report = check_robot(spec, seed=args.seed, time_limit=args.time_limit, html=args.html)
    print(
        f"{spec.name}: {spec.dim} joints ({', '.join(spec.joint_names)}), {report.meshes} collision meshes, "
        f"{report.spheres} leaf spheres, {report.boxes} boxes"
    )
    for label, t in (
        ("RRT-Connect", report.rrtconnect_time),
        ("network-free planner", report.uninformed_time),
    ):
        print(f"  {label}: {'failed' if t is None else f'solved in {1e3 * t:,.0f} ms'}")
    if report.duration is not None:
        print(
            f"  trajectory {report.duration:.2f} s; simulated: tracking error {report.tracking_error:.2g}, "
            f"torque {report.torque_ratio:.2f} of the limit, "
            f"{'collision-free' if report.collision_free else 'IN COLLISION'}"
        )
    if args.html:
        print(f"  replay: {args.html}")
    return 0 if report.planned and report.collision_free else 1


def _scene_args(p: argparse.ArgumentParser) -> None:
    add_collision_argument(p)
    p.add_argument(
        "--family",
        required=True,
        help="scene family: a built-in one (simple2d, complex3d, panda_cubes, panda_shelves, "
        "panda_mbm) or a family file (.yaml)",
    )
    p.add_argument("--index", type=int, required=True, help="environment index in the family")
    add_robot_arguments(p)
    p.add_argument(
        "--queries",
        type=int,
        default=3,
        help="number of the family's non-trivial queries to draw (grasp goals for panda_mbm)",
    )
    p.add_argument("--seed", type=int, default=0, help="seed for the cloud and the queries")
    p.add_argument("--points", type=int, help="point-cloud size (default: the paper's for the robot)")
    p.add_argument("--png", help="write a matplotlib PNG (planar robots)")
    p.add_argument("--html", help="write a Meshcat HTML view")
    p.add_argument("--problems", help="also export the scene and its queries as a problem file (JSON)")


@command("scene", "draw a scene with its point cloud and sampled queries", _scene_args)
def _scene(args: argparse.Namespace) -> int:
    from mnp_drake.collision import make_world
    from mnp_drake.pointcloud import sample_surface_points
    from mnp_drake.problems import ProblemSet, SceneProblem, save_problems
    from mnp_drake.queries import family_queries
    from mnp_drake.robot import get_robot
    from mnp_drake.scenes import get_family

    family = get_family(family_argument(args.family))
    robot = get_robot(robot_from_arguments(args) or family.default_robot())
    family.check_robot(robot)
    if args.png and robot.workspace_dim != 2:
        raise ValueError(f"--png: draws planar robots; {robot.name} is {robot.workspace_dim}-D (use --html)")
    scene = family.make(args.index)
    world = make_world(robot, scene, collision=args.collision)
    rng = np.random.default_rng(args.seed)
    cloud = sample_surface_points(world, args.points, seed=rng)
    queries = family_queries(world, args.queries, rng)
    print(
        f"{scene.name} ({family.split(args.index)}): {len(scene.obstacles)} obstacles, {len(cloud)} cloud "
        f"points, robot {robot.name}"
    )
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
        save_problems(
            ProblemSet(robot.reference, (SceneProblem(scene.name, scene, tuple(queries), None),)),
            args.problems,
        )
        print(f"wrote {args.problems}")
    return 0


def _floats(text: str) -> list[float]:
    try:
        return [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected numbers separated by commas or spaces, got {text!r}"
        ) from None


def _plan_args(p: argparse.ArgumentParser) -> None:
    add_robot_arguments(p)
    p.add_argument(
        "--family", help="scene family to take the environment from: a built-in name or a family file (.yaml)"
    )
    p.add_argument("--index", type=int, default=0, help="environment index in the family")
    p.add_argument("--problems", help="a problem file (JSON) instead of a family")
    p.add_argument("--problem", type=int, default=0, help="problem number in the problem file")
    p.add_argument("--query", type=int, default=0, help="query number within the problem")
    p.add_argument("--start", type=_floats, help="start configuration (comma-separated)")
    p.add_argument("--goal", type=_floats, help="goal configuration (comma-separated)")
    p.add_argument("--seed", type=int, default=0, help="seed for the sampled query and the planner")
    from mnp_drake.planners import PLANNERS

    p.add_argument(
        "--planner",
        default="mnp",
        choices=list(PLANNERS),
        metavar="PLANNER",
        help="one of: "
        + "; ".join(f"{r.name} ({r.description})" for r in PLANNERS.values()).replace("%", "%%"),
    )
    p.add_argument(
        "--model",
        help="learned planners: a shipped model name (see robots/models.yaml) or a .pt checkpoint; "
        "default: the robot's shipped model",
    )
    p.add_argument("--time-limit", type=positive_float, default=2.0, help="planning time limit (s)")
    p.add_argument(
        "--edge-check",
        choices=["fixed_step", "certified"],
        default="fixed_step",
        help="how edges are checked",
    )
    add_collision_argument(p)
    p.add_argument("--json", help="write the plan file (input of `mnp-drake simulate`)")
    p.add_argument("--html", help="write a Meshcat HTML view of the scene and the path")
    p.add_argument("--png", help="write a PNG of the scene and the path (planar robots)")


def load_query_problem(args: argparse.Namespace):
    """The (world, SceneProblem) that --family/--index, --problems/--problem/--query and --start/--goal
    describe."""
    from mnp_drake.collision import make_world
    from mnp_drake.problems import Query, SceneProblem, load_problems
    from mnp_drake.queries import family_queries
    from mnp_drake.robot import get_robot
    from mnp_drake.scenes import get_family

    robot_ref = robot_from_arguments(args)
    if args.problems:
        if robot_ref is not None or args.family:
            raise ValueError(
                "--robot, --robot-model, --family: a problem file names its own robot and scenes; leave them "
                "out with --problems"
            )
        ps = load_problems(args.problems)
        if not 0 <= args.problem < len(ps.problems):
            raise ValueError(
                f"--problem: the file has problems 0..{len(ps.problems) - 1}, got {args.problem}"
            )
        robot, problem = ps.robot_spec(), ps.problems[args.problem]
        if args.start is None and not 0 <= args.query < len(problem.queries):
            raise ValueError(
                f"--query: problem {problem.name} has queries 0..{len(problem.queries) - 1}, got {args.query}"
            )
        scene, name = problem.scene, problem.name
        query = problem.queries[args.query] if args.start is None else None
        cloud = problem.point_cloud
    else:
        if not args.family:
            raise ValueError("--family or --problems: one of them names the scene")
        family = get_family(family_argument(args.family))
        robot = get_robot(robot_ref or family.default_robot())
        family.check_robot(robot)
        scene = family.make(args.index)
        name, query, cloud = scene.name, None, None
    world = make_world(robot, scene, edge_check=args.edge_check, collision=args.collision)
    if args.start is not None or args.goal is not None:
        if args.start is None or args.goal is None:
            raise ValueError("--start and --goal: give both")
        query = Query(
            world.robot.validate_configuration(args.start, "--start"),
            world.robot.validate_configuration(args.goal, "--goal"),
        )
    if query is None:
        query = family_queries(world, args.query + 1, args.seed)[args.query]
    return world, SceneProblem(name, scene, (query,), cloud)


@command("plan", "plan one query with a planner and print status, times and length", _plan_args)
def _plan(args: argparse.Namespace) -> int:
    from mnp_drake.planfile import PlanRecord, save_plan
    from mnp_drake.planners import make_planner, planner_record

    record = planner_record(args.planner)
    if args.model is not None and not record.learned:
        raise ValueError(f"--model: {args.planner} is an OMPL planner and takes no model")
    world, problem = load_query_problem(args)
    if args.png and world.robot.workspace_dim != 2:
        raise ValueError(
            f"--png: draws planar robots; {world.robot.name} is {world.robot.workspace_dim}-D (use --html)"
        )
    planner = make_planner(args.planner, world, seed=args.seed, time_limit=args.time_limit, model=args.model)
    q = problem.queries[0]
    result = planner.plan(q.start, q.goal, point_cloud=problem.point_cloud)
    stats = result.stats
    print(
        f"{problem.name} {world.robot.name} {result.planner}: {result.status.value}"
        + (f" ({result.message})" if result.message else "")
    )
    print(
        f"  planning time {result.planning_time:.3f} s, first solution {_fmt(stats.time_to_first_solution)} s"
    )
    if result:
        print(
            f"  length {result.length:.3f}, {len(result.path)} waypoints, {stats.edge_checks} edge and "
            f"{stats.config_checks} configuration checks"
        )
        print(
            f"  trajectory {result.trajectory.end_time():.2f} s (corners blended and re-checked, timed under "
            "the robot's limits)"
        )
        if stats.network_calls:
            print(
                f"  {stats.network_calls} network calls ({1e3 * stats.network_time:.1f} ms), collision "
                f"checking {1e3 * stats.collision_time:.1f} ms, {stats.replanned_segments} replanned "
                "segments "
                f"({1e3 * stats.replan_time:.1f} ms)"
            )
    if args.json:
        save_plan(PlanRecord.from_result(world.robot, problem, result), args.json)
        print(f"wrote {args.json}")
    paths = [result.path] if result else []
    if args.html:
        from mnp_drake.visualization import write_scene_html

        write_scene_html(
            world, args.html, point_cloud=problem.point_cloud, queries=problem.queries, paths=paths
        )
        print(f"wrote {args.html}")
    if args.png:
        from mnp_drake.visualization import plot_scene_2d

        plot_scene_2d(
            world, args.png, queries=problem.queries, paths=paths, title=f"{problem.name}: {result.planner}"
        )
        print(f"wrote {args.png}")
    return 0 if result else 1


def _fmt(value: float | None) -> str:
    return "-" if value is None else f"{value:.3f}"


def _simulate_args(p: argparse.ArgumentParser) -> None:
    add_collision_argument(p)
    p.add_argument("plan", help="a plan file written by `mnp-drake plan --json`")
    p.add_argument("--html", help="write the Meshcat HTML replay")
    p.add_argument("--velocity-scale", type=float, default=1.0, help="fraction of the velocity limits")
    p.add_argument(
        "--acceleration-scale", type=float, default=1.0, help="fraction of the acceleration limits"
    )
    p.add_argument(
        "--timing",
        choices=["smooth", "stop"],
        default="smooth",
        help="smooth: corners blended (collision-checked) and timed by TOPP-RA (default); stop: at rest at "
        "every waypoint",
    )
    p.add_argument(
        "--deviation",
        type=float,
        default=0.1,
        help="with --timing smooth: how far a blend may cut a corner (configuration units)",
    )


@command(
    "simulate",
    "simulate the robot tracking a plan, headless, and report tracking, torques and collisions",
    _simulate_args,
)
def _simulate(args: argparse.Namespace) -> int:
    from mnp_drake.collision import make_world
    from mnp_drake.planfile import load_plan
    from mnp_drake.simulation import simulate
    from mnp_drake.trajectory import SmoothOptions, TrajectoryOptions, smooth_trajectory, timed_trajectory

    record = load_plan(args.plan)
    if record.path is None:
        raise ValueError(f"{args.plan}: path: the plan has no path (status {record.status.value})")
    world = make_world(record.robot_spec(), record.problem.scene, collision=args.collision)
    if args.timing == "smooth":
        trajectory, timing = smooth_trajectory(
            record.path,
            world.robot,
            world,
            SmoothOptions(
                deviation=args.deviation,
                velocity_scale=args.velocity_scale,
                acceleration_scale=args.acceleration_scale,
            ),
        )
        timing_text = (
            f"smooth, {timing.corners} corners ({timing.shrunk} blends shrunk, {timing.stopped} stops), "
            "largest "
            f"limit ratio {max(timing.velocity_ratio, timing.acceleration_ratio):.3f}, "
            f"computed in {1e3 * timing.compute_time:.0f} ms"
        )
    else:
        trajectory = timed_trajectory(
            record.path, world.robot, TrajectoryOptions(args.velocity_scale, args.acceleration_scale)
        )
        timing_text = "stopping at every waypoint"
    report = simulate(
        world, trajectory, html=args.html, path=record.path, point_cloud=record.problem.point_cloud
    )
    print(
        f"{record.problem.name} {world.robot.name} ({record.planner}): trajectory "
        f"{trajectory.end_time():.2f} "
        "s "
        f"({timing_text}), simulated in {report.wall_time:.2f} s"
    )
    print(f"  max tracking error {report.max_tracking_error:.2e}, final error {report.final_error:.2e}")
    print(
        f"  max torque {100 * report.max_torque_ratio:.1f}% of the limit "
        f"({np.round(report.max_torques, 2).tolist()})"
    )
    print(
        f"  collision-free: {report.collision_free}"
        + ("" if report.collision_free else f" (first collision at t = {report.colliding_times[0]:.3f} s)")
    )
    if args.html:
        print(f"wrote {args.html}")
    return 0 if report.collision_free else 1


def _demo_args(p: argparse.ArgumentParser) -> None:
    add_collision_argument(p)
    p.add_argument(
        "--model", default="panda_cubes", help="shipped Panda model (panda_cubes, panda_mbm or panda_shelves)"
    )
    p.add_argument(
        "--index", type=int, default=15, help="environment of the model's family (default: an unseen one)"
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the sampled query and the planners")
    p.add_argument(
        "--time-limit", type=positive_float, default=5.0, help="planning budget of each planner (s)"
    )
    p.add_argument("--html", default="mnp_demo.html", help="where to write the Meshcat replay")


@command(
    "demo",
    "plan a Panda query with the pretrained MNP, time it, simulate it headless, compare with BIT*",
    _demo_args,
)
def _demo(args: argparse.Namespace) -> int:
    from mnp_drake.collision import make_world
    from mnp_drake.learned_planners import MnpPlanner, pretrained_options
    from mnp_drake.models import pretrained_models
    from mnp_drake.ompl_planners import BITStar, OmplOptions
    from mnp_drake.planning import PlanningProblem
    from mnp_drake.pointcloud import sample_surface_points
    from mnp_drake.queries import family_queries
    from mnp_drake.scenes import get_family
    from mnp_drake.simulation import simulate

    models = pretrained_models()
    if args.model not in models or models[args.model]["robot"] != "panda":
        raise ValueError(
            "--model: expected a shipped Panda model, one of "
            f"{[m for m, e in models.items() if e['robot'] == 'panda']}"
        )
    from tqdm import tqdm

    steps = tqdm(
        total=5,
        desc="building the scene",
        bar_format="{desc:<24} {n_fmt}/{total_fmt} [{elapsed}]",
        leave=False,
    )
    lines: list[str] = []
    say = lines.append  # the results are printed once the progress line is gone
    family = get_family(models[args.model]["family"])
    scene = family.make(args.index)
    world = make_world("panda", scene, collision=args.collision)
    cloud = sample_surface_points(world, seed=args.seed)
    query = family_queries(world, 1, args.seed)[0]
    problem = PlanningProblem(world, query.start, query.goal, cloud)
    steps.update()
    steps.set_description_str("loading the model")
    mnp = MnpPlanner.from_pretrained(
        args.model, world, pretrained_options(args.model, time_limit=args.time_limit, seed=args.seed)
    )
    mnp.encode(cloud)  # the first encoding builds torch's kernels; time the planner as it runs in a loop
    steps.update()
    steps.set_description_str("planning with MNP")
    result = mnp.plan(problem)
    steps.update()
    steps.set_description_str("planning with BIT*")
    say(f"scene {scene.name} ({family.split(args.index)}), {len(cloud)} cloud points")
    say(f"start {np.round(query.start, 3).tolist()}")
    say(f"goal  {np.round(query.goal, 3).tolist()}")
    say(
        f"{result.planner}: {result.status.value}, {1e3 * result.planning_time:.1f} ms, length "
        f"{result.length:.3f} rad, "
        f"{result.stats.network_calls} network calls, {result.stats.replanned_segments} replanned segments"
    )
    bit = BITStar(
        OmplOptions(
            time_limit=args.time_limit, seed=args.seed, cost_threshold=1.1 * result.length if result else None
        )
    ).plan(problem)
    steps.update()
    steps.set_description_str("simulating")
    say(
        f"BIT* (stops within 110% of MNP's length): {bit.status.value}, {1e3 * bit.planning_time:.1f} ms, "
        f"length {bit.length:.3f} rad, "
        f"first solution after {1e3 * (bit.stats.time_to_first_solution or float('nan')):.1f} ms"
    )
    if not result:
        steps.close()
        print("\n".join(lines))
        return 1
    trajectory = result.trajectory
    report = simulate(world, trajectory, html=args.html, path=result.path, point_cloud=cloud)
    steps.update()
    steps.close()
    say(
        f"trajectory {trajectory.end_time():.2f} s; simulated: max tracking error "
        f"{report.max_tracking_error:.1e} rad, "
        f"max torque {100 * report.max_torque_ratio:.0f}% of the limit, collision-free "
        f"{report.collision_free}"
    )
    say(f"wrote {args.html}")
    print("\n".join(lines))
    return 0 if report.collision_free else 1


def _benchmark_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--robots",
        nargs="+",
        help="shipped robots (each on its default family, or on --family); default: "
        "point2d rigid2d link2 link3 point3d, or none with --robot-model",
    )
    group = p.add_argument_group("your own robot")
    group.add_argument(
        "--robot-model",
        metavar="PATH",
        help="benchmark your robot (a URDF/SDF file or robot YAML) on --family",
    )
    group.add_argument(
        "--srdf",
        metavar="PATH",
        help="with --robot-model: an SRDF whose disable_collisions pairs are never checked",
    )
    group.add_argument("--base-frame", metavar="NAME", help="with --robot-model: a frame welded to the world")
    add_description_arguments(group)
    p.add_argument(
        "--family",
        help="the scene family of every robot (built-in name or family file); default: each robot's own",
    )
    from mnp_drake.benchmark import BenchmarkConfig
    from mnp_drake.planners import PLANNERS

    p.add_argument(
        "--planners",
        nargs="+",
        default=list(BenchmarkConfig.planners),
        choices=list(PLANNERS),
        metavar="PLANNER",
        help="registry names ("
        + ", ".join(PLANNERS)
        + "); uninformed, uninformed_origin and uninformed_rrtconnect are the network-free "
        "ablation of each MNP model",
    )
    p.add_argument(
        "--edge-check",
        choices=["fixed_step", "certified"],
        default="fixed_step",
        help="how every planner checks edges",
    )
    add_collision_argument(p)
    p.add_argument(
        "--splits",
        nargs="+",
        default=["seen", "unseen"],
        choices=["seen", "unseen"],
        help="which environments of each family",
    )
    p.add_argument("--envs", type=positive_int, default=10, help="environments per split")
    p.add_argument("--queries", type=positive_int, default=10, help="queries per environment")
    p.add_argument(
        "--learned-time-limit",
        type=positive_float,
        default=1.0,
        help="budget of a learned planner per query (s)",
    )
    p.add_argument(
        "--baseline-time-limit",
        type=positive_float,
        default=10.0,
        help="budget of an OMPL planner per query (s)",
    )
    p.add_argument(
        "--model",
        action="append",
        default=[],
        metavar="ROBOT=MODEL",
        help="use MODEL (shipped name or .pt) for ROBOT; a robot not named plans with the model shipped for "
        "its --family, else its own",
    )
    p.add_argument("--problems", help="a problem file (JSON) to plan instead of the families")
    p.add_argument("--seed", type=int, default=0, help="seeds the queries, clouds and planners")
    p.add_argument("--workers", type=positive_int, default=2, help="parallel processes")
    p.add_argument("--out", required=True, help="results folder (an existing one is resumed)")


@command(
    "benchmark",
    "run planners x robots x environments x queries and write records, tables and plots",
    _benchmark_args,
)
def _benchmark(args: argparse.Namespace) -> int:
    from mnp_drake.benchmark import BenchmarkConfig, run_benchmark
    from mnp_drake.reports import write_report

    robots = list(
        args.robots or ([] if args.robot_model else ["point2d", "rigid2d", "link2", "link3", "point3d"])
    )
    if args.robot_model:
        robots.append(robot_from_arguments(argparse.Namespace(**{**vars(args), "robot": None})))
    elif args.srdf or args.base_frame:
        raise ValueError("--srdf, --base-frame: they go with --robot-model")
    if args.problems and (args.robots or args.robot_model or args.family):
        raise ValueError(
            "--robots, --robot-model, --family: a problem file names its own robot and scenes; leave them "
            "out "
            "with --problems"
        )
    models = []
    for item in args.model:
        robot, sep, model = item.partition("=")
        if not sep:
            raise ValueError(f"--model: expected ROBOT=MODEL, got {item!r}")
        models.append((robot, model))
    config = BenchmarkConfig(
        robots=tuple(robots),
        family=family_argument(args.family),
        planners=tuple(args.planners),
        splits=tuple(args.splits),
        envs_per_split=args.envs,
        queries_per_env=args.queries,
        learned_time_limit=args.learned_time_limit,
        baseline_time_limit=args.baseline_time_limit,
        models=tuple(models),
        problems=args.problems,
        seed=args.seed,
        workers=args.workers,
        edge_check=args.edge_check,
        collision=args.collision,
    )
    run_benchmark(config, args.out)
    tables = write_report(args.out)
    print(tables.read_text())
    return 0


def _import_mbm_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "sets", nargs="+", help="MotionBenchMaker Panda set folders (sceneNNNN.yaml + requestNNNN.yaml)"
    )
    p.add_argument("--out", required=True, help="problem file (JSON) to write")
    p.add_argument("--limit", type=int, help="the first LIMIT problems of each set")


@command(
    "import-mbm",
    "convert MotionBenchMaker Panda sets into one problem file for `mnp-drake benchmark --problems`",
    _import_mbm_args,
)
def _import_mbm(args: argparse.Namespace) -> int:
    from mnp_drake.problems import ProblemSet, load_motionbenchmaker, save_problems

    sets = [load_motionbenchmaker(folder, limit=args.limit) for folder in args.sets]
    openings = {s.welded_joints for s in sets}
    if len(openings) > 1:
        raise ValueError(
            f"sets: their finger openings differ ({[dict(o) for o in openings]}); import them into separate "
            "files"
        )
    save_problems(
        ProblemSet("panda", tuple(p for s in sets for p in s.problems), sets[0].welded_joints), args.out
    )
    print(f"wrote {args.out}: {sum(len(s.problems) for s in sets)} problems from {len(sets)} sets")
    return 0


def _multimodality_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--model", default="point2d", help="shipped point2d model name or MNP checkpoint (.pt)")
    p.add_argument(
        "--mpnet-model",
        help="MPNet checkpoint (.pt); default: the shipped model's MPNet (needed for a --model checkpoint)",
    )
    p.add_argument(
        "--png", default="multimodality.png", help="where to write the scatter of next-configuration samples"
    )
    p.add_argument(
        "--envs",
        type=int,
        default=100,
        help="unseen simple2d environments for the collision rates and the blocked states (default 100: on "
        "10, the ratio of two rates near 10 %% moves by about 0.1 from one set of states to another)",
    )
    p.add_argument("--states", type=int, default=50, help="states per environment")
    p.add_argument(
        "--blocked-states",
        type=int,
        default=1000,
        help="blocked states for the count of MNP's modes round the block (default 1000: a share near half "
        "counted on 200 has a standard error of 3.5 points, on 1000 of 1.6)",
    )
    p.add_argument(
        "--sigma-scale",
        type=float,
        default=1.0,
        help="MNP's sampling spread (1: the mixture as trained; the shipped planners use models.yaml's)",
    )
    p.add_argument("--seed", type=int, default=0, help="seeds the states and the samplers")


@command(
    "multimodality",
    "the paper's multimodality study: MNP vs MPNet next-configuration samples and collision rates",
    _multimodality_args,
)
def _multimodality(args: argparse.Namespace) -> int:
    from mnp_drake.learned_planners import MnpPlanner, MPNetPlanner, NeuralPlannerOptions, Replanner
    from mnp_drake.models import shipped_model_name
    from mnp_drake.multimodality import (
        blocked_state_modes,
        multimodality_figure,
        next_configuration_collision_rates,
        study_worlds,
    )
    from mnp_drake.scenes import get_family

    if args.mpnet_model is None and shipped_model_name(args.model) is None:
        raise ValueError(
            f"--mpnet-model: {args.model!r} is a checkpoint, not a shipped model with an MPNet beside it; "
            "pass the MPNet checkpoint trained on the same expert paths"
        )
    mnp = MnpPlanner.from_pretrained(
        args.model, None, NeuralPlannerOptions.from_fields(seed=args.seed, sigma_scale=args.sigma_scale)
    )
    mpnet = MPNetPlanner.from_pretrained(
        args.mpnet_model or args.model,
        None,
        NeuralPlannerOptions.from_fields(seed=args.seed, replanner=Replanner.NEURAL),
    )
    if mnp.robot.name != "point2d":
        raise ValueError(
            f"--model: the study is on the 2-D point; {args.model!r} is a {mnp.robot.name} model"
        )
    digests = [mnp.checkpoint.dataset_digest, mpnet.checkpoint.dataset_digest]
    if digests[0] != digests[1]:
        print(
            f"note: MNP and MPNet were trained on different datasets (digests {str(digests[0])[:12]} and "
            f"{str(digests[1])[:12]}); "
            "the paper compares the two trained on the same expert paths"
        )
    figure = multimodality_figure(mnp, mpnet, args.png)
    envs = list(get_family("simple2d").indices("unseen"))[: args.envs]
    worlds, clouds = study_worlds("point2d", envs, args.seed)
    rates = next_configuration_collision_rates(mnp, mpnet, envs, worlds, clouds, args.states, args.seed)
    heavy, two_sided = blocked_state_modes(mnp, worlds, clouds, args.blocked_states, args.seed)
    for label, share in figure.colliding.items():
        print(f"{label}: {100 * share:.1f}% of next configurations collide in front of the block")
    heavy_there = figure.mnp_weights > 0.1
    print(
        f"there, c_t at ({figure.start[0]:.1f}, {figure.start[1]:.1f}) m, the goal at ({figure.goal[0]:.1f}, "
        f"{figure.goal[1]:.1f}) m: MNP's mixture "
        + ", ".join(
            f"weight {w:.2f} at ({m[0]:.1f}, {m[1]:.1f})"
            for w, m in zip(figure.mnp_weights[heavy_there], figure.mnp_means[heavy_there])
        )
        + f" and {int((~heavy_there).sum())} lighter; MPNet's mean (dropout off) at "
        f"({figure.mpnet_mean[0]:.1f}, {figure.mpnet_mean[1]:.1f})"
    )
    n = int(rates.states.sum())
    print(
        f"MNP: next-configuration collision rate {100 * rates.mnp:.1f}% over {len(envs)} unseen environments "
        f"x {args.states} states"
    )
    print(f"MPNet: next-configuration collision rate {100 * rates.mpnet:.1f}% over the same {n} states")
    mnp_in, mpnet_in = 100 * rates.configuration_hits.sum(axis=0) / n
    print(
        f"counting the next configuration itself, not its edge: MNP {mnp_in:.1f}%, MPNet {mpnet_in:.1f}% "
        f"({rates.configuration_ratio:.2f})"
    )
    print(
        f"MNP: {100 * rates.colliding_modes:.1f}% of its mixture's weight on modes whose edge from c_t "
        "collides"
    )
    if rates.screened is not None:
        print(
            f"MNP's planner, its first try (the first of {mnp.options.steps.max_samples} samples in the "
            "order "
            "of its configuration-space "
            f"screen): collision rate {100 * rates.screened:.1f}%, "
            f"{rates.screened / (rates.mpnet or np.nan):.2f} of MPNet's"
        )
    lo, hi = rates.ratio_interval()
    print(
        f"MNP / MPNet: {rates.ratio:.3f} (95% interval over environments {lo:.3f}-{hi:.3f}; the paper: 0.48, "
        "the target: at most 0.6)"
    )
    print(
        f"MNP in {args.blocked_states} blocked states: {heavy:.2f} components with weight > 0.1; in "
        f"{100 * two_sided:.1f}% of them "
        f"two of weight >= 0.1 on different sides of the block (the target: at least half)"
    )
    print(f"wrote {args.png}")
    return 0


def _load_plugins() -> None:
    """Import the modules that register more subcommands (entry-point group ``mnp_drake.commands``), such as
    the training commands, which the inference package does not import itself."""
    from importlib.metadata import entry_points

    for ep in entry_points(group="mnp_drake.commands"):
        ep.load()


class _DefaultsHelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Shows each option's default, except where there is none to show (None or off)."""

    def _get_help_string(self, action: argparse.Action) -> str:
        if action.default is None or action.default is False or action.default is argparse.SUPPRESS:
            return action.help or ""
        return super()._get_help_string(action)


def build_parser() -> argparse.ArgumentParser:
    _load_plugins()
    from mnp_drake import __version__

    parser = argparse.ArgumentParser(
        prog="mnp-drake",
        description="The Multimodal Neural Planner for Drake: plan, simulate, "
        "benchmark against OMPL, and make data and models for your robots and scenes.",
    )
    parser.add_argument("-v", "--verbose", action="store_true", help="log at INFO level")
    parser.add_argument("--version", action="version", version=f"mnp-drake {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    for name, (add_arguments, fn, help_text) in _COMMANDS.items():
        p = sub.add_parser(
            name, help=help_text, description=help_text, formatter_class=_DefaultsHelpFormatter
        )
        add_arguments(p)
        p.set_defaults(func=fn)
    return parser


_CONFIGURATION_OPTIONS = ("--start", "--goal")


def _join_negative_configurations(argv: list[str]) -> list[str]:
    """``--start -0.9,0.2`` as ``--start=-0.9,0.2``: argparse would take the negative list for an option."""
    out: list[str] = []
    i = 0
    while i < len(argv):
        if (
            argv[i] in _CONFIGURATION_OPTIONS
            and i + 1 < len(argv)
            and re.fullmatch(r"-[\d.][\d.,eE+-]*", argv[i + 1])
        ):
            out.append(f"{argv[i]}={argv[i + 1]}")
            i += 2
            continue
        out.append(argv[i])
        i += 1
    return out


def main(argv: list[str] | None = None) -> int:
    import signal

    signal.signal(
        signal.SIGINT, signal.default_int_handler
    )  # Ctrl-C stops a command even where SIGINT came ignored
    args = build_parser().parse_args(
        _join_negative_configurations(list(sys.argv[1:] if argv is None else argv))
    )
    logging.basicConfig(
        level=logging.INFO if args.verbose else logging.WARNING, format="%(levelname)s %(name)s: %(message)s"
    )
    import pydrake  # noqa: F401  (pydrake sets the "drake" logger's level on import; override it after)

    logging.getLogger("drake").setLevel(logging.INFO if args.verbose else logging.WARNING)
    try:
        return int(args.func(args))
    except BrokenPipeError:  # the reader stopped reading (`| head`): not an error of ours
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except (ValueError, OSError) as exc:  # misuse and missing or unreadable files: one line, no traceback
        print(f"mnp-drake {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except BrokenProcessPool:
        print(
            f"mnp-drake {args.command}: error: a worker process died (its message is above); what was "
            "finished is kept, "
            "and the same command resumes",
            file=sys.stderr,
        )
        return 1
    except KeyboardInterrupt:
        print(
            f"mnp-drake {args.command}: interrupted; what was finished is kept, and the same command resumes",
            file=sys.stderr,
        )
        sys.stdout.flush()
        sys.stderr.flush()
        # every write is atomic, so nothing is lost by leaving now; a normal exit could wait on worker
        # processes that were being started when the interrupt came
        os._exit(130)


if __name__ == "__main__":
    # Run the imported module's main, so that plugins register into the same command table.
    from mnp_drake.cli import main as _main

    sys.exit(_main())
