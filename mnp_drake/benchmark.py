"""The benchmark: planners × robots × seen/unseen environments × queries, under the paper's rules.

Rules: every query is planned by MNP(RRT) first when it is in the run; IRRT* and BIT* then stop once their
path is within ``threshold_factor`` (110 %) of MNP(RRT)'s length on the same query (or run to their time limit
when MNP(RRT) failed). Records go to ``records.jsonl`` (one JSON object per planner run, appended as each
environment finishes, so an interrupted run resumes where it stopped). :mod:`mnp_drake.reports` makes the
tables, plots and OMPL logs of a benchmark folder.
"""

from __future__ import annotations

import json
import logging
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from tqdm import tqdm

from mnp_drake.collision import make_world
from mnp_drake.files import atomic_write_text
from mnp_drake.models import check_model_robot, family_model
from mnp_drake.ompl_planners import seed_ompl
from mnp_drake.planners import PLANNERS, make_planner, planner_record
from mnp_drake.planning import PlanningProblem
from mnp_drake.pointcloud import sample_surface_points
from mnp_drake.problems import load_problems
from mnp_drake.processes import run_in_processes
from mnp_drake.queries import family_queries
from mnp_drake.robot import get_robot
from mnp_drake.scenes import get_family
from mnp_drake.serialization import from_dict, same_config, to_dict

if TYPE_CHECKING:
    from mnp_drake.collision import CollisionWorld
    from mnp_drake.queries import Query
    from mnp_drake.robot import RobotSpec

logger = logging.getLogger(__name__)

INVALID_QUERY = ("start_in_collision", "goal_in_collision")
"""Statuses of queries that cannot be planned at all (counted apart in the tables)."""
RUN_ONLY_FIELDS = ("workers",)
"""BenchmarkConfig fields that change how a benchmark runs, not what it measures: it may resume with
others."""


@dataclass(frozen=True)
class BenchmarkConfig:
    """A benchmark run.

    Attributes:
        robots: robot references (shipped names, or a user's model; each on its default family, or on
            ``family``, unless ``problems`` is given).
        planners: planner names (see mnp_drake.planners).
        splits: ``seen`` and/or ``unseen`` environments of the family.
        envs_per_split: environments per split (the first of each split's index range).
        queries_per_env: non-trivial queries per environment (the paper: 10).
        learned_time_limit: budget of a learned planner per query (s).
        baseline_time_limit: budget of an OMPL planner per query (s).
        threshold_factor: IRRT* and BIT* stop within this factor of MNP(RRT)'s length.
        models: (robot name, model) pairs: a shipped model name or checkpoint path for robots whose model is
            not the default, the model shipped for the robot in ``family`` where there is one, else the
            robot's (a user's robot has none: its learned planners need one).
        family: the scene family of every robot (a built-in name or a family file); None: each robot's
            default.
        problems: a problem file (JSON, see mnp_drake.problems) to plan instead of the families: its robot
            replaces ``robots``, each of its problems is one "environment", reported under the split
            :func:`problem_group` gives its name.
        seed: seeds queries and planners.
        workers: parallel processes (one environment at a time each).
        edge_check: how every planner's edges are checked (``fixed_step`` or ``certified``, see
            mnp_drake.collision.EdgeCheck).
        collision: which check answers every planner's queries (``spheres`` or ``drake``, see
            mnp_drake.collision.Collision).
    """

    robots: tuple[str, ...]
    planners: tuple[str, ...] = (
        "mnp_origin",
        "mnp",
        "uninformed_origin",
        "uninformed",
        "mpnet_nr",
        "mpnet_hr",
        "informed_rrtstar",
        "bitstar",
    )
    splits: tuple[str, ...] = ("seen", "unseen")
    envs_per_split: int = 10
    queries_per_env: int = 10
    learned_time_limit: float = 1.0
    baseline_time_limit: float = 10.0
    threshold_factor: float = 1.1
    models: tuple[tuple[str, str], ...] = ()
    family: str | None = None
    problems: str | None = None
    seed: int = 0
    workers: int = 2
    edge_check: str = "fixed_step"
    collision: str = "spheres"

    def __post_init__(self) -> None:
        for name in self.planners:
            planner_record(name)
        if self.problems is not None and self.family is not None:
            raise ValueError("family: a problem file names its own scenes; give problems or family, not both")
        if self.problems is None:
            names = {get_robot(r).name for r in self.robots}
            for robot, _ in self.models:
                if robot not in names:
                    raise ValueError(
                        f"models: {robot!r} is not one of the robots benchmarked ({', '.join(sorted(names))})"
                    )
        if self.edge_check not in ("fixed_step", "certified"):
            raise ValueError(f"edge_check: expected 'fixed_step' or 'certified', got {self.edge_check!r}")
        if self.collision not in ("spheres", "drake"):
            raise ValueError(f"collision: expected 'spheres' or 'drake', got {self.collision!r}")


