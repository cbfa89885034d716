"""Shipping a trained model: tune its sampling (spread and weight temperature) on seen environments, copy it
into ``robots/``, register it in ``robots/models.yaml``, evaluate it on unseen environments, and write its
model card.

    mnp-drake publish --run runs/point2d_mnp --name point2d [--mpnet-run runs/point2d_mpnet]
"""

from __future__ import annotations

import enum
import json
import logging
import math
import shutil
import tempfile
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import yaml

from mnp_drake.audit import AuditConfig, audit
from mnp_drake.benchmark import BenchmarkConfig, load_records, run_benchmark
from mnp_drake.checkpoint import load_checkpoint, update_checkpoint
from mnp_drake.collision import make_world
from mnp_drake.files import atomic_write_text
from mnp_drake.learned_planners import MnpPlanner, NeuralPlannerOptions, Replanner, UninformedPlanner
from mnp_drake.models import (
    PLANNER_KEYS,
    ModelProfile,
    UninformedSampler,
    installed_robots_dir,
    model_profile,
    pretrained_models,
)
from mnp_drake.ompl_planners import seed_ompl
from mnp_drake.planners import PLANNERS
from mnp_drake.planning import PlanningProblem
from mnp_drake.pointcloud import sample_surface_points
from mnp_drake.queries import family_queries
from mnp_drake.reports import summarize
from mnp_drake.robot import get_robot
from mnp_drake.scenes import get_family
from mnp_drake.training.dataset import load_dataset, make_tuples
from mnp_drake.training.generate import GenerateConfig, generate

logger = logging.getLogger(__name__)

PAPER_DATA = "900 environments x 400 paths (Panda: 10 x 1000)"
SIGMA_SCALES = (1.0, 1.5, 2.0)
"""The sampling spreads tried when a model is published. A mixture that needs its sigmas widened more than
twice to plan has not learned where to go (the first shipped models needed up to 16, a near-uniform
sampler)."""
WEIGHT_TEMPERATURES = (1.0, math.inf)
"""The temperatures on the mixture weights tried with each spread: the learned weights, and equal ones (a
sharp mixture's minor modes are often the free way round an obstacle)."""


class SamplingCost(str, enum.Enum):
    """What the tuner minimizes among the samplings that plan as well as the best
    (:func:`choose_sampling`)."""

    EDGE_CHECKS = "edge_checks"
    """Mean edge checks a query: each one Drake call, whatever its length."""
    CONFIGURATIONS = "configurations"
    """Mean configurations Drake checked a query, along the edges at the edge step and alone: what the checks
    cost, since a fixed-step edge check costs in proportion to its length."""


@dataclass(frozen=True)
class SamplingScore:
    """One sampling on the tuning queries, planned without repair (MNP(Origin) or Uninformed(Origin)) or with
    the repair the model plans with (:attr:`PublishOptions.tune_with_repair`): success rate, mean edge checks
    a query (solved or not), mean path length over the straight-line distance from start to goal, over the
    solved queries (NaN if none), and mean configurations Drake checked a query (solved or not;
    ``PlanStats.configurations``)."""

    success: float
    edge_checks: float
    relative_length: float = float("nan")
    configurations: float = float("nan")

    def cost(self, cost: SamplingCost) -> float:
        return float(getattr(self, cost.value))


