"""The benchmark: planners × robots × seen/unseen environments × queries, under the paper's rules.

Rules: every query is planned by MNP(RRT) first when it is in the run; IRRT* and BIT* then stop once their
path is within ``threshold_factor`` (110 %) of MNP(RRT)'s length on the same query (or run to their time limit
when MNP(RRT) failed). Records go to ``records.jsonl`` (one JSON object per planner run, appended as each
environment finishes, so an interrupted run resumes where it stopped); tables to Markdown; plots to PNG.
"""

from __future__ import annotations

import json
import logging
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from mnp_drake import __version__
from mnp_drake.problems import atomic_write_text

logger = logging.getLogger(__name__)

OPTIMIZING_WITH_THRESHOLD: dict[str, tuple[str, float | None]] = {
    "bitstar": ("bitstar", None),
    "informed_rrtstar": ("informed_rrtstar", None),
    "bitstar_40": ("bitstar", 1.4),
    "bitstar_10": ("bitstar", 1.1),
}
"""Benchmark planners that stop at a length threshold: name -> (OMPL planner, factor of MNP(RRT)'s length;
None: the config's ``threshold_factor``). ``bitstar_40`` and ``bitstar_10`` are the Panda table's BIT*(40%)
and BIT*(10%): BIT* stopped within 40 % and 10 % of MNP(RRT)'s length (give them a long
``baseline_time_limit``, the paper's 60 s)."""
INVALID_QUERY = ("start_in_collision", "goal_in_collision")
LEARNED = ("mnp_origin", "mnp", "mnp_rrtconnect", "mpnet_nr", "mpnet_hr", "uninformed_origin", "uninformed")
LABELS = {
    "mpnet_nr": "MPNet(NR)",
    "mnp_origin": "MNP(Origin)",
    "mpnet_hr": "MPNet(HR)",
    "mnp": "MNP(RRT)",
    "mnp_rrtconnect": "MNP(RRTConnect)",
    "uninformed_origin": "Uninformed(Origin)",
    "uninformed": "Uninformed(RRT)",
    "informed_rrtstar": "IRRT*",
    "bitstar": "BIT*",
    "bitstar_40": "BIT*(40%)",
    "bitstar_10": "BIT*(10%)",
    "rrtconnect": "RRT-Connect",
    "rrtstar": "RRT*",
    "rrt": "RRT",
}


@dataclass(frozen=True)
class BenchmarkConfig:
    """A benchmark run.

    Attributes:
        robots: robot names (each on its default family, unless ``problems`` is given).
        planners: planner names (see mnp_drake.planners).
        splits: ``seen`` and/or ``unseen`` environments of the family.
        envs_per_split: environments per split (the first of each split's index range).
        queries_per_env: non-trivial queries per environment (the paper: 10).
        learned_time_limit: budget of a learned planner per query (s).
        baseline_time_limit: budget of an OMPL planner per query (s).
        threshold_factor: IRRT* and BIT* stop within this factor of MNP(RRT)'s length.
        models: (robot, model) pairs: a shipped model name or checkpoint path for robots whose model is not the
            default.
        problems: a problem file (JSON, see mnp_drake.problems) to plan instead of the families: its robot
            replaces ``robots``, each of its problems is one "environment", reported under the split
            :func:`problem_group` gives its name.
        seed: seeds queries and planners.
        workers: parallel processes (one environment at a time each).
        edge_check: how every planner's edges are checked (``fixed_step`` or ``certified``, see
            mnp_drake.collision.EdgeCheck).
    """

    robots: tuple[str, ...]
    planners: tuple[str, ...] = ("mnp_origin", "mnp", "uninformed_origin", "uninformed", "mpnet_nr", "mpnet_hr", "informed_rrtstar", "bitstar")
    splits: tuple[str, ...] = ("seen", "unseen")
    envs_per_split: int = 10
    queries_per_env: int = 10
    learned_time_limit: float = 1.0
    baseline_time_limit: float = 10.0
    threshold_factor: float = 1.1
    models: tuple[tuple[str, str], ...] = ()
    problems: str | None = None
    seed: int = 0
    workers: int = 2
    edge_check: str = "fixed_step"

    def __post_init__(self) -> None:
        if self.edge_check not in ("fixed_step", "certified"):
            raise ValueError(f"edge_check: expected 'fixed_step' or 'certified', got {self.edge_check!r}")


