"""Does the network use the scene? The measurements that tell a model that learned from one that did not.

- the spread of the latent Z across environments, relative to its magnitude;
- MNP(Origin) success with the environment's own cloud, with another environment's cloud (the cloud-swap
  drop), without its configuration-space screen where the model has one, and of the network-free ablation
  (``UninformedPlanner``) in the same online planner (and, where the model has the screen, of the ablation
  screened by it: what the mixture adds to the head), with each one's
  edge checks, share of steps whose N_col candidates all collided, and path length on the queries all solved;
- how many mixture components carry weight at the queries' starts (blocked states: their straight line to the
  goal collides), and in blocked states of the 2-D point (the straight line to the goal runs through a block)
  whether two of them go round the block on different sides.

    python scripts/ablation.py runs/point2d_mnp/best.pt --envs 20 --queries 10

It also holds the certified planning fuzz (:func:`certified_planning_fuzz`, ``scripts/fuzz_planning.py``): do
the planners' solved paths hold when re-checked finely?
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

import numpy as np
import torch
from tqdm import tqdm

from mnp_drake.collision import make_world
from mnp_drake.learned_planners import MnpPlanner, NeuralPlannerOptions, Replanner, UninformedPlanner
from mnp_drake.models import load_pretrained
from mnp_drake.multimodality import blocked_state_modes
from mnp_drake.ompl_planners import seed_ompl
from mnp_drake.paths import is_feasible, segment_feasibility
from mnp_drake.planners import make_planner
from mnp_drake.planning import PlanningProblem
from mnp_drake.pointcloud import sample_surface_points
from mnp_drake.queries import family_queries
from mnp_drake.robot import get_robot
from mnp_drake.scenes import get_family

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class AuditConfig:
    """Attributes:
    envs: unseen environments of the model's family to plan in (the first of the unseen split).
    queries: non-trivial queries per environment.
    sigma_scale: the spread both samplers plan with (1: the learned mixture as it is, and the calibrated
        network-free spread).
    weight_temperature: MNP's temperature on its mixture weights (1: as learned; see
        :class:`~mnp_drake.learned_planners.NeuralPlannerOptions`).
    time_limit: budget per query (s).
    max_iterations: N_iter of the online planner (the paper: 20).
    blocked_states: blocked states for the mixture study (2-D point models only).
    seed: seeds the queries, the clouds and the samplers.
    """

    envs: int = 20
    queries: int = 10
    sigma_scale: float = 1.0
    weight_temperature: float = 1.0
    time_limit: float = 1.0
    max_iterations: int = 20
    blocked_states: int = 100
    seed: int = 0


@dataclass
class AuditReport:
    """What :func:`audit` measured; success rates are fractions of ``queries`` queries."""

    queries: int
    latent_spread: float
    success: dict[str, float] = field(default_factory=dict)
    edge_checks: dict[str, float] = field(default_factory=dict)
    blocked_steps: dict[str, float] = field(default_factory=dict)
    """Share of bidirectional steps whose N_col candidates all collided."""
    relative_length: dict[str, float] = field(default_factory=dict)
    """Mean path length over the queries every planner solved, relative to the network-free ablation's."""
    common_solved: int = 0
    query_heavy_components: float | None = None
    """Mean number of mixture components with weight > 0.1 at the queries' starts, toward their goals (blocked
    states: every query's straight line collides)."""
    heavy_components: float | None = None
    two_sided_share: float | None = None

    def lines(self) -> list[str]:
        out = [f"latent Z: spread across environments {100 * self.latent_spread:.2f}% of its magnitude"]
        for name, rate in self.success.items():
            length = (
                f"path length {self.relative_length[name]:.3f}x Uninformed(Origin)'s (the "
                f"{self.common_solved} queries all solved)"
                if self.common_solved
                else "no query solved by all, so no path lengths to compare"
            )
            out.append(
                f"{name}: success {rate:.3f} over {self.queries} queries, mean edge checks "
                f"{self.edge_checks[name]:.1f}, "
                f"steps whose candidates all collided {100 * self.blocked_steps[name]:.1f}%, {length}"
            )
        if self.query_heavy_components is not None:
            out.append(
                "query starts (blocked: the straight line to the goal collides): "
                f"{self.query_heavy_components:.2f} mixture "
                "components with weight > 0.1 on average"
            )
        if self.heavy_components is not None:
            out.append(
                f"blocked states: {self.heavy_components:.2f} components with weight > 0.1 on average; "
                f"{100 * self.two_sided_share:.0f}% have two with weight >= 0.1 on different sides of the "
                "block"
            )
        return out


def latent_spread(latents: np.ndarray) -> float:
    """RMS distance of the latents (E, Z) from their mean, over their RMS norm: 0 when every environment gets
    the same Z."""
    latents = np.asarray(latents, dtype=float)
    norm = float(np.sqrt(np.mean(np.sum(latents**2, axis=1))))
    return float(np.sqrt(np.mean(np.sum((latents - latents.mean(axis=0)) ** 2, axis=1)))) / max(norm, 1e-12)