@dataclass(frozen=True)
class SamplingChoice:
    """What tuning chose: ``sigma_scale``, ``weight_temperature`` (1 for the network-free sampler, which has
    no mixture weights: ``uninformed``), ``rank_candidates``, and the score of every sampling tried, keyed by
    (scale, temperature, ranked)."""

    sigma_scale: float
    weight_temperature: float
    rank_candidates: bool
    scores: dict[tuple[float, float, bool], SamplingScore]
    uninformed: bool = False

    def recommended(self, prefix: str = "") -> dict:
        """The choice as models.yaml and a checkpoint's ``recommended`` record it (``prefix`` names the
        planner kind: "" for MNP, ``uninformed_`` for its ablation)."""
        fields = {"sigma_scale": self.sigma_scale, "rank_candidates": self.rank_candidates}
        if not self.uninformed:
            fields["weight_temperature"] = self.weight_temperature
        return {prefix + k: v for k, v in fields.items()}

    def describe(self) -> str:
        """The scores for a model card: ``scale/temperature/order: success, edge checks, configurations,
        relative length``."""
        return ", ".join(
            f"{sampling_label(s, t, r)}: {v.success:.2f}, {v.edge_checks:.0f}, {v.configurations:.0f}, "
            f"{v.relative_length:.2f}"
            for (s, t, r), v in self.scores.items()
        )

    def label(self) -> str:
        """The chosen sampling as :meth:`describe` names it."""
        return sampling_label(self.sigma_scale, self.weight_temperature, self.rank_candidates)


def sampling_label(sigma_scale: float, weight_temperature: float, rank_candidates: bool) -> str:
    """``scale/temperature/order``, a sampling's name on a model card."""
    return f"{sigma_scale:g}/{weight_temperature:g}/{'ranked' if rank_candidates else 'sampled'}"


def sampling_score(
    checkpoint: Path | None,
    robot: str,
    family: str,
    envs: list[int],
    queries: int,
    sigma_scale: float,
    seed: int = 0,
    *,
    uninformed=None,
    weight_temperature: float = 1.0,
    rank_candidates: bool = True,
    replanner: str = "none",
    planner_options: dict | None = None,
) -> SamplingScore:
    """MNP with ``sigma_scale``, ``weight_temperature`` and ``rank_candidates`` over ``queries`` queries in
    each of ``envs``, repaired by ``replanner`` (a :class:`~mnp_drake.learned_planners.Replanner` value;
    ``none``: MNP(Origin)); with ``uninformed`` (an UninformedSampler), the network-free ablation's instead.
    ``planner_options``: further :class:`~mnp_drake.learned_planners.NeuralPlannerOptions` the model plans
    with (its ``sampled_passes``, ``shortcut_steps`` and ``check_batch`` in ``robots/models.yaml``), so that
    what is scored is what ships."""

    seed_ompl(
        seed
    )  # the shortcut and the repairs draw on OMPL's process-wide generator: seeded, a tuning run repeats
    ckpt = load_checkpoint(checkpoint) if uninformed is None else None
    fam = get_family(family)
    options = NeuralPlannerOptions.from_fields(
        replanner=Replanner(replanner),
        sigma_scale=sigma_scale,
        weight_temperature=weight_temperature,
        rank_candidates=rank_candidates,
        seed=seed,
        **(planner_options or {}),
    )
    ok, checks, configurations, lengths = [], [], [], []
    for env in envs:
        world = make_world(robot, fam.make(env))
        cloud = sample_surface_points(world, seed=seed)
        if uninformed is not None:
            planner = UninformedPlanner(world.robot, uninformed, options, world=world)
        else:
            planner = MnpPlanner(ckpt, options, world=world)
        for q in family_queries(world, queries, seed=np.random.default_rng([seed, env, 7])):
            result = planner.plan(PlanningProblem(world, q.start, q.goal, cloud))
            ok.append(bool(result))
            checks.append(result.stats.edge_checks)
            configurations.append(result.stats.configurations)
            if result:
                lengths.append(result.length / float(np.linalg.norm(q.goal - q.start)))
    return SamplingScore(
        float(np.mean(ok)),
        float(np.mean(checks)),
        float(np.mean(lengths)) if lengths else float("nan"),
        float(np.mean(configurations)),
    )