def _record(robot: str, split: str, env: int, query: int, planner: str, result) -> dict:
    s = result.stats
    return {
        "robot": robot, "split": split, "env": env, "query": query, "planner": planner, "label": LABELS.get(planner, planner),
        "status": result.status.value, "solved": bool(result), "time": result.planning_time,
        "length": result.length if result else None, "waypoints": None if result.path is None else len(result.path),
        "network_calls": s.network_calls, "network_time": s.network_time, "encoder_time": s.extra.get("encoder_time"),
        "collision_checks": s.collision_checks, "collision_time": s.collision_time,
        "replanned_segments": s.replanned_segments, "replan_time": s.replan_time,
        "time_to_first_solution": s.time_to_first_solution, "time_to_threshold": s.time_to_threshold,
    }


def run_environment(config_dict: dict, robot: str, split: str, env: int) -> list[dict]:
    """Plan every query of one environment with every planner (runs in a worker process)."""
    import pydrake  # noqa: F401

    logging.getLogger("drake").setLevel(logging.WARNING)
    from mnp_drake.collision import make_world
    from mnp_drake.ompl_planners import seed_ompl
    from mnp_drake.planners import make_planner
    from mnp_drake.planning import PlanningProblem
    from mnp_drake.pointcloud import sample_surface_points
    from mnp_drake.queries import family_queries
    from mnp_drake.robot import get_robot
    from mnp_drake.scenes import get_family

    from mnp_drake.options import from_dict

    config = from_dict(BenchmarkConfig, config_dict)
    seed_ompl(int(np.random.SeedSequence([config.seed, env]).generate_state(1)[0]))
    spec = get_robot(robot)
    if config.problems is not None:
        from mnp_drake.problems import load_problems

        problem_set = load_problems(config.problems)
        problem_entry = problem_set.problems[env]
        world = make_world(problem_set.robot_spec(), problem_entry.scene, edge_check=config.edge_check)
        cloud = problem_entry.point_cloud
        if cloud is None:
            cloud = sample_surface_points(world, seed=np.random.default_rng([config.seed, env, 1]))
        queries = list(problem_entry.queries)
    else:
        family = get_family(spec.default_family)
        world = make_world(spec, family.make(env), edge_check=config.edge_check)
        cloud = sample_surface_points(world, seed=np.random.default_rng([config.seed, env, 1]))
        queries = family_queries(world, config.queries_per_env, seed=np.random.default_rng([config.seed, env, 2]))
    models = dict(config.models)
    planners = {}
    for name in config.planners:
        learned = name in LEARNED
        planners[name] = make_planner(
            OPTIMIZING_WITH_THRESHOLD.get(name, (name, None))[0], seed=config.seed + env, time_limit=config.learned_time_limit if learned else config.baseline_time_limit,
            model=models.get(robot), robot=robot,
        )
        if learned:
            planners[name].encode(cloud)  # the first encoding warms torch up; every query then reuses it
    order = sorted(config.planners, key=lambda n: n != "mnp")  # MNP(RRT) first: its length sets the threshold
    records = []
    for qi, q in enumerate(queries):
        problem = PlanningProblem(world, q.start, q.goal, cloud)
        mnp_length = None
        for name in order:
            planner = planners[name]
            if name in OPTIMIZING_WITH_THRESHOLD:
                factor = OPTIMIZING_WITH_THRESHOLD[name][1] or config.threshold_factor
                threshold = factor * mnp_length if mnp_length else None
                result = planner.plan(problem, cost_threshold=threshold)
            else:
                result = planner.plan(problem)
            if name == "mnp" and result:
                mnp_length = result.length
            records.append(_record(robot, split, env, qi, name, result))
    return records