def _record(robot: str, split: str, env: int, query: int, planner: str, result) -> dict:
    s = result.stats
    return {
        "robot": robot,
        "split": split,
        "env": env,
        "query": query,
        "planner": planner,
        "label": PLANNERS[planner].label if planner in PLANNERS else planner,
        "status": result.status.value,
        "solved": bool(result),
        "time": result.planning_time,
        "length": result.length if result else None,
        "waypoints": None if result.path is None else len(result.path),
        "network_calls": s.network_calls,
        "network_time": s.network_time,
        "encoder_time": s.encoder_time,
        "collision_checks": s.collision_checks,
        "edge_checks": s.edge_checks,
        "config_checks": s.config_checks,
        "shortcut_edge_checks": s.shortcut_edge_checks,
        "configurations": s.configurations,
        "drake_configurations": s.drake_configurations,
        "collision_time": s.collision_time,
        "replanned_segments": s.replanned_segments,
        "replan_time": s.replan_time,
        "time_to_first_solution": s.time_to_first_solution,
        "time_to_threshold": s.time_to_threshold,
    }


def seed_environment(seed: int, env: int) -> None:
    """Seed OMPL's process-wide generator for environment ``env`` of a run seeded ``seed``, as the benchmark
    does (:func:`~mnp_drake.ompl_planners.seed_ompl`: only a process's first seed takes)."""

    seed_ompl(int(np.random.SeedSequence([seed, env]).generate_state(1)[0]))


def family_environment(
    robot: RobotSpec,
    family: str,
    env: int,
    queries_per_env: int,
    *,
    seed: int = 0,
    edge_check: str = "fixed_step",
    collision: str = "spheres",
) -> tuple[CollisionWorld, np.ndarray, list[Query]]:
    """The world, point cloud and queries the benchmark plans in for environment ``env`` of scene ``family``,
    with OMPL seeded for it (:func:`seed_environment`)."""

    seed_environment(seed, env)
    world = make_world(robot, get_family(family).make(env), edge_check=edge_check, collision=collision)
    cloud = sample_surface_points(world, seed=np.random.default_rng([seed, env, 1]))
    return world, cloud, family_queries(world, queries_per_env, seed=np.random.default_rng([seed, env, 2]))


def run_environment(config_dict: dict, robot: str, split: str, env: int) -> list[dict]:
    """Plan every query of one environment with every planner (runs in a worker process)."""
    import pydrake  # noqa: F401

    logging.getLogger("drake").setLevel(logging.WARNING)

    config = from_dict(BenchmarkConfig, config_dict)
    spec = get_robot(robot)
    if config.problems is not None:
        seed_environment(config.seed, env)
        problem_set = load_problems(config.problems)
        problem_entry = problem_set.problems[env]
        world = make_world(
            problem_set.robot_spec(),
            problem_entry.scene,
            edge_check=config.edge_check,
            collision=config.collision,
        )
        cloud = problem_entry.point_cloud
        if cloud is None:
            cloud = sample_surface_points(world, seed=np.random.default_rng([config.seed, env, 1]))
        queries = list(problem_entry.queries)
    else:
        world, cloud, queries = family_environment(
            spec,
            config.family or spec.default_family,
            env,
            config.queries_per_env,
            seed=config.seed,
            edge_check=config.edge_check,
            collision=config.collision,
        )
    models = dict(config.models)
    default_model = (config.problems is None and family_model(spec.name, config.family)) or robot
    planners = {}
    for name in config.planners:
        record = PLANNERS[name]
        limit = config.learned_time_limit if record.learned else config.baseline_time_limit
        planners[name] = make_planner(
            name,
            seed=config.seed + env,
            time_limit=limit,
            model=models.get(spec.name, default_model) if record.learned else None,
        )
        if record.learned:
            planners[name].encode(cloud)  # the first encoding warms torch up; every query then reuses it
    order = sorted(config.planners, key=lambda n: n != "mnp")  # MNP(RRT) first: its length sets the threshold
    records = []
    for qi, q in enumerate(queries):
        problem = PlanningProblem(world, q.start, q.goal, cloud)
        mnp_length = None
        for name in order:
            planner, record = planners[name], PLANNERS[name]
            if record.optimizes:
                factor = record.threshold_factor or config.threshold_factor
                planner = planner.with_options(cost_threshold=factor * mnp_length if mnp_length else None)
            result = planner.plan(problem)
            if name == "mnp" and result:
                mnp_length = result.length
            records.append(_record(spec.name, split, env, qi, name, result))
    return records