def choose_sampling(
    scores: dict[tuple[float, float, bool], SamplingScore],
    success_tolerance: float = 0.0,
    length_tolerance: float = math.inf,
    *,
    uninformed: bool = False,
    cost: SamplingCost = SamplingCost.EDGE_CHECKS,
) -> SamplingChoice:
    """The sampling of least ``cost`` among those whose success is within ``success_tolerance`` (a fraction)
    of the best and whose relative path length is within ``length_tolerance`` (a fraction) of the shortest of
    those; ties go to the smaller scale, then the smaller temperature, then ranked."""
    cost = SamplingCost(cost)
    best = max(v.success for v in scores.values())
    eligible = [k for k, v in scores.items() if v.success >= best - success_tolerance - 1e-12]
    shortest = min(
        (scores[k].relative_length for k in eligible if np.isfinite(scores[k].relative_length)),
        default=math.nan,
    )
    if np.isfinite(shortest):
        eligible = [
            k for k in eligible if scores[k].relative_length <= shortest * (1.0 + length_tolerance) + 1e-12
        ]
    s, t, r = min(eligible, key=lambda k: (scores[k].cost(cost), k[0], k[1], not k[2]))
    return SamplingChoice(s, t, r, scores, uninformed)


def _samplings(scales: tuple[float, ...], temperatures: tuple[float, ...]) -> list[tuple[float, float, bool]]:
    # ranking only changes anything when the spread is widened (NeuralPlannerOptions.rank_candidates)
    return [(s, t, r) for s in scales for t in temperatures for r in ((True, False) if s != 1.0 else (True,))]


def tune_sampling(
    checkpoint: Path | None,
    robot: str,
    family: str,
    envs: list[int],
    queries: int = 10,
    scales: tuple[float, ...] = SIGMA_SCALES,
    temperatures: tuple[float, ...] = WEIGHT_TEMPERATURES,
    *,
    uninformed=None,
    success_tolerance: float = 0.0,
    length_tolerance: float = math.inf,
    cost: SamplingCost = SamplingCost.EDGE_CHECKS,
    replanner: str = "none",
    planner_options: dict | None = None,
) -> SamplingChoice:
    """Tune MNP's ``sigma_scale``, ``weight_temperature`` and ``rank_candidates`` on ``envs`` (seen
    environments) by its success, its path length and its ``cost`` (:func:`choose_sampling`), planned with
    ``replanner`` (``none``: MNP(Origin)) and ``planner_options`` (:func:`sampling_score`); with
    ``uninformed`` (an UninformedSampler), the network-free ablation's scale and order by the same rule (its
    temperature is 1)."""
    temperatures = temperatures if uninformed is None else (1.0,)
    scores = {
        (s, t, r): sampling_score(
            checkpoint,
            robot,
            family,
            envs,
            queries,
            s,
            uninformed=uninformed,
            weight_temperature=t,
            rank_candidates=r,
            replanner=replanner,
            planner_options=planner_options,
        )
        for s, t, r in _samplings(scales, temperatures)
    }
    return choose_sampling(
        scores, success_tolerance, length_tolerance, uninformed=uninformed is not None, cost=cost
    )


def _tuning_rule(options: PublishOptions, entry: dict) -> dict:
    """The keyword arguments of :func:`tune_sampling` that ``options`` set, for a model whose ``models.yaml``
    entry is ``entry`` (empty for a user's robot): its repair is scored where ``tune_with_repair`` asks for
    it, and its other planner fields (:data:`~mnp_drake.models.PLANNER_KEYS`) always, since they change what a
    sampling costs."""
    fields = {
        k: v for k, v in ModelProfile.from_entry(entry, "the model's entry").planner if k != "replanner"
    }
    return dict(
        success_tolerance=options.success_tolerance,
        length_tolerance=options.length_tolerance,
        cost=options.cost,
        replanner=entry.get("replanner", "rrt") if options.tune_with_repair else "none",
        planner_options=fields,
    )


def write_registry(path: Path, models: dict) -> None:
    """Write ``models.yaml`` atomically with ``models``, keeping its comment header."""
    header = "".join(
        line for line in Path(path).read_text().splitlines(keepends=True) if line.startswith("#")
    )
    atomic_write_text(path, header + yaml.safe_dump({"models": models}, sort_keys=False))


