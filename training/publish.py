"""Shipping a trained model: tune its sampling (spread and weight temperature) on seen environments, copy it into
``robots/``, register it in ``robots/models.yaml``, evaluate it on unseen environments, and write its model card.

    mnp-drake publish --run runs/point2d_mnp --name point2d [--mpnet-run runs/point2d_mpnet]
"""

from __future__ import annotations

import json
import logging
import math
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from mnp_drake.checkpoint import load_checkpoint, update_checkpoint
from mnp_drake.files import atomic_write_text
from mnp_drake.robot import get_robot

logger = logging.getLogger(__name__)

PAPER_DATA = "900 environments x 400 paths (Panda: 10 x 1000)"
SIGMA_SCALES = (1.0, 1.5, 2.0)
"""The sampling spreads tried when a model is published. A mixture that needs its sigmas widened more than
twice to plan has not learned where to go (the first shipped models needed up to 16, a near-uniform sampler)."""
WEIGHT_TEMPERATURES = (1.0, math.inf)
"""The temperatures on the mixture weights tried with each spread: the learned weights, and equal ones (a sharp
mixture's minor modes are often the free way round an obstacle)."""


def origin_success(checkpoint: Path | None, robot: str, family: str, envs: list[int], queries: int, sigma_scale: float, seed: int = 0,
                   *, uninformed=None, weight_temperature: float = 1.0) -> float:
    """MNP(Origin) success rate with ``sigma_scale`` (and ``weight_temperature``) over ``queries`` queries in
    each of ``envs``; with ``uninformed`` (an UninformedSampler), the network-free ablation's (Uninformed(Origin))
    instead."""
    from mnp_drake.collision import make_world
    from mnp_drake.learned_planners import MnpPlanner, NeuralPlannerOptions, Replanner, UninformedPlanner
    from mnp_drake.planning import PlanningProblem
    from mnp_drake.pointcloud import sample_surface_points
    from mnp_drake.queries import family_queries
    from mnp_drake.scenes import get_family

    ckpt = load_checkpoint(checkpoint) if uninformed is None else None
    fam = get_family(family)
    options = NeuralPlannerOptions(replanner=Replanner.NONE, sigma_scale=sigma_scale, weight_temperature=weight_temperature, seed=seed)
    ok = []
    for env in envs:
        world = make_world(robot, fam.make(env))
        cloud = sample_surface_points(world, seed=seed)
        if uninformed is not None:
            planner = UninformedPlanner(world.robot, uninformed, options, world=world)
        else:
            planner = MnpPlanner(ckpt, options, world=world)
        for q in family_queries(world, queries, seed=np.random.default_rng([seed, env, 7])):
            ok.append(bool(planner.plan(PlanningProblem(world, q.start, q.goal, cloud))))
    return float(np.mean(ok))


def tune_sigma_scale(checkpoint: Path | None, robot: str, family: str, envs: list[int], queries: int = 10, scales: tuple[float, ...] = SIGMA_SCALES,
                     *, uninformed=None) -> tuple[float, dict[float, float]]:
    """The scale with the best MNP(Origin) success on ``envs`` (seen environments; ties go to the smaller); with
    ``uninformed`` (an UninformedSampler), the network-free ablation's, by the same rule."""
    scores = {s: origin_success(checkpoint, robot, family, envs, queries, s, uninformed=uninformed) for s in scales}
    best = max(scales, key=lambda s: (scores[s], -s))
    return best, scores


def tune_sampling(checkpoint: Path, robot: str, family: str, envs: list[int], queries: int = 10, scales: tuple[float, ...] = SIGMA_SCALES,
                  temperatures: tuple[float, ...] = WEIGHT_TEMPERATURES) -> tuple[float, float, dict[tuple[float, float], float]]:
    """MNP's ``sigma_scale`` and ``weight_temperature`` with the best MNP(Origin) success on ``envs`` (seen
    environments; ties go to the smaller scale, then the smaller temperature), and the success of each pair."""
    scores = {(s, t): origin_success(checkpoint, robot, family, envs, queries, s, weight_temperature=t) for s in scales for t in temperatures}
    best = max(scores, key=lambda st: (scores[st], -st[0], -st[1]))
    return best[0], best[1], scores


def write_registry(path: Path, models: dict) -> None:
    """Write ``models.yaml`` atomically with ``models``, keeping its comment header."""
    header = "".join(line for line in Path(path).read_text().splitlines(keepends=True) if line.startswith("#"))
    atomic_write_text(path, header + yaml.safe_dump({"models": models}, sort_keys=False))