def problem_group(name: str) -> str:
    """The "split" a problem file's problem is reported under: its name up to the first ``/`` (the
    MotionBenchMaker set, such as ``box`` for ``box/0001``), or ``file`` for names without one."""
    return name.split("/", 1)[0] if "/" in name else "file"


def _tasks(config: BenchmarkConfig) -> list[tuple[str, str, int]]:
    from mnp_drake.robot import get_robot
    from mnp_drake.scenes import get_family

    if config.problems is not None:
        from mnp_drake.problems import load_problems

        problem_set = load_problems(config.problems)
        return [(problem_set.robot, problem_group(p.name), i) for i, p in enumerate(problem_set.problems)]
    tasks = []
    for robot in config.robots:
        family = get_family(get_robot(robot).default_family)
        for split in config.splits:
            for env in list(family.indices(split))[: config.envs_per_split]:
                tasks.append((robot, split, env))
    return tasks


def run_benchmark(config: BenchmarkConfig, out_dir: str | Path, *, progress: bool = True) -> Path:
    """Run (or resume) a benchmark into ``out_dir``; returns the records file."""
    from mnp_drake.options import to_dict

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    records_path = out_dir / "records.jsonl"
    header = out_dir / "benchmark.json"
    cfg = to_dict(config)
    if header.exists() and json.loads(header.read_text()) != cfg:
        raise ValueError(f"{header}: the folder holds a benchmark with another config; use a new folder")
    header.write_text(json.dumps(cfg, indent=1))
    _drop_torn_line(records_path)
    done = {(r["robot"], r["split"], r["env"]) for r in load_records(records_path)}  # whole environments only
    todo = [t for t in _tasks(config) if t not in done]
    bar = tqdm(total=len(_tasks(config)), initial=len(_tasks(config)) - len(todo), desc="benchmark environments", disable=not progress)
    with ProcessPoolExecutor(config.workers, max_tasks_per_child=1) as pool, records_path.open("a") as out:
        pending = {pool.submit(run_environment, cfg, *t): t for t in todo}
        while pending:
            finished, _ = wait(pending, return_when=FIRST_COMPLETED)
            for fut in finished:
                robot, split, env = pending.pop(fut)
                # one line per environment: a line torn by a kill is ignored on resume and the environment redone
                out.write(json.dumps({"robot": robot, "split": split, "env": env, "records": fut.result()}) + "\n")
                out.flush()
                bar.update(1)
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


def summarize(records: list[dict]) -> dict:
    """(robot, split, planner) → success rate, mean and median time, mean length relative to BIT* (on the
    queries both solved; BIT*(10%) where the run has no plain BIT*). Queries whose start or goal is in
    collision (possible in problem files) are counted apart as ``invalid``, not as failures."""
    table: dict = {}
    names = {r["planner"] for r in records}
    reference = next((n for n in ("bitstar", "bitstar_10", "bitstar_40") if n in names), "bitstar")
    bit = {(r["robot"], r["split"], r["env"], r["query"]): r["length"] for r in records if r["planner"] == reference and r["solved"]}
    for key in sorted({(r["robot"], r["split"], r["planner"]) for r in records}):
        every = [r for r in records if (r["robot"], r["split"], r["planner"]) == key]
        rs = [r for r in every if r.get("status") not in INVALID_QUERY]
        solved = [r for r in rs if r["solved"]]
        times = [r["time"] for r in solved]
        rel = [r["length"] / bit[(r["robot"], r["split"], r["env"], r["query"])] for r in solved
               if (r["robot"], r["split"], r["env"], r["query"]) in bit]
        table[key] = {
            "runs": len(rs),
            "invalid": len(every) - len(rs),
            "success": len(solved) / len(rs) if rs else float("nan"),
            "mean_time": float(np.mean(times)) if times else float("nan"),
            "median_time": float(np.median(times)) if times else float("nan"),
            "relative_length": float(np.mean(rel)) if rel else float("nan"),
        }
    return table