@dataclass(frozen=True)
class PublishOptions:
    """Attributes:
    tune_envs: seen environments used to tune the sampling spread.
    eval_envs: unseen environments for the card's numbers.
    queries: queries per environment.
    time_limit: planning budget per query for the card (s).
    success_tolerance: MNP(Origin) success (a fraction of the tuning queries) the tuner gives up for fewer
        edge checks: it picks the sampling with the fewest among those within this of the best...
    length_tolerance: ...and whose mean path length (over the straight-line distance) is within this fraction
        of the shortest of those (fewer edge checks bought with wandering paths are not a better planner).
    cost: what "fewest" counts (:class:`SamplingCost`): edge checks, or the configurations Drake checks along
        them.
    tune_with_repair: score the samplings with the repair the model plans with (its ``replanner`` in
        ``robots/models.yaml``, else RRT: MNP(RRT)), so that the cost counts the queries the repair finishes;
        False scores MNP(Origin), without repair.
    """

    tune_envs: int = 5
    eval_envs: int = 10
    queries: int = 10
    time_limit: float = 1.0
    success_tolerance: float = 0.01
    length_tolerance: float = 0.10
    cost: SamplingCost = SamplingCost.EDGE_CHECKS
    tune_with_repair: bool = False

    def __post_init__(self) -> None:
        try:
            object.__setattr__(self, "cost", SamplingCost(self.cost))
        except ValueError:
            raise ValueError(
                f"cost: expected one of {[c.value for c in SamplingCost]}, got {self.cost!r}"
            ) from None
        if not 0.0 <= self.success_tolerance <= 1.0:
            raise ValueError(
                f"success_tolerance: expected a fraction in [0, 1], got {self.success_tolerance!r}"
            )
        if not self.length_tolerance >= 0.0:
            raise ValueError(f"length_tolerance: expected a fraction >= 0, got {self.length_tolerance!r}")