def audit(checkpoint_path: str, config: AuditConfig = AuditConfig(), *, progress: bool = True) -> AuditReport:
    """Measure an MNP model (a checkpoint path or a shipped model name) against its ablation on unseen
    environments of the family it was trained on; the ablation's calibration is the one its planner uses (the
    checkpoint's, or ``robots/models.yaml``'s for a shipped model)."""
    import json

    ckpt = load_pretrained(checkpoint_path, "mnp")
    robot = get_robot(ckpt.robot)
    family = get_family(json.loads(ckpt.data["dataset"]["summary"])["family"])
    envs = list(family.indices("unseen"))[: config.envs]
    options = NeuralPlannerOptions.from_fields(
        replanner=Replanner.NONE,
        sigma_scale=config.sigma_scale,
        seed=config.seed,
        time_limit=config.time_limit,
        max_iterations=config.max_iterations,
    )
    mnp = MnpPlanner(ckpt, options.updated(weight_temperature=config.weight_temperature))
    ablation = UninformedPlanner.from_pretrained(checkpoint_path, None, options)
    worlds = [make_world(robot, family.make(e)) for e in envs]
    clouds = [
        sample_surface_points(w, seed=np.random.default_rng([config.seed, e, 1]))
        for w, e in zip(worlds, envs)
    ]
    with torch.inference_mode():
        latents = np.concatenate([mnp.encode(c).numpy() for c in clouds])
    runs = [
        ("MNP(Origin)", mnp, False),
        ("MNP(Origin), another environment's cloud", mnp, True),
        ("Uninformed(Origin)", ablation, None),
    ]
    if (
        mnp.screens_candidates
    ):  # the same mixture without its configuration-space screen, and the Gaussian with it
        runs.insert(2, ("MNP(Origin), unscreened", mnp.with_options(screen_candidates=False), False))
        runs.append(
            (
                "Uninformed(Origin), screened by the model's head",
                UninformedPlanner(robot, ablation.fit, options, screen=ckpt.model),
                False,
            )
        )
    ok: dict[str, list[bool]] = {name: [] for name, _, _ in runs}
    checks: dict[str, list[int]] = {k: [] for k in ok}
    steps: dict[str, list[tuple[int, int]]] = {k: [] for k in ok}
    lengths: dict[str, list[float]] = {k: [] for k in ok}
    heavy: list[int] = []
    for i in tqdm(range(len(envs)), desc="audit", disable=not progress):
        world, swapped = worlds[i], clouds[(i + 1) % len(clouds)]
        for q in family_queries(world, config.queries, seed=np.random.default_rng([config.seed, envs[i], 2])):
            heavy.append(int((mnp.mixture(clouds[i], q.start, q.goal)[0] > 0.1).sum()))
            for name, planner, swap in runs:
                cloud = None if swap is None else swapped if swap else clouds[i]
                result = planner.plan(PlanningProblem(world, q.start, q.goal, cloud))
                ok[name].append(bool(result))
                checks[name].append(result.stats.collision_checks)
                steps[name].append((result.stats.steps, result.stats.blocked_steps))
                lengths[name].append(result.length if result else np.nan)
    solved_by_all = np.all(np.isfinite(np.array(list(lengths.values()))), axis=0)
    mean_length = {
        k: float(np.mean(np.array(v)[solved_by_all])) if solved_by_all.any() else np.nan
        for k, v in lengths.items()
    }
    report = AuditReport(
        sum(1 for _ in ok["MNP(Origin)"]),
        latent_spread(latents),
        {k: float(np.mean(v)) for k, v in ok.items()},
        {k: float(np.mean(v)) for k, v in checks.items()},
        {k: sum(b for _, b in v) / max(sum(n for n, _ in v), 1) for k, v in steps.items()},
        {k: v / mean_length["Uninformed(Origin)"] for k, v in mean_length.items()},
        int(solved_by_all.sum()),
        float(np.mean(heavy)),
    )
    if robot.name == "point2d":
        report.heavy_components, report.two_sided_share = blocked_state_modes(
            mnp, worlds, clouds, config.blocked_states, config.seed
        )
    return report


@dataclass(frozen=True)
class SamplingVariant:
    """One way to sample a model's candidates, compared by :func:`compare_sampling`. Attributes: ``label``;
    the :class:`~mnp_drake.learned_planners.NeuralPlannerOptions` fields it sets (``sigma_scale``,
    ``weight_temperature``, ``rank_candidates``, ``screen_candidates``, ``screen_edge_points``,
    ``replanner``); ``uninformed``: plan with the model's network-free ablation instead of its network;
    ``screened`` (with ``uninformed``): the ablation's candidates screened by the model's configuration-space
    head."""

    label: str
    options: dict = field(default_factory=dict)
    uninformed: bool = False
    screened: bool = False


@dataclass(frozen=True)
class SamplingResult:
    """Per variant, over the same queries: success rate, mean edge checks a query, median planning time (s),
    and mean path length over the queries every variant solved (the robot's configuration units)."""

    label: str
    success: float
    edge_checks: float
    median_time: float
    common_length: float

    def line(self) -> str:
        return (
            f"| {self.label} | {self.success:.3f} | {self.edge_checks:.1f} | {1e3 * self.median_time:.1f} ms "
            "| "
            f"{self.common_length:.3f} |"
        )