def markdown_tables(records: list[dict]) -> str:
    """The paper's three tables (success rate, mean time, relative length) per split, planners as columns."""
    summary = summarize(records)
    planners = [p for p in LABELS if any(k[2] == p for k in summary)]
    robots = sorted({k[0] for k in summary})
    out = []
    for split in sorted({k[1] for k in summary}):
        for metric, title, fmt in (
            ("success", "Success rate", "{:.3f}"),
            ("mean_time", "Mean planning time (s) of solved queries", "{:.4f}"),
            ("median_time", "Median planning time (s) of solved queries", "{:.4f}"),
            ("relative_length", "Mean path length relative to BIT*", "{:.3f}"),
        ):
            out.append(f"### {title}: {split} environments\n")
            out.append("| robot | " + " | ".join(LABELS[p] for p in planners) + " |")
            out.append("|---" * (len(planners) + 1) + "|")
            for robot in robots:
                cells = []
                for p in planners:
                    entry = summary.get((robot, split, p))
                    cells.append("-" if entry is None or np.isnan(entry[metric]) else fmt.format(entry[metric]))
                out.append(f"| {robot} | " + " | ".join(cells) + " |")
            out.append("")
        invalid = {k[0]: v["invalid"] for k, v in summary.items() if k[1] == split and v["invalid"]}
        if invalid:
            out.append(f"Queries left out above because their start or goal is in collision for our robot ({split}): "
                       + ", ".join(f"{robot}: {n}" for robot, n in sorted(invalid.items())) + "\n")
    return "\n".join(out)