def publish(
    run: Path,
    name: str,
    robots_dir: Path,
    *,
    mpnet_run: Path | None = None,
    options: PublishOptions = PublishOptions(),
    checkpoint: str = "best.pt",
    uninformed: dict | None = None,
    keep_sampling: bool = False,
) -> Path:
    """Ship ``checkpoint`` of ``run`` (a file in it: ``best.pt``, or an ``epoch_NNN.pt`` that
    ``training.select`` chose) and the best checkpoint of ``mpnet_run`` as model ``name``; returns the card's
    path. ``uninformed``: the network-free Gaussian's ``step`` and ``sigma`` where the checkpoint records none
    (a model given its ablation after training, by :func:`calibrate_uninformed`). ``keep_sampling``: keep the
    sampling ``robots/models.yaml`` ships for the model and its ablation (a shipped model only); the samplings
    are still scored on the tuning queries, and the card says what the rule would have chosen."""

    run = Path(run)
    chosen = run / checkpoint
    if chosen.parent != run or not chosen.is_file():
        raise ValueError(
            f"checkpoint: expected a checkpoint file in {run} (such as best.pt), got {checkpoint!r}"
        )
    ckpt = load_checkpoint(chosen)
    robot = ckpt.robot
    digest_summary = json.loads(ckpt.data["dataset"]["summary"])
    family = digest_summary["family"]
    fam = get_family(family)
    t0 = time.perf_counter()
    tune_envs = list(fam.indices("seen"))[: options.tune_envs]
    spec = get_robot(robot)
    if spec.is_shipped:
        installed = installed_robots_dir().resolve()
        if (
            Path(robots_dir).resolve() != installed
        ):  # the card's benchmark loads the model by name, from there
            raise ValueError(
                "robots_dir: a shipped robot's card is measured on the model loaded by name, which reads the "
                f"installed package's robots folder ({installed}); publish {name!r} there, not into "
                f"{robots_dir}"
            )
    registry_path = Path(robots_dir) / "models.yaml"
    entry = (
        ((yaml.safe_load(registry_path.read_text()) or {}).get("models") or {}).get(name) or {}
        if spec.is_shipped
        else {}
    )
    if keep_sampling and "uninformed" not in entry:
        raise ValueError(
            f"keep_sampling: expected a shipped model with its ablation in {registry_path}, got {name!r}"
        )
    rule = _tuning_rule(options, entry)
    choice = tune_sampling(chosen, robot, family, tune_envs, options.queries, **rule)
    fit = uninformed or ckpt.data.get("uninformed")
    if fit is None:
        raise ValueError(f"run: {chosen} records no uninformed calibration; retrain it with this version")
    fit = {"step": float(fit["step"]), "sigma": float(fit["sigma"])}

    u_choice = tune_sampling(
        None, robot, family, tune_envs, options.queries, uninformed=UninformedSampler(**fit), **rule
    )
    kept_note = u_kept_note = ""
    if keep_sampling:  # what the model and its ablation plan with now, read as the planners read it
        profile = model_profile(name)
        mine, u_mine = profile.sampling, profile.uninformed_sampling
        shipped = replace(
            choice,
            sigma_scale=mine.sigma_scale,
            weight_temperature=mine.weight_temperature,
            rank_candidates=mine.rank_candidates,
        )
        u_shipped = replace(u_choice, sigma_scale=u_mine.sigma_scale, rank_candidates=u_mine.rank_candidates)
        kept_note = (
            f" (kept as shipped; the rule chose {choice.label()})"
            if shipped.label() != choice.label()
            else ""
        )
        u_kept_note = (
            f" (kept as shipped; the rule chose {u_choice.label()})"
            if u_shipped.label() != u_choice.label()
            else ""
        )
        choice, u_choice = shipped, u_shipped
    files = {"mnp": f"mnp_{family}.pt"}
    if spec.is_shipped:  # into robots/ and its registry, loadable by name
        target_dir = Path(robots_dir) / robot
        shutil.copyfile(chosen, target_dir / files["mnp"])
        if mpnet_run is not None:
            files["mpnet"] = f"mpnet_{family}.pt"
            shutil.copyfile(Path(mpnet_run) / "best.pt", target_dir / files["mpnet"])
        elif "mpnet" in entry:  # publishing a new MNP alone keeps the MPNet shipped beside it
            files["mpnet"] = entry["mpnet"]
        # read again after the minutes of tuning: another publish may have written its model meanwhile
        models = (yaml.safe_load(registry_path.read_text()) or {}).get("models") or {}
        kept = {
            k: v for k, v in (models.get(name) or {}).items() if k in PLANNER_KEYS
        }  # chosen by a benchmark, not here
        models[name] = {
            "robot": robot,
            "family": family,
            **files,
            **choice.recommended(),
            "card": f"{robot}/{name}.md",
            "uninformed": {**fit, **u_choice.recommended()},
            **kept,
        }
        write_registry(registry_path, dict(sorted(models.items())))
        model_ref, mpnet_ref = name, name if "mpnet" in files else None
    else:  # a user's robot: the run folder keeps the model, which records its tuned spreads for --model PATH
        target_dir = run
        update_checkpoint(
            chosen, profile={**choice.recommended(), "uninformed": {**fit, **u_choice.recommended()}}
        )
        model_ref, mpnet_ref = (
            str(chosen),
            str(Path(mpnet_run) / "best.pt") if mpnet_run is not None else None,
        )
    planners = ("mnp_origin", "mnp", "uninformed_origin", "uninformed") + (
        ("mpnet_nr", "mpnet_hr") if mpnet_ref is not None else ()
    )
    bench_dir = run / "card_benchmark"
    if (
        mpnet_ref is not None and mpnet_ref != model_ref
    ):  # the benchmark takes one model per robot: MPNet's separately
        planners = planners[:4]
    config = BenchmarkConfig(
        robots=(robot,),
        family=family,
        planners=planners,
        splits=("unseen",),
        envs_per_split=options.eval_envs,
        queries_per_env=options.queries,
        learned_time_limit=options.time_limit,
        models=((spec.name, model_ref),),
        workers=1,
    )
    if bench_dir.exists():
        shutil.rmtree(bench_dir)
    run_benchmark(config, bench_dir, progress=False)
    summary = summarize(load_records(bench_dir / "records.jsonl"))
    history = ckpt.data["history"]
    train_seconds = sum(h["seconds"] for h in history)
    init_from = ckpt.data["train_config"].get("init_from")
    stage = (
        f" (a fine-tuning stage from the weights of `{init_from}`, whose own epochs are not counted here)"
        if init_from
        else ""
    )
    best_nll = "-" if ckpt.data.get("validation_loss") is None else f"{ckpt.data['validation_loss']:.3f}"
    lines = [
        f"# Model card: {name}",
        "",
        f"- Robot `{robot}`, scene family `{family}`; MNP network preset "
        f"`{ckpt.data['train_config']['preset']}` "
        f"({sum(p.numel() for p in ckpt.model.parameters()):,} parameters, "
        f"{ckpt.model.config.num_components} "
        "mixture components).",
        f"- Data: {digest_summary['environments']} environments x about "
        f"{digest_summary['paths'] // max(digest_summary['environments'], 1)} "
        f"expert paths ({digest_summary['paths']} paths; the paper used {PAPER_DATA}); dataset digest "
        f"`{ckpt.data['dataset']['digest'][:12]}`.",
        f"- Training: {len(history)} epochs{stage}, {train_seconds / 60:.1f} min on this machine's CPU; "
        f"`{checkpoint}` is epoch {ckpt.data['epoch']}, "
        f"held-out NLL {best_nll} per tuple (normalized configuration units).",
        f"- Sampling `sigma_scale = {choice.sigma_scale:g}`, `weight_temperature = "
        f"{choice.weight_temperature:g}`, "
        f"`rank_candidates = {choice.rank_candidates}`{kept_note}, tuned on {options.tune_envs} seen "
        f"environments x {options.queries} queries: the "
        f"fewest {options.cost.value.replace('_', ' ')} within {100 * options.success_tolerance:g} points of "
        "the best success "
        f"({'with its ' + rule['replanner'] + ' repair' if rule['replanner'] != 'none' else 'MNP(Origin)'}"
        f"{''.join(f', {k} {v}' for k, v in rule['planner_options'].items())}) and "
        f"{100 * options.length_tolerance:g} % of the shortest paths (by scale/temperature/candidate order: "
        "success, mean edge "
        "checks, mean configurations checked, mean path length over the straight-line distance: "
        + choice.describe()
        + ").",
        f"- On {options.eval_envs} unseen environments x {options.queries} queries, {options.time_limit:g} s "
        "budget:",
        "",
        "| planner | success | median time (s) | mean time (s) |",
        "|---|---|---|---|",
    ]

    for p in planners:
        entry = summary[(spec.name, "unseen", p)]
        lines.append(
            f"| {PLANNERS[p].label} | {entry['success']:.3f} | {entry['median_time']:.4f} | "
            f"{entry['mean_time']:.4f} |"
        )

    report = audit(str(chosen), AuditConfig(envs=options.eval_envs, queries=options.queries), progress=False)
    if target_dir != run:
        shutil.copyfile(run / "loss.png", target_dir / f"{name}_loss.png")
    lines += [
        "",
        "Network-free ablation (Uninformed: the same online planner, a Gaussian one fitted step toward the "
        "target, "
        f"step {fit['step']:.4f} and sigma {fit['sigma']:.4f} in normalized units, fitted to the "
        "training tuples; its spread and order tuned by the same rule: `sigma_scale = "
        f"{u_choice.sigma_scale:g}`, "
        f"`rank_candidates = {u_choice.rank_candidates}`{u_kept_note}: "
        + u_choice.describe()
        + f"). The rows above use each at its {'shipped' if keep_sampling else 'tuned'} sampling.",
        "",
        f"Does the model use the scene? Unseen environments, both samplers at `sigma_scale` 1 "
        f"(`python scripts/ablation.py {f'robots/{robot}/' + files['mnp'] if spec.is_shipped else chosen}`):",
        "",
        *[f"- {line}" for line in report.lines()],
        "",
        f"NLL curve: ![loss]({name + '_loss.png' if target_dir != run else 'loss.png'})",
    ]
    lines += [
        "",
        f"Made by `mnp-drake publish` in {time.perf_counter() - t0:.0f} s; see training/configs for the data "
        "and training configs.",
    ]
    card = target_dir / f"{name}.md"
    atomic_write_text(card, "\n".join(lines) + "\n")
    return card


