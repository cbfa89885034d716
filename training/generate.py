"""Expert data: non-trivial queries in a family's environments, solved by OMPL's BIT* or RRT* on Drake's
checker.

A dataset is a folder::

    dataset.yaml          the GenerateConfig that made it, with the package versions
    shard_00000.npz       environments [start, start + envs_per_shard) of the range, their clouds and paths
    ...

Each shard is written atomically (a temporary file, then a rename) by the driver process, so a job killed at
any point leaves only whole shards; running the same command again skips them and makes the rest. Each shard
is planned in a fresh process seeded from (config seed, shard number), so OMPL's process-wide seed applies to
it. OMPL's planners are anytime: the same seed gives the same queries, but a path found within a time limit
depends on the machine's speed.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import yaml
from tqdm import tqdm

from mnp_drake.collision import make_world
from mnp_drake.files import atomic_write, atomic_write_text
from mnp_drake.ompl_planners import ConvergenceStop, OmplOptions, seed_ompl
from mnp_drake.planners import PLANNERS, ompl_planner_names
from mnp_drake.planning import PlanningProblem
from mnp_drake.pointcloud import sample_surface_points
from mnp_drake.processes import run_in_processes
from mnp_drake.queries import QUERY_SAMPLERS
from mnp_drake.robot import get_robot
from mnp_drake.scenes import get_family
from mnp_drake.serialization import from_dict, same_config, to_dict

if TYPE_CHECKING:
    from mnp_drake.ompl_planners import OmplPlanner
    from mnp_drake.robot import RobotSpec

logger = logging.getLogger(__name__)

DATASET_FILE = "dataset.yaml"
RUN_ONLY_FIELDS = ("workers",)
"""GenerateConfig fields that change how a job runs, not what it makes: a job may resume with others."""


@dataclass(frozen=True)
class GenerateConfig:
    """An expert-data job.

    Attributes:
        robot: the robot's reference: a shipped robot's name, or a user's model file, robot YAML or inline
            mapping (see :mod:`mnp_drake.robot`).
        family: scene family (must be meant for the robot): a built-in family's name or a family file's path.
        env_start, env_stop: environment index range [start, stop) of the family.
        paths_per_env: expert paths per environment.
        planner: an OMPL planner's registry name (:func:`~mnp_drake.planners.ompl_planner_names`: ``bitstar``,
            ``rrtstar``, ...; a feasible planner such as ``rrtconnect`` gives near-optimal paths only with
            ``simplify_time`` and ``runs``).
        time_limit: seconds per planner run at most.
        simplify_time: seconds of OMPL's PathSimplifier after each run (0: the planner's raw path); it makes
            at least one whole pass (see :class:`~mnp_drake.ompl_planners.OmplOptions`).
        contract_first: contract each raw path with the paper's PathSimplify before OMPL's simplifier (see
            :class:`~mnp_drake.ompl_planners.OmplOptions`); it makes the whole pass cheaper.
        convergence: each run stops as soon as its path cost has stopped improving (see
            :class:`~mnp_drake.ompl_planners.ConvergenceStop`; its ``min_time`` is the least a run plans);
            None runs every run for the whole ``time_limit``.
        runs: planner runs per query; the shortest path is kept ("best of runs").
        max_ratio: drop a query whose longest run is more than this times its shortest (the planner has not
            converged there); it is replaced by another query.
        num_points: point-cloud size per environment (default: the paper's for the robot).
        envs_per_shard: environments per shard file.
        store_clouds: keep each environment's cloud in its shard; False leaves it out (a shard then holds only
            paths, small enough to commit) and :func:`environment_cloud` remakes it from the seed when read.
        seed: seeds the queries, the clouds and OMPL.
        workers: parallel processes.
        query_batch: queries drawn at a time from the family's sampler, used in turn (a dropped query is
            replaced by the next one); one per draw (1) is how the first datasets were made, and a larger
            batch saves most of the sampler's rejected work (uniform queries check their straight edges in a
            batch).
        queries: the query sampler, a name in :data:`~mnp_drake.queries.QUERY_SAMPLERS`: ``family`` (the scene
            family's queries: uniform, or grasp goals for ``panda_mbm``) or ``blocked`` (the 2-D point
            straight through a block, :func:`~mnp_drake.queries.blocked_queries`).
        expert_padding: collision padding (m) the expert plans with, in place of the robot's
            ``env_collision_padding``: a larger one keeps its paths (and the queries' ends) that far from the
            obstacles, so the next configurations a network learns do not graze them. None: the robot's. The
            clouds are the same either way.
        collision: which check answers the expert's queries (``spheres``, the default, or ``drake``; see
            :class:`mnp_drake.collision.Collision`); the answers, and so the paths, are the same.
    """

    robot: str
    family: str
    env_start: int = 0
    env_stop: int = 10
    paths_per_env: int = 10
    planner: str = "bitstar"
    time_limit: float = 1.0
    simplify_time: float = 0.1
    contract_first: bool = False
    convergence: ConvergenceStop | None = ConvergenceStop()
    runs: int = 1
    max_ratio: float = 1.3
    num_points: int | None = None
    envs_per_shard: int = 5
    store_clouds: bool = True
    seed: int = 0
    workers: int = 2
    query_batch: int = 1
    queries: str = "family"
    expert_padding: float | None = None
    collision: str = "spheres"

    def __post_init__(self) -> None:

        family = get_family(self.family)
        family.check_robot(get_robot(self.robot))
        total = family.num_seen + family.num_unseen
        if not (0 <= self.env_start < self.env_stop <= total):
            raise ValueError(
                f"env_start, env_stop: expected 0 <= start < stop <= {total}, got {self.env_start}, "
                f"{self.env_stop}"
            )

        if self.planner not in ompl_planner_names():
            raise ValueError(
                f"planner: expected one of {', '.join(ompl_planner_names())}, got {self.planner!r}"
            )
        for name in ("paths_per_env", "runs", "envs_per_shard", "workers", "query_batch"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name}: expected a positive integer, got {getattr(self, name)}")
        if self.time_limit <= 0 or self.max_ratio < 1:
            raise ValueError("time_limit must be positive and max_ratio at least 1")
        if not (np.isfinite(self.simplify_time) and self.simplify_time >= 0):
            raise ValueError(f"simplify_time: expected seconds >= 0, got {self.simplify_time!r}")
        if self.collision not in ("spheres", "drake"):
            raise ValueError(f"collision: expected 'spheres' or 'drake', got {self.collision!r}")

        if self.queries not in QUERY_SAMPLERS:
            raise ValueError(f"queries: expected one of {sorted(QUERY_SAMPLERS)}, got {self.queries!r}")
        if self.expert_padding is not None and not (
            np.isfinite(self.expert_padding) and self.expert_padding >= 0
        ):
            raise ValueError(
                f"expert_padding: expected a padding >= 0 in metres (or none), got {self.expert_padding!r}"
            )

    def expert_robot(self) -> RobotSpec:
        """The robot the expert plans with: the job's robot, at ``expert_padding`` if one is given."""

        spec = get_robot(self.robot)
        return (
            spec
            if self.expert_padding is None
            else dataclasses.replace(spec, env_collision_padding=float(self.expert_padding))
        )

    def expert(self) -> OmplPlanner:
        """The job's expert planner."""

        options = OmplOptions(
            time_limit=self.time_limit,
            simplify_time=self.simplify_time,
            convergence=self.convergence,
            contract_first=self.contract_first,
        )
        return PLANNERS[self.planner].planner_class()(options)

    def shard_ranges(self) -> list[tuple[int, int]]:
        """[start, stop) environment ranges of the shards."""
        return [
            (s, min(s + self.envs_per_shard, self.env_stop))
            for s in range(self.env_start, self.env_stop, self.envs_per_shard)
        ]