@dataclass(frozen=True)
class PublishOptions:
    """Attributes:
        tune_envs: seen environments used to tune the sampling spread.
        eval_envs: unseen environments for the card's numbers.
        queries: queries per environment.
        time_limit: planning budget per query for the card (s).
    """

    tune_envs: int = 5
    eval_envs: int = 10
    queries: int = 10
    time_limit: float = 1.0


def publish(run: Path, name: str, robots_dir: Path, *, mpnet_run: Path | None = None, options: PublishOptions = PublishOptions()) -> Path:
    """Ship the best checkpoint of ``run`` (and of ``mpnet_run``) as model ``name``; returns the card's path."""
    from mnp_drake.benchmark import BenchmarkConfig, load_records, run_benchmark
    from mnp_drake.reports import summarize
    from mnp_drake.scenes import get_family

    run = Path(run)
    best = run / "best.pt"
    ckpt = load_checkpoint(best)
    robot = ckpt.robot
    digest_summary = json.loads(ckpt.data["dataset"]["summary"])
    family = digest_summary["family"]
    fam = get_family(family)
    t0 = time.perf_counter()
    tune_envs = list(fam.indices("seen"))[: options.tune_envs]
    sigma, temperature, scores = tune_sampling(best, robot, family, tune_envs, options.queries)
    if "uninformed" not in ckpt.data:
        raise ValueError(f"run: {best} records no uninformed calibration; retrain it with this version")
    from mnp_drake.learned_planners import UninformedSampler

    u_sigma, u_scores = tune_sigma_scale(None, robot, family, tune_envs, options.queries, uninformed=UninformedSampler(**ckpt.data["uninformed"]))
    spec = get_robot(robot)
    files = {"mnp": f"mnp_{family}.pt"}
    if spec.is_shipped:  # into robots/ and its registry, loadable by name
        target_dir = Path(robots_dir) / robot
        shutil.copyfile(best, target_dir / files["mnp"])
        if mpnet_run is not None:
            files["mpnet"] = f"mpnet_{family}.pt"
            shutil.copyfile(Path(mpnet_run) / "best.pt", target_dir / files["mpnet"])
        registry_path = Path(robots_dir) / "models.yaml"
        registry = yaml.safe_load(registry_path.read_text()) or {}
        models = registry.get("models") or {}
        kept = {k: v for k, v in (models.get(name) or {}).items() if k == "replanner"}  # chosen by a benchmark, not here
        models[name] = {"robot": robot, "family": family, **files, "sigma_scale": sigma, "weight_temperature": temperature, "card": f"{robot}/{name}.md",
                        "uninformed": {**ckpt.data["uninformed"], "sigma_scale": u_sigma}, **kept}
        registry["models"] = dict(sorted(models.items()))
        write_registry(registry_path, registry["models"])
        model_ref, mpnet_ref = name, name
    else:  # a user's robot: the run folder keeps the model, which records its tuned spreads for --model PATH
        target_dir = run
        update_checkpoint(best, recommended={"sigma_scale": sigma, "weight_temperature": temperature, "uninformed_sigma_scale": u_sigma})
        model_ref, mpnet_ref = str(best), str(Path(mpnet_run) / "best.pt") if mpnet_run is not None else None
    planners = ("mnp_origin", "mnp", "uninformed_origin", "uninformed") + (("mpnet_nr", "mpnet_hr") if mpnet_run is not None else ())
    bench_dir = run / "card_benchmark"
    if mpnet_ref is not None and mpnet_ref != model_ref:  # the benchmark takes one model per robot: MPNet's separately
        planners = planners[:4]
    config = BenchmarkConfig(robots=(robot,), family=family, planners=planners, splits=("unseen",), envs_per_split=options.eval_envs,
                             queries_per_env=options.queries, learned_time_limit=options.time_limit, models=((spec.name, model_ref),), workers=1)
    if bench_dir.exists():
        shutil.rmtree(bench_dir)
    run_benchmark(config, bench_dir, progress=False)
    summary = summarize(load_records(bench_dir / "records.jsonl"))
    history = ckpt.data["history"]
    train_seconds = sum(h["seconds"] for h in history)
    lines = [
        f"# Model card: {name}",
        "",
        f"- Robot `{robot}`, scene family `{family}`; MNP network preset `{ckpt.data['train_config']['preset']}` "
        f"({sum(p.numel() for p in ckpt.model.parameters()):,} parameters, {ckpt.model.config.num_components} mixture components).",
        f"- Data: {digest_summary['environments']} environments x about {digest_summary['paths'] // max(digest_summary['environments'], 1)} "
        f"expert paths ({digest_summary['paths']} paths; the paper used {PAPER_DATA}); dataset digest `{ckpt.data['dataset']['digest'][:12]}`.",
        f"- Training: {len(history)} epochs, {train_seconds / 60:.1f} min on this machine's CPU; best held-out NLL "
        f"{min(h['validation'] for h in history if h['validation'] is not None):.3f} per tuple (normalized configuration units).",
        f"- Sampling `sigma_scale = {sigma:g}`, `weight_temperature = {temperature:g}`, tuned on {options.tune_envs} seen environments "
        "(MNP(Origin) success by scale and temperature: " + ", ".join(f"{s:g}/{t:g}: {v:.2f}" for (s, t), v in scores.items()) + ").",
        f"- On {options.eval_envs} unseen environments x {options.queries} queries, {options.time_limit:g} s budget:",
        "",
        "| planner | success | median time (s) | mean time (s) |",
        "|---|---|---|---|",
    ]
    from mnp_drake.planners import PLANNERS

    for p in planners:
        entry = summary[(spec.name, "unseen", p)]
        lines.append(f"| {PLANNERS[p].label} | {entry['success']:.3f} | {entry['median_time']:.4f} | {entry['mean_time']:.4f} |")
    from mnp_drake.audit import AuditConfig, audit

    report = audit(str(best), AuditConfig(envs=options.eval_envs, queries=options.queries), progress=False)
    if target_dir != run:
        shutil.copyfile(run / "loss.png", target_dir / f"{name}_loss.png")
    lines += [
        "",
        f"Network-free ablation (Uninformed: the same online planner, a Gaussian one fitted step toward the target, "
        f"step {ckpt.data['uninformed']['step']:.4f} and sigma {ckpt.data['uninformed']['sigma']:.4f} in normalized units, fitted to the "
        f"training tuples; its spread tuned by the same rule: `sigma_scale = {u_sigma:g}`, success by scale: "
        + ", ".join(f"{k:g}: {v:.2f}" for k, v in u_scores.items()) + "). The rows above use each at its tuned scale.",
        "",
        f"Does the model use the scene? Unseen environments, both samplers at `sigma_scale` 1 "
        f"(`python scripts/ablation.py {f'robots/{robot}/' + files['mnp'] if spec.is_shipped else best}`):",
        "",
        *[f"- {line}" for line in report.lines()],
        "",
        f"NLL curve: ![loss]({name + '_loss.png' if target_dir != run else 'loss.png'})",
    ]
    lines += ["", f"Made by `mnp-drake publish` in {time.perf_counter() - t0:.0f} s; see training/configs for the data and training configs."]
    card = target_dir / f"{name}.md"
    atomic_write_text(card, "\n".join(lines) + "\n")
    return card