def refresh(name: str, options: PublishOptions = PublishOptions(), *, keep_sampling: bool = False) -> Path:
    """Publish the shipped model ``name`` again from the checkpoints it ships, with no run folder: re-tune its
    sampling and re-measure its card under the planner fields ``robots/models.yaml`` now gives it (after a
    change of its ``sampled_passes``, say, or of the planner). Its weights, MPNet and NLL curve stay as they
    are; returns the card's path. ``keep_sampling``: re-measure the card at the sampling it ships
    (:func:`publish`)."""

    models = pretrained_models()
    if name not in models:
        raise ValueError(f"name: expected a shipped model ({', '.join(sorted(models))}), got {name!r}")
    entry = models[name]
    robots_dir = installed_robots_dir()
    folder = robots_dir / entry["robot"]
    with tempfile.TemporaryDirectory(prefix=f"refresh_{name}_") as tmp:
        run = Path(tmp)
        shutil.copyfile(folder / entry["mnp"], run / entry["mnp"])
        shutil.copyfile(folder / f"{name}_loss.png", run / "loss.png")
        return publish(
            run,
            name,
            robots_dir,
            options=options,
            checkpoint=entry["mnp"],
            uninformed=entry.get("uninformed"),
            keep_sampling=keep_sampling,
        )