def versions() -> dict[str, str]:
    """Versions of the packages that make and read the data."""
    import importlib.metadata as md

    out = {}
    for pkg in ("mnp-drake", "drake", "ompl", "numpy", "torch"):
        try:
            out[pkg] = md.version(pkg)
        except md.PackageNotFoundError:
            out[pkg] = "not installed"
    return out


def shard_path(out_dir: Path, shard: int) -> Path:
    return Path(out_dir) / f"shard_{shard:05d}.npz"


def _seed(*parts: int) -> int:
    return int(np.random.SeedSequence(list(parts)).generate_state(1)[0])


def environment_cloud(config: GenerateConfig, env: int, world=None) -> tuple[np.ndarray, np.random.Generator]:
    """Environment ``env`` 's point cloud (N, wd) float32, as the data job samples it, and the job's random
    generator for that environment after the cloud (it then draws the queries). ``world``: the environment's
    CollisionWorld, if already built."""

    if world is None:
        world = make_world(config.robot, get_family(config.family).make(env))
    rng = np.random.default_rng(_seed(config.seed, env, 2))
    return sample_surface_points(world, config.num_points, seed=rng).astype(np.float32), rng


MAX_TRIES_PER_PATH = 10
"""An environment whose expert fails this many queries per path it needs stops the job (ValueError)."""