def problem_group(name: str) -> str:
    """The "split" a problem file's problem is reported under: its name up to the first ``/`` (the
    MotionBenchMaker set, such as ``box`` for ``box/0001``), or ``file`` for names without one."""
    return name.split("/", 1)[0] if "/" in name else "file"


def _tasks(config: BenchmarkConfig) -> list[tuple[str, str, int]]:

    if config.problems is not None:
        problem_set = load_problems(config.problems)
        return [(problem_set.robot, problem_group(p.name), i) for i, p in enumerate(problem_set.problems)]
    tasks = []
    for robot in config.robots:
        spec = get_robot(robot)
        family = get_family(config.family or spec.default_family)
        family.check_robot(spec)
        for split in config.splits:
            for env in list(family.indices(split))[: config.envs_per_split]:
                tasks.append((robot, split, env))
    return tasks


def run_benchmark(config: BenchmarkConfig, out_dir: str | Path, *, progress: bool = True) -> Path:
    """Run (or resume) a benchmark into ``out_dir``; returns the records file."""

    if config.problems is None and any(PLANNERS[p].learned for p in config.planners):
        models = dict(config.models)
        for robot in config.robots:
            spec = get_robot(robot)
            if spec.name in models:
                check_model_robot(models[spec.name], spec, "models")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    records_path = out_dir / "records.jsonl"
    header = out_dir / "benchmark.json"
    cfg = to_dict(config)
    if header.exists() and not same_config(json.loads(header.read_text()), config, RUN_ONLY_FIELDS):
        raise ValueError(f"{header}: the folder holds a benchmark with another config; use a new folder")
    header.write_text(json.dumps(cfg, indent=1))
    _drop_torn_line(records_path)
    done = _done_environments(records_path)
    todo = [t for t in _tasks(config) if t not in done]
    bar = tqdm(
        total=len(_tasks(config)),
        initial=len(_tasks(config)) - len(todo),
        desc="benchmark environments",
        disable=not progress,
    )
    with records_path.open("a") as out:
        try:  # Ctrl-C stops the workers at once; the environments written are kept, and the same call resumes
            for (_, robot, split, env), records in run_in_processes(
                run_environment, [(cfg, *t) for t in todo], config.workers
            ):
                # one line per environment: a line torn by a kill is ignored on resume and the environment
                # redone
                out.write(json.dumps({"robot": robot, "split": split, "env": env, "records": records}) + "\n")
                out.flush()
                bar.update(1)
        finally:
            bar.close()
    return records_path


def _drop_torn_line(path: Path) -> None:
    """Remove a last line that a killed run left half-written, so that appending starts on a fresh line."""
    if not path.exists():
        return
    text = path.read_text()
    lines = text.splitlines()
    if lines and not text.endswith("\n"):
        try:
            json.loads(lines[-1])
            complete = lines
        except json.JSONDecodeError:
            complete = lines[:-1]
        atomic_write_text(path, "".join(line + "\n" for line in complete))


def _done_environments(path: Path) -> set[tuple[str, str, int]]:
    """(robot reference, split, environment) of every whole environment line of a records file."""
    if not path.exists():
        return set()
    done = set()
    for line in path.read_text().splitlines():
        try:
            entry = json.loads(line)
            done.add((entry["robot"], entry["split"], entry["env"]))
        except (json.JSONDecodeError, KeyError, TypeError):
            continue  # a torn last line: that environment is redone
    return done


def load_records(path: str | Path) -> list[dict]:
    """The per-run records of a benchmark folder's ``records.jsonl`` (one line per environment); a torn last
    line (the run was killed while writing it) is ignored."""
    path = Path(path)
    if not path.exists():
        return []
    out = []
    lines = path.read_text().splitlines()
    for i, line in enumerate(lines):
        try:
            out.extend(json.loads(line)["records"])
        except (json.JSONDecodeError, KeyError, TypeError):
            if i != len(lines) - 1:
                raise ValueError(f"{path}: line {i + 1} is not a benchmark record line") from None
    return out