def calibrate_uninformed(
    name: str,
    robots_dir: Path,
    data_dir: Path,
    *,
    envs: int = 20,
    paths_per_env: int = 10,
    options: PublishOptions = PublishOptions(),
) -> dict:
    """Give the shipped model ``name`` its network-free ablation, for a model published before the ablation
    existed: make a small expert dataset of its family's seen environments (the converged expert), fit the
    sampler to its tuples, tune its spread by the rule ``sigma_scale`` is tuned by, and record it in
    ``models.yaml``. Returns the entry."""

    entry = pretrained_models()[name]
    robot, family = entry["robot"], entry["family"]
    fam = get_family(family)
    config = GenerateConfig(
        robot=robot,
        family=family,
        env_start=0,
        env_stop=min(envs, fam.num_seen),
        paths_per_env=paths_per_env,
        envs_per_shard=5,
        workers=1,
        seed=11,
    )
    dataset = load_dataset(generate(config, Path(data_dir) / f"calibration_{name}", progress=False))
    spec = get_robot(robot)
    tuples = make_tuples(dataset, spec.lower_array, spec.upper_array)
    sampler = UninformedSampler.fit(
        *(np.concatenate([getattr(t, k) for t in tuples]) for k in ("current", "goal", "target"))
    )
    choice = tune_sampling(
        None,
        robot,
        family,
        list(fam.indices("seen"))[: options.tune_envs],
        options.queries,
        uninformed=sampler,
        **_tuning_rule(options, entry),
    )
    registry_path = Path(robots_dir) / "models.yaml"
    registry = yaml.safe_load(registry_path.read_text())
    registry["models"][name]["uninformed"] = {
        "step": sampler.step,
        "sigma": sampler.sigma,
        **choice.recommended(),
    }
    write_registry(registry_path, registry["models"])
    return registry["models"][name]["uninformed"]