def generate_shard(config_dict: dict, shard: int) -> dict:
    """Plan every query of one shard (runs in a worker process) and return the shard's arrays."""
    import pydrake  # noqa: F401

    logging.getLogger("drake").setLevel(logging.WARNING)

    config = from_dict(GenerateConfig, config_dict)
    seed_ompl(_seed(config.seed, shard, 1))
    start, stop = config.shard_ranges()[shard]
    family = get_family(config.family)
    planner = config.expert()
    envs, clouds, path_env, offsets, waypoints, lengths, all_runs, dropped = [], [], [], [0], [], [], [], 0
    run_seconds: list[float] = []
    t0 = time.perf_counter()
    robot = config.expert_robot()
    for env in range(start, stop):
        world = make_world(robot, family.make(env), collision=config.collision)
        cloud, rng = environment_cloud(config, env, world)
        clouds.append(cloud)
        envs.append(env)
        kept, tried, pending = 0, 0, []
        while kept < config.paths_per_env:
            if not pending:
                pending = QUERY_SAMPLERS[config.queries](world, config.query_batch, rng)[::-1]
            query = pending.pop()
            problem = PlanningProblem(world, query.start, query.goal)
            results = [planner.plan(problem) for _ in range(config.runs)]
            run_seconds.extend(r.planning_time for r in results)
            solved = [r for r in results if r]
            if len(solved) < config.runs:
                dropped += 1
                tried += 1
                if tried >= MAX_TRIES_PER_PATH * config.paths_per_env:
                    raise ValueError(
                        f"environment {env}: the expert failed {tried} queries and solved {kept}; is the "
                        "scene "
                        f"solvable within time_limit ({config.time_limit} s)?"
                    )
                continue
            run_lengths = [r.length for r in solved]
            if max(run_lengths) > config.max_ratio * min(run_lengths):
                dropped += 1
                continue
            best = solved[int(np.argmin(run_lengths))]
            path_env.append(env)
            waypoints.append(best.path)
            offsets.append(offsets[-1] + len(best.path))
            lengths.append(best.length)
            all_runs.append(run_lengths)
            kept += 1
    d = len(waypoints[0][0]) if waypoints else 0
    return {
        "env_index": np.asarray(envs, dtype=np.int64),
        **({"cloud": np.stack(clouds)} if config.store_clouds else {}),
        "path_env": np.asarray(path_env, dtype=np.int64),
        "path_offsets": np.asarray(offsets, dtype=np.int64),
        "waypoints": np.concatenate(waypoints).reshape(-1, d),
        "length": np.asarray(lengths),
        "run_lengths": np.asarray(all_runs),
        "meta": json.dumps(
            {
                "shard": shard,
                "envs": [start, stop],
                "dropped_queries": dropped,
                "seconds": time.perf_counter() - t0,
                "planner_runs": len(run_seconds),
                "median_run_seconds": float(np.median(run_seconds)) if run_seconds else None,
                "ompl_seed": _seed(config.seed, shard, 1),
                "config": to_dict(config),
            }
        ),
    }