def compare_sampling(
    model: str,
    variants: list[SamplingVariant],
    *,
    envs: int = 10,
    queries: int = 10,
    split: str = "unseen",
    seed: int = 0,
    progress: bool = True,
) -> list[SamplingResult]:
    """Plan the same seeded queries (the first ``envs`` environments of ``split`` of the model's family,
    ``queries`` each) with every sampling variant of one MNP model (a shipped name or a checkpoint path) and
    of its network-free ablation."""
    import json

    planners = [
        (UninformedPlanner if v.uninformed else MnpPlanner).from_pretrained(
            model, None, NeuralPlannerOptions.from_fields(seed=seed, **v.options)
        )
        for v in variants
    ]
    mnp = next((p for p in planners if isinstance(p, MnpPlanner)), None) or MnpPlanner.from_pretrained(model)
    planners = [
        UninformedPlanner(p.robot, p.fit, p.options, screen=mnp.model) if v.screened else p
        for v, p in zip(variants, planners)
    ]
    family = get_family(json.loads(mnp.checkpoint.data["dataset"]["summary"])["family"])
    rows: list[list[tuple[bool, int, float, float]]] = [[] for _ in variants]
    for env in tqdm(list(family.indices(split))[:envs], desc="sampling variants", disable=not progress):
        world = make_world(mnp.robot, family.make(env))
        cloud = sample_surface_points(world, seed=np.random.default_rng([seed, env, 1]))
        for q in family_queries(world, queries, seed=np.random.default_rng([seed, env, 2])):
            for planner, out in zip(planners, rows):
                r = planner.plan(PlanningProblem(world, q.start, q.goal, cloud))
                out.append((bool(r), r.stats.edge_checks, r.planning_time, r.length if r else np.nan))
    arrays = [np.array(r, dtype=float) for r in rows]
    common = np.all([np.isfinite(a[:, 3]) for a in arrays], axis=0)
    return [
        SamplingResult(
            v.label,
            float(a[:, 0].mean()),
            float(a[:, 1].mean()),
            float(np.median(a[:, 2])),
            float(a[common, 3].mean()) if common.any() else float("nan"),
        )
        for v, a in zip(variants, arrays)
    ]


@dataclass
class PlanningFuzzResult:
    """Seeded queries planned with certified edge checks, every solved path re-checked at a tenth of the edge
    step with no padding. Attributes: per planner name, queries planned, solved, and solved-but-colliding; and
    each solved-but-colliding path with where it came from (robot, planner, environment, query index, its
    first colliding segment, the path), to replay."""

    queries: dict[str, int] = field(default_factory=dict)
    solved: dict[str, int] = field(default_factory=dict)
    false_solved: dict[str, int] = field(default_factory=dict)
    failures: list[dict] = field(default_factory=list)


def certified_planning_fuzz(
    robot: str,
    planners: list[str],
    envs: int,
    queries_per_env: int,
    *,
    time_limit: float = 0.5,
    seed: int = 0,
    progress: bool = True,
) -> PlanningFuzzResult:
    """Plan ``queries_per_env`` seeded queries in each of the first ``envs`` unseen environments of the
    robot's family with every planner (registry names; the learned ones use the robot's shipped model) on a
    world whose edges are certified, and re-check each solved path against the reference: the same scene, no
    padding, a tenth of the robot's edge step."""

    spec = get_robot(robot)
    family = get_family(spec.default_family)
    seed_ompl(seed)
    out = PlanningFuzzResult()
    made = {}
    for env in tqdm(
        list(family.indices("unseen"))[:envs], desc=f"{robot} certified planning", disable=not progress
    ):
        scene = family.make(env)
        world = make_world(spec, scene, edge_check="certified")
        reference = make_world(
            spec,
            scene,
            edge_step_size=spec.edge_step_size / 10,
            env_collision_padding=0.0,
            self_collision_padding=0.0,
        )
        for name in planners:
            made[name] = make_planner(name, world, seed=seed + env, time_limit=time_limit)
        for k, q in enumerate(
            family_queries(world, queries_per_env, seed=np.random.default_rng([seed, env, 2]))
        ):
            for name, planner in made.items():
                result = planner.plan(q.start, q.goal)
                out.queries[name] = out.queries.get(name, 0) + 1
                if result:
                    out.solved[name] = out.solved.get(name, 0) + 1
                    if not is_feasible(reference, result.path):
                        out.false_solved[name] = out.false_solved.get(name, 0) + 1
                        ok = segment_feasibility(reference, result.path)
                        segment = int(np.flatnonzero(~ok)[0]) if not ok.all() else -1
                        out.failures.append(
                            {
                                "robot": robot,
                                "planner": name,
                                "env": int(env),
                                "query": k,
                                "segment": segment,
                                "path": result.path.tolist(),
                            }
                        )
                        logger.warning(
                            "%s on %s env %d query %d: segment %d of a solved path collides in the reference",
                            name,
                            robot,
                            env,
                            k,
                            segment,
                        )
    return out