def calibrate_uninformed(name: str, robots_dir: Path, data_dir: Path, *, envs: int = 20, paths_per_env: int = 10, options: PublishOptions = PublishOptions()) -> dict:
    """Give the shipped model ``name`` its network-free ablation, for a model published before the ablation
    existed: make a small expert dataset of its family's seen environments (the converged expert), fit the
    sampler to its tuples, tune its spread by the rule ``sigma_scale`` is tuned by, and record it in
    ``models.yaml``. Returns the entry."""
    from mnp_drake.learned_planners import UninformedSampler
    from mnp_drake.models import pretrained_models
    from mnp_drake.robot import get_robot
    from mnp_drake.scenes import get_family
    from mnp_drake.training.dataset import load_dataset, make_tuples
    from mnp_drake.training.generate import GenerateConfig, generate

    entry = pretrained_models()[name]
    robot, family = entry["robot"], entry["family"]
    fam = get_family(family)
    config = GenerateConfig(robot=robot, family=family, env_start=0, env_stop=min(envs, fam.num_seen), paths_per_env=paths_per_env,
                            envs_per_shard=5, workers=1, seed=11)
    dataset = load_dataset(generate(config, Path(data_dir) / f"calibration_{name}", progress=False))
    spec = get_robot(robot)
    tuples = make_tuples(dataset, spec.lower_array, spec.upper_array)
    sampler = UninformedSampler.fit(*(np.concatenate([getattr(t, k) for t in tuples]) for k in ("current", "goal", "target")))
    scale, _ = tune_sigma_scale(None, robot, family, list(fam.indices("seen"))[: options.tune_envs], options.queries, uninformed=sampler)
    registry_path = Path(robots_dir) / "models.yaml"
    registry = yaml.safe_load(registry_path.read_text())
    registry["models"][name]["uninformed"] = {"step": sampler.step, "sigma": sampler.sigma, "sigma_scale": scale}
    write_registry(registry_path, registry["models"])
    return registry["models"][name]["uninformed"]