def write_shard(path: Path, arrays: dict) -> None:
    """Write a shard atomically."""
    atomic_write(path, lambda f: np.savez_compressed(f, **arrays))


def _check_or_write_header(config: GenerateConfig, out_dir: Path) -> None:
    header = out_dir / DATASET_FILE
    if header.exists():
        existing = yaml.safe_load(header.read_text())
        if not same_config(existing.get("config") or {}, config, RUN_ONLY_FIELDS):
            raise ValueError(
                f"{header}: the folder holds a dataset made with another config; use a new folder or the "
                "same "
                "config"
            )
        return
    atomic_write_text(
        header, yaml.safe_dump({"config": to_dict(config), "versions": versions()}, sort_keys=False)
    )


SHARD_KEYS = ("env_index", "path_env", "path_offsets", "waypoints", "length", "run_lengths", "meta")


def shard_is_whole(path: Path) -> bool:
    """Whether ``path`` is a readable shard with every array (a truncated or foreign file is not)."""
    try:
        with np.load(path) as z:
            return (
                all(key in z.files for key in SHARD_KEYS) and len(z["path_offsets"]) == len(z["path_env"]) + 1
            )
    except Exception:  # noqa: BLE001  (any failure to read it means it must be made again)
        return False


def missing_shards(config: GenerateConfig, out_dir: Path) -> list[int]:
    """The shards of the job still to make: absent, or present but not whole (those are logged and remade)."""
    todo = []
    for k in range(len(config.shard_ranges())):
        path = shard_path(out_dir, k)
        whole = path.exists() and shard_is_whole(path)
        if path.exists() and not whole:
            logger.warning("%s is not a whole shard; making it again", path)
        if not whole:
            todo.append(k)
    return todo


def generate(
    config: GenerateConfig, out_dir: str | Path, *, ray_address: str | None = None, progress: bool = True
) -> Path:
    """Run (or resume) an expert-data job into ``out_dir``; returns the folder."""

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    for stale in out_dir.glob(".shard_*.tmp"):
        stale.unlink()
    _check_or_write_header(config, out_dir)
    todo = missing_shards(config, out_dir)
    bar = tqdm(
        total=len(config.shard_ranges()),
        initial=len(config.shard_ranges()) - len(todo),
        desc=f"{get_robot(config.robot).name} shards",
        disable=not progress,
    )
    try:
        if ray_address is not None:
            _generate_ray(config, out_dir, todo, ray_address, bar)
        else:  # Ctrl-C stops the workers at once: their shards are lost, the written ones are whole
            for (_, k), arrays in run_in_processes(
                generate_shard, [(to_dict(config), k) for k in todo], config.workers
            ):
                write_shard(shard_path(out_dir, k), arrays)
                bar.update(1)
    finally:
        bar.close()
    return out_dir


def _generate_ray(config: GenerateConfig, out_dir: Path, todo: list[int], address: str, bar: tqdm) -> None:
    try:
        import ray
    except ImportError:
        raise ValueError("ray_address: Ray is not installed; pip install 'mnp-drake[ray]'") from None
    ray.init(address=address, ignore_reinit_error=True, log_to_driver=False)
    remote = ray.remote(max_calls=1)(generate_shard)  # a fresh worker per shard, for OMPL's process-wide seed
    pending = {remote.remote(to_dict(config), k): k for k in todo}
    while pending:
        done, _ = ray.wait(list(pending), num_returns=1)
        for ref in done:
            write_shard(shard_path(out_dir, pending.pop(ref)), ray.get(ref))
            bar.update(1)


def load_config(out_dir: str | Path) -> GenerateConfig:
    """The config a dataset folder was made with."""
    header = Path(out_dir) / DATASET_FILE
    if not header.is_file():
        raise ValueError(
            f"{out_dir}: no {DATASET_FILE}; expected a dataset folder made by mnp-drake generate"
        )
    return from_dict(GenerateConfig, yaml.safe_load(header.read_text())["config"], str(header))