def plot_results(records: list[dict], out_dir: str | Path) -> list[Path]:
    """time_<robot>.png (planning-time distributions per planner, log scale) and success.png."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    written = []
    summary = summarize(records)
    robots = sorted({r["robot"] for r in records})
    planners = [p for p in LABELS if any(r["planner"] == p for r in records)]
    for robot in robots:
        fig, ax = plt.subplots(figsize=(7, 4))
        data = [[r["time"] for r in records if r["robot"] == robot and r["planner"] == p and r["solved"]] or [np.nan] for p in planners]
        ax.boxplot(data, showfliers=True)
        ax.set_xticks(range(1, len(planners) + 1), [LABELS[p] for p in planners], rotation=20)
        ax.set_yscale("log")
        ax.set_ylabel("planning time of solved queries (s)")
        ax.set_title(f"{robot}: planning time")
        path = out_dir / f"time_{robot}.png"
        fig.savefig(path, dpi=110, bbox_inches="tight")
        plt.close(fig)
        written.append(path)
    fig, ax = plt.subplots(figsize=(8, 4))
    width = 0.8 / max(len(planners), 1)
    for i, p in enumerate(planners):
        vals = [np.nanmean([summary[(robot, s, p)]["success"] for s in ("seen", "unseen") if (robot, s, p) in summary] or [np.nan]) for robot in robots]
        ax.bar(np.arange(len(robots)) + i * width, vals, width, label=LABELS[p])
    ax.set_xticks(np.arange(len(robots)) + 0.4 - width / 2, robots)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("success rate")
    ax.legend(fontsize=7, ncols=3)
    path = out_dir / "success.png"
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    written.append(path)
    return written


_STATUS_ORDER = ("solved", "start_in_collision", "goal_in_collision", "timeout", "infeasible_path", "failed")
_LOG_PROPERTIES = (
    ("time REAL", lambda r: r["time"]),
    ("solved BOOLEAN", lambda r: int(r["solved"])),
    ("status ENUM", lambda r: _STATUS_ORDER.index(r["status"])),
    ("solution length REAL", lambda r: r["length"]),
    ("solution segments INTEGER", lambda r: None if r["waypoints"] is None else r["waypoints"] - 1),
    ("time to first solution REAL", lambda r: r["time_to_first_solution"]),
    ("network calls INTEGER", lambda r: r["network_calls"]),
    ("collision checks INTEGER", lambda r: r["collision_checks"]),
    ("collision time REAL", lambda r: r["collision_time"]),
    ("replanned segments INTEGER", lambda r: r["replanned_segments"]),
)


def write_ompl_logs(records: list[dict], config: dict, out_dir: str | Path) -> list[Path]:
    """One OMPL benchmark log per (robot, split) experiment, in the format of OMPL's Benchmark class
    (``ompl_benchmark_statistics <robot>_<split>.log -d benchmark.db`` turns them into a Planner Arena
    database). Each query of each environment is one run of every planner."""
    out_dir = Path(out_dir)
    written = []
    learned_limit, baseline_limit = config.get("learned_time_limit", 0.0), config.get("baseline_time_limit", 0.0)
    for robot, split in sorted({(r["robot"], r["split"]) for r in records}):
        rs = [r for r in records if (r["robot"], r["split"]) == (robot, split)]
        planners = list(dict.fromkeys(r["planner"] for r in rs))
        runs = len(rs) // max(len(planners), 1)
        lines = [
            f"mnp_drake version {__version__}",
            f"Experiment {robot}_{split}",
            "Running on localhost",
            f"Starting at {time.strftime('%Y-%m-%d %H:%M:%S')}",
            "<<<|", json.dumps(config), "|>>>",
            f"{config.get('seed', 0)} is the random seed",
            f"{max(learned_limit, baseline_limit):g} seconds per run",
            "0 MB per run",
            f"{runs} runs per planner",
            f"{sum(r['time'] for r in rs):.6f} seconds spent to collect the data",
            "1 enum type",
            "status|" + "|".join(_STATUS_ORDER),
            f"{len(planners)} planners",
        ]
        for planner in planners:
            mine = sorted((r for r in rs if r["planner"] == planner), key=lambda r: (r["env"], r["query"]))
            limit = learned_limit if planner in LEARNED else baseline_limit
            lines += [LABELS.get(planner, planner), "1 common properties", f"time_limit REAL = {limit:g}", f"{len(_LOG_PROPERTIES)} properties for each run"]
            lines += [name for name, _ in _LOG_PROPERTIES]
            lines.append(f"{len(mine)} runs")
            for r in mine:
                values = [value(r) for _, value in _LOG_PROPERTIES]
                lines.append("".join(("" if v is None else f"{v:.9g}" if isinstance(v, float) else str(v)) + "; " for v in values))
            lines.append(".")
        path = out_dir / f"{robot}_{split}.log"
        atomic_write_text(path, "\n".join(lines) + "\n")
        written.append(path)
    return written


def write_report(out_dir: str | Path) -> Path:
    """tables.md, the PNG plots and the OMPL-format .log files of a benchmark folder, from its records."""
    out_dir = Path(out_dir)
    records = load_records(out_dir / "records.jsonl")
    if not records:
        raise ValueError(f"{out_dir}: no benchmark records yet")
    tables = out_dir / "tables.md"
    atomic_write_text(tables, markdown_tables(records))
    plot_results(records, out_dir)
    header = out_dir / "benchmark.json"
    write_ompl_logs(records, json.loads(header.read_text()) if header.exists() else {}, out_dir)
    return tables


def next_configuration_collision_rates(mnp, mpnet, robot: str, envs: list[int], states_per_env: int = 50, seed: int = 0) -> dict[str, float]:
    """The paper's next-configuration collision rate: from free states c_t toward goals of non-trivial queries
    in ``envs``, one sample of c_{t+1} from each planner's network; the share whose edge c_t → c_{t+1} collides.

    ``mnp`` and ``mpnet`` are an MnpPlanner and an MPNetPlanner (their sampling options as configured)."""
    from mnp_drake.collision import make_world
    from mnp_drake.pointcloud import sample_surface_points
    from mnp_drake.queries import sample_queries
    from mnp_drake.robot import get_robot
    from mnp_drake.scenes import get_family

    spec = get_robot(robot)
    family = get_family(spec.default_family)
    hits = {"MNP": [], "MPNet": []}
    for env in envs:
        world = make_world(spec, family.make(env))
        cloud = sample_surface_points(world, seed=seed)
        for q in sample_queries(world, states_per_env, seed=np.random.default_rng([seed, env, 3])):
            for label, planner in (("MNP", mnp), ("MPNet", mpnet)):
                nxt = planner.sample_next(cloud, q.start, q.goal, 1)[0]
                hits[label].append(not world.edge_is_free(q.start, nxt))
    return {k: float(np.mean(v)) for k, v in hits.items()}


def blocked_state(world, rng: np.random.Generator, gap: float = 1.5, behind: float = 5.0):
    """A free c_t ``gap`` in front of one face of a block and a free goal ``behind`` past the opposite face,
    the straight line between them through the block (two routes around it), or None."""
    for obstacle in rng.permutation(list(world.scene.obstacles)):
        centre, half = np.array(obstacle.position[:2]), np.array(obstacle.size[:2]) / 2
        for axis in rng.permutation(2):
            for sign in rng.permutation([-1.0, 1.0]):
                e = np.eye(2)[axis] * sign
                start, goal = centre - e * (half[axis] + gap), centre + e * (half[axis] + behind)
                if np.all(np.abs(np.concatenate([start, goal])) < 19.5) and world.are_free(np.stack([start, goal])).all():
                    return start, goal
    return None


def multimodality_figure(mnp, mpnet, path: str | Path, *, env: int | None = None, samples: int = 300, seed: int = 0) -> dict[str, float]:
    """Scatter of next-configuration samples of MNP and MPNet (dropout on) for the 2-D point just in front of a
    block of an unseen simple2d environment (``env``, default: the first unseen one), with its goal behind the
    block, so that the two ways around it are about equally short. Returns the share of colliding steps per
    network."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.patches as mpatches
    import matplotlib.pyplot as plt

    from mnp_drake.collision import make_world
    from mnp_drake.pointcloud import sample_surface_points
    from mnp_drake.scenes import get_family

    family = get_family("simple2d")
    env = family.indices("unseen")[0] if env is None else env
    world = make_world("point2d", family.make(env))
    cloud = sample_surface_points(world, 1400, seed=seed)
    state = blocked_state(world, np.random.default_rng(seed))
    if state is None:
        raise ValueError(f"env: simple2d environment {env} has no block with free space in front of and behind it")
    start, goal = state
    fig, axes = plt.subplots(1, 2, figsize=(10, 5), sharey=True)
    inside = {}
    for ax, (label, planner) in zip(axes, (("MNP (mixture density)", mnp), ("MPNet (MSE, dropout)", mpnet))):
        pts = planner.sample_next(cloud, start, goal, samples)
        blocked = ~world.are_free(pts) | ~world.edges_are_free(np.repeat(start[None], len(pts), axis=0), pts)
        inside[label] = float(blocked.mean())
        for o in world.scene.obstacles:
            ax.add_patch(mpatches.Rectangle((o.position[0] - o.size[0] / 2, o.position[1] - o.size[1] / 2), o.size[0], o.size[1], color="0.6"))
        ax.scatter(pts[~blocked, 0], pts[~blocked, 1], s=6, c="tab:blue", label="free step")
        ax.scatter(pts[blocked, 0], pts[blocked, 1], s=6, c="tab:red", label="colliding step")
        ax.plot(*start, "go", ms=9, label="c_t")
        ax.plot(*goal, "k*", ms=12, label="goal")
        ax.set_title(f"{label}: {100 * inside[label]:.0f}% of steps collide")
        ax.set_xlim(-20, 20)
        ax.set_ylim(-20, 20)
        ax.set_aspect("equal")
        ax.legend(fontsize=7, loc="lower right")
    fig.suptitle(f"Next-configuration samples from c_t toward the goal behind a block ({world.scene.name})")
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return inside
