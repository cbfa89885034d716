"""The learning's checks: the network-free ablation, the converged-expert stop, the encoder's occupancy
objective and a model whose prediction depends on the scene."""

import numpy as np
import pytest
import torch

from mnp_drake.audit import SamplingVariant, compare_sampling
from mnp_drake.checkpoint import load_checkpoint
from mnp_drake.collision import make_world, recheck_world
from mnp_drake.learned_planners import MnpPlanner, NeuralPlannerOptions, UninformedPlanner, UninformedSampler
from mnp_drake.ompl_planners import BITStar, ConvergenceStop, OmplOptions
from mnp_drake.paths import is_feasible
from mnp_drake.planners import make_planner
from mnp_drake.planning import PlanningProblem, PlanStats
from mnp_drake.pointcloud import obstacle_occupancy
from mnp_drake.queries import family_queries, sample_queries
from mnp_drake.robot import get_robot
from mnp_drake.scenes import Scene, box_obstacle, get_family, make_scene
from mnp_drake.training.dataset import (
    EnvironmentData,
    ExpertDataset,
    label_environments,
    load_dataset,
    make_tuples,
)
from mnp_drake.training.train import TrainConfig, cloud_swap_nll, evaluate_modes, train


def test_convergence_rule_on_cost_histories():
    rule = ConvergenceStop(rel_improvement=0.005, window=0.5, min_time=0.01)
    flat = [(0.002, 10.0), (0.004, 9.99), (0.02, 9.985)]
    assert rule.converged(flat, 0.02)  # 0.05 % better than at 0.01 s
    improving = [(0.002, 10.0), (0.01, 9.0), (0.02, 8.0)]
    assert not rule.converged(improving, 0.02)  # 11 % better than at 0.01 s
    assert not rule.converged([(0.015, 10.0)], 0.02)  # the first solution is younger than the window
    assert not rule.converged(flat, 0.005)  # before min_time
    assert not rule.converged([], 1.0)
    with pytest.raises(ValueError, match="window"):
        ConvergenceStop(window=0.0)


def test_convergence_stop_ends_a_converged_run_and_not_one_still_improving():
    world = make_world("point2d", make_scene("simple2d", 3))
    query = sample_queries(world, 1, seed=4)[0]
    limit = 3.0
    stopped = BITStar(OmplOptions(time_limit=limit, convergence=ConvergenceStop())).plan(
        world_problem(world, query)
    )
    assert stopped and stopped.stats.converged_at < limit
    history = stopped.stats.cost_history
    assert ConvergenceStop().converged(history, stopped.stats.converged_at)
    # a rule that asks for more improvement than any run can give never fires: the run uses its whole budget
    strict = ConvergenceStop(rel_improvement=0.0, window=1.0, min_time=0.0)
    full = BITStar(OmplOptions(time_limit=0.3, convergence=strict)).plan(world_problem(world, query))
    assert full and full.stats.converged_at is None and full.planning_time >= 0.3


def world_problem(world, query):
    from mnp_drake.planning import PlanningProblem

    return PlanningProblem(world, query.start, query.goal)


def test_uninformed_sampler_fit_recovers_step_and_spread():
    rng = np.random.default_rng(0)
    current = rng.uniform(-1, 1, size=(4000, 2))
    goal = current + rng.normal(size=(4000, 2)) * 3.0
    true = UninformedSampler(step=0.2, sigma=0.05)
    target = true.centres(current, goal, true.step) + rng.normal(scale=true.sigma, size=(4000, 2))
    fit = UninformedSampler.fit(current, goal, target)
    assert fit.step == pytest.approx(0.2, rel=0.1) and fit.sigma == pytest.approx(0.05, rel=0.15)
    with pytest.raises(ValueError, match="current, goal, target"):
        UninformedSampler.fit(current[:0], goal[:0], target[:0])


def test_a_tuning_score_with_shortcutting_repeats_in_a_fresh_process(tiny_checkpoint):
    import subprocess
    import sys

    # OMPL's shortcut draws on its process-wide generator, which the tuner seeds: two processes score alike
    script = (
        "import sys; from pathlib import Path; from mnp_drake.training.publish import sampling_score; "
        "print(sampling_score(Path(sys.argv[1]), 'point2d', 'simple2d', [0, 1], 3, 2.0, "
        "rank_candidates=False, "
        "planner_options={'shortcut_steps': 50}))"
    )
    runs = [
        subprocess.run(
            [sys.executable, "-c", script, str(tiny_checkpoint("point2d"))],
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        for _ in range(2)
    ]
    assert "SamplingScore(" in runs[0] and runs[0] == runs[1]


def test_publish_tuning_takes_the_fewest_edge_checks_near_the_best_success_and_the_shortest_paths(
    tiny_checkpoint, tmp_path
):
    import shutil

    from mnp_drake.checkpoint import update_checkpoint
    from mnp_drake.models import model_profile
    from mnp_drake.training.publish import (
        PublishOptions,
        SamplingCost,
        SamplingScore,
        _tuning_rule,
        choose_sampling,
        tune_sampling,
    )

    scores = {
        (1.0, 1.0, True): SamplingScore(0.99, 80.0, 1.20),
        (2.0, 1.0, True): SamplingScore(1.00, 100.0, 1.25),
        (2.0, 1.0, False): SamplingScore(0.99, 50.0, 1.30),
        (2.0, float("inf"), False): SamplingScore(0.99, 20.0, 1.60),
        (1.5, 1.0, False): SamplingScore(0.97, 10.0, 1.10),
    }
    strict = choose_sampling(scores)
    assert (strict.sigma_scale, strict.weight_temperature, strict.rank_candidates) == (2.0, 1.0, True)
    loose = choose_sampling(
        scores, success_tolerance=0.01
    )  # one point given up for a fifth of the edge checks...
    assert (loose.sigma_scale, loose.weight_temperature, loose.rank_candidates) == (2.0, float("inf"), False)
    loose = choose_sampling(
        scores, success_tolerance=0.01, length_tolerance=0.10
    )  # ...but not for paths 33 % longer
    assert (loose.sigma_scale, loose.weight_temperature, loose.rank_candidates) == (2.0, 1.0, False)
    assert loose.recommended() == {"sigma_scale": 2.0, "rank_candidates": False, "weight_temperature": 1.0}
    assert choose_sampling(scores, 0.01, uninformed=True).recommended("uninformed_") == {
        "uninformed_sigma_scale": 2.0,
        "uninformed_rank_candidates": False,
    }  # no mixture weights to record
    # fewer but longer edges: the cheaper sampling by edge count costs Drake more configurations
    by_length = {
        (1.0, 1.0, True): SamplingScore(1.0, 30.0, 1.10, 900.0),
        (2.0, 1.0, False): SamplingScore(1.0, 20.0, 1.15, 1500.0),
    }
    assert choose_sampling(by_length, cost=SamplingCost.EDGE_CHECKS).sigma_scale == 2.0
    assert choose_sampling(by_length, cost=SamplingCost.CONFIGURATIONS).sigma_scale == 1.0
    with pytest.raises(ValueError, match="success_tolerance"):
        PublishOptions(success_tolerance=5.0)
    with pytest.raises(ValueError, match="length_tolerance"):
        PublishOptions(length_tolerance=-0.1)
    # the real tuner plans every sampling it scores; the order only matters with a widened spread
    choice = tune_sampling(
        tiny_checkpoint("point2d"),
        "point2d",
        "simple2d",
        [0],
        queries=2,
        scales=(1.0, 2.0),
        temperatures=(1.0,),
    )
    assert set(choice.scores) == {(1.0, 1.0, True), (2.0, 1.0, True), (2.0, 1.0, False)}
    assert all(
        0.0 <= v.success <= 1.0 and v.configurations > v.edge_checks > 0 for v in choice.scores.values()
    )
    assert all(
        v.relative_length >= 1.0 for v in choice.scores.values() if v.success > 0
    )  # no path beats the straight line
    assert choice.scores[
        (choice.sigma_scale, choice.weight_temperature, choice.rank_candidates)
    ].success == max(v.success for v in choice.scores.values())
    # scored with the repair the model plans with, the same seeded queries: the repair only adds solved
    # queries
    repaired = tune_sampling(
        tiny_checkpoint("point2d"),
        "point2d",
        "simple2d",
        [0],
        queries=2,
        scales=(1.0,),
        temperatures=(1.0,),
        replanner="rrt",
    )
    assert repaired.scores[(1.0, 1.0, True)].success == 1.0 >= choice.scores[(1.0, 1.0, True)].success
    # the model's own planner fields are scored: a second sampled pass only adds solved queries
    passes = tune_sampling(
        tiny_checkpoint("point2d"),
        "point2d",
        "simple2d",
        [0],
        queries=2,
        scales=(2.0,),
        temperatures=(1.0,),
        planner_options={"sampled_passes": 2},
    )
    assert passes.scores[(2.0, 1.0, False)].success >= choice.scores[(2.0, 1.0, False)].success
    rule = _tuning_rule(
        PublishOptions(),
        {"replanner": "rrtconnect", "sampled_passes": 2, "shortcut_steps": 50, "sigma_scale": 2.0},
    )
    assert rule["replanner"] == "none" and rule["planner_options"] == {
        "sampled_passes": 2,
        "shortcut_steps": 50,
    }
    with pytest.raises(ValueError, match="sampled_passes"):
        _tuning_rule(PublishOptions(), {"sampled_passes": "two"})
    with pytest.raises(ValueError):
        PublishOptions(cost="seconds")
    # what a checkpoint records is what the planner options read back; a malformed order is refused by name
    ckpt = tmp_path / "published.pt"
    shutil.copyfile(tiny_checkpoint("point2d"), ckpt)
    update_checkpoint(ckpt, profile=loose.recommended())
    sampling = model_profile(ckpt).options("mnp").sampling
    assert (sampling.sigma_scale, sampling.weight_temperature, sampling.rank_candidates) == (2.0, 1.0, False)
    update_checkpoint(ckpt, profile={"sigma_scale": 2.0, "rank_candidates": "no"})
    with pytest.raises(ValueError, match="rank_candidates"):
        model_profile(ckpt)


def test_uninformed_plans_through_the_registry_and_reports_its_stats(tiny_checkpoint):
    best = tiny_checkpoint("point2d")
    world = make_world("point2d", make_scene("simple2d", 950))
    fine = recheck_world(world)
    planner = make_planner("uninformed", world, model=str(best), time_limit=10.0, seed=3)
    assert isinstance(planner, UninformedPlanner) and planner.name == "Uninformed(RRT)"
    calib = load_checkpoint(best).data["uninformed"]
    assert planner.fit == UninformedSampler(step=calib["step"], sigma=calib["sigma"])
    for q in sample_queries(world, 3, seed=5):
        result = planner.plan(q.start, q.goal)
        assert result, result.status
        np.testing.assert_array_equal(result.path[0], q.start)
        np.testing.assert_array_equal(result.path[-1], q.goal)
        assert is_feasible(fine, result.path)
        assert result.stats.network_calls == 0 and result.stats.collision_checks >= 1
    origin = make_planner("uninformed_origin", world, model=str(best), seed=3)
    assert origin.name == "Uninformed(Origin)"
    assert (
        make_planner("uninformed_rrtconnect", world, model=str(best), seed=3).name == "Uninformed(RRTConnect)"
    )


def test_sampling_variants_plan_the_same_queries(tiny_checkpoint):
    variants = [
        SamplingVariant("MNP, equal weights", {"weight_temperature": float("inf"), "time_limit": 10.0}),
        SamplingVariant(
            "MNP, sampled order", {"sigma_scale": 2.0, "rank_candidates": False, "time_limit": 10.0}
        ),
        SamplingVariant("Uninformed", {"time_limit": 10.0}, uninformed=True),
    ]
    results = compare_sampling(str(tiny_checkpoint("point2d")), variants, envs=1, queries=3, progress=False)
    assert [r.label for r in results] == [v.label for v in variants]
    for r in results:  # RRT repair is complete: every variant solves all three, at some edge checks
        assert r.success == 1.0 and r.edge_checks >= 1 and r.median_time > 0
    world = make_world("point2d", make_scene("simple2d", 900))
    straight = np.mean(
        [
            np.linalg.norm(q.goal - q.start)
            for q in family_queries(world, 3, seed=np.random.default_rng([0, 900, 2]))
        ]
    )
    assert all(r.common_length >= straight - 1e-9 for r in results)  # no path shorter than its straight line


def test_steps_whose_candidates_all_collide_are_counted():
    from mnp_drake.planning import PlanStats

    world = make_world("point2d", Scene((box_obstacle("b", (0.0, 0.0, 0.0), (4.0, 4.0, 1.0)),)))
    planner = UninformedPlanner(
        get_robot("point2d"),
        UninformedSampler(step=0.05, sigma=0.01),
        NeuralPlannerOptions.from_fields(seed=0),
    )
    z, stats = torch.zeros(1, 0), PlanStats()
    planner.steps.steer(world, z, np.array([-10.0, -10.0]), np.array([-10.0, 10.0]), stats)  # open space
    assert stats.steps == 1 and stats.blocked_steps == 0
    inside = planner.steps.steer(
        world, z, np.array([0.0, 0.0]), np.array([10.0, 0.0]), stats
    )  # from inside the block
    assert (stats.steps, stats.blocked_steps) == (2, 1) and inside.shape == (2,)


def test_occupancy_labels_come_from_the_obstacles():
    scene = Scene((box_obstacle("b", (0.0, 0.0, 0.0), (2.0, 2.0, 1.0)),))
    world = make_world("point2d", scene)
    inside = obstacle_occupancy(world, np.array([[0.0, 0.0], [0.9, -0.9], [1.1, 0.0], [5.0, 5.0]]))
    assert inside.tolist() == [True, True, False, False]
    with pytest.raises(ValueError, match="points"):
        obstacle_occupancy(world, np.zeros((3, 3)))


def _wall_cloud(gap_x: float, rng: np.random.Generator, n: int = 300) -> np.ndarray:
    """n points on a wall along y = 0 from x = -15 to 15 with a 4 m gap centred at gap_x."""
    x = rng.uniform(-15, 15, size=2 * n)
    x = x[np.abs(x - gap_x) > 2.0][:n]
    return np.column_stack([x, rng.uniform(-0.5, 0.5, size=len(x))]).astype(np.float32)


def test_a_model_trained_on_two_scene_types_follows_the_cloud(tmp_path):
    # two kinds of scene: the wall's gap on the left (x = -8) or on the right (x = +8); every expert path from
    # below the wall to above it passes through the gap, so the first step's direction depends on the scene
    # only
    rng = np.random.default_rng(0)
    envs = []
    for e in range(16):
        gap = -8.0 if e % 2 == 0 else 8.0
        paths = []
        for _ in range(75):
            start = np.array([rng.uniform(-4, 4), rng.uniform(-12, -6)])
            goal = np.array([rng.uniform(-4, 4), rng.uniform(6, 12)])
            # waypoints spread over the gap as an expert's are: with every path through the same two points
            # the sigmas collapse towards sigma_eps, the NLL has no floor, and its noisy gradients drown the
            # scene
            x = gap + rng.uniform(-1.5, 1.5)
            paths.append(
                np.stack(
                    [
                        start,
                        [x, -1.0 - rng.uniform(0, 1.5)],
                        [x + rng.uniform(-0.75, 0.75), 1.0 + rng.uniform(0, 1.5)],
                        goal,
                    ]
                )
            )
        envs.append(EnvironmentData(e, _wall_cloud(gap, rng), paths))
    dataset = ExpertDataset("point2d", "simple2d", envs, "synthetic")
    # the encoder needs Fourier features of the points: without them its pooled features are those of the
    # cloud's extreme points, the same in both kinds of scene, and the mixture learns both gaps everywhere.
    # Two components, one per gap: with the tiny preset's four, three of six seeds ended in the NLL's
    # scene-blind optimum, the same weight on each gap in every scene, and a fourth missed the margin
    # (docs/learning.md, "Why the encoder collapses")
    config = TrainConfig(
        kind="mnp",
        preset="tiny",
        num_components=2,
        epochs=240,
        envs_per_batch=4,
        tuples_per_env=128,
        learning_rate=3e-3,
        validation_fraction=0.25,
        patience=1000,
        point_frequencies=6,
        threads=1,
    )
    best = train(config, dataset, tmp_path, progress=False)
    assert (tmp_path / "loss.png").is_file()
    planner = MnpPlanner(load_checkpoint(best), NeuralPlannerOptions())
    spec = get_robot("point2d")
    start, goal = np.array([0.0, -9.0]), np.array([0.0, 9.0])
    left_mass = {}
    for gap in (-8.0, 8.0):
        w, mu, _ = planner.mixture(_wall_cloud(gap, np.random.default_rng(7)), start, goal)
        left_mass[gap] = float(w[spec.denormalize(mu)[:, 0] < 0].sum())
    assert left_mass[-8.0] > 0.6 and left_mass[8.0] < 0.4, (
        left_mass
    )  # most of the mass at the gap of the scene given


def test_occupancy_objective_trains_and_is_recorded(tiny_data, tmp_path):
    ds = load_dataset(tiny_data("point2d"))
    config = TrainConfig(
        kind="mnp",
        preset="tiny",
        epochs=3,
        envs_per_batch=2,
        tuples_per_env=32,
        learning_rate=3e-3,
        validation_fraction=0.34,
        occupancy_weight=1.0,
        occupancy_points=256,
        occupancy_batch=64,
        threads=1,
    )
    ckpt = load_checkpoint(train(config, ds, tmp_path, progress=False))
    history = ckpt.data["history"]
    assert all(h["occupancy_bce"] is not None and h["validation_occupancy_bce"] is not None for h in history)
    assert ckpt.model.occupancy is not None
    with torch.inference_mode():  # planning never needs the head, and a checkpoint with it plans as any other
        MnpPlanner(ckpt, NeuralPlannerOptions()).mixture(ds.environments[0].cloud, np.zeros(2), np.ones(2))
    with pytest.raises(ValueError, match="occupancy_weight"):
        TrainConfig(kind="mpnet", occupancy_weight=1.0)


def test_probe_labels_are_the_checkers_and_the_probe_objective_trains(tiny_data, tmp_path):
    ds = load_dataset(tiny_data("point2d"))
    spec = get_robot("point2d")
    envs = make_tuples(ds, spec.lower_array, spec.upper_array)
    label_environments(envs[:1], "point2d", ds.family, seed=0, probes_per_tuple=3)
    t = envs[0]
    assert t.probe_offsets.shape == (len(t.current), 3, 2) and t.probe_labels.shape == (len(t.current), 3)
    world = make_world("point2d", get_family(ds.family).make(t.env))
    probes = spec.denormalize(t.current[:, None, :] + t.probe_offsets).reshape(-1, 2)
    assert np.array_equal(
        t.probe_labels.reshape(-1) == 1, ~world.are_free(probes)
    )  # 1 exactly where the checker says it collides
    assert 0 < t.probe_labels.mean() < 1  # the probes fall on both sides of the obstacles
    config = TrainConfig(
        kind="mnp",
        preset="tiny",
        epochs=3,
        envs_per_batch=2,
        tuples_per_env=32,
        learning_rate=3e-3,
        validation_fraction=0.34,
        probe_weight=1.0,
        probe_per_tuple=2,
        threads=1,
    )
    ckpt = load_checkpoint(train(config, ds, tmp_path, progress=False))
    assert all(
        h["probe_bce"] is not None and h["validation_probe_bce"] is not None for h in ckpt.data["history"]
    )
    assert ckpt.model.probe is not None and ckpt.model.occupancy is None
    with torch.inference_mode():
        MnpPlanner(ckpt, NeuralPlannerOptions()).mixture(ds.environments[0].cloud, np.zeros(2), np.ones(2))
    with pytest.raises(ValueError, match="probe_weight"):
        TrainConfig(kind="mpnet", probe_weight=1.0)


def test_cspace_labels_are_the_checkers_in_one_pass_and_the_cspace_objective_trains(
    tiny_data, tiny_checkpoint, tmp_path
):
    ds = load_dataset(tiny_data("point2d"))
    spec = get_robot("point2d")
    envs = make_tuples(ds, spec.lower_array, spec.upper_array)[:1]
    label_environments(envs, "point2d", ds.family, seed=0, cspace_points=200)
    t = envs[0]
    assert t.cspace_configs.shape == (200, 2) and t.cspace_labels.shape == (200,)
    assert np.all(np.abs(t.cspace_configs) <= 1)  # uniform in the joint limits, normalized
    world = make_world("point2d", get_family(ds.family).make(t.env))
    assert np.array_equal(t.cspace_labels == 1, ~world.are_free(spec.denormalize(t.cspace_configs)))
    assert 0 < t.cspace_labels.mean() < 1
    together = make_tuples(ds, spec.lower_array, spec.upper_array)[
        :1
    ]  # every kind in one pass over one world
    label_environments(
        together, "point2d", ds.family, seed=0, occupancy_points=64, probes_per_tuple=2, cspace_points=200
    )
    alone = make_tuples(ds, spec.lower_array, spec.upper_array)[:1]
    label_environments(alone, "point2d", ds.family, seed=0, occupancy_points=64)
    label_environments(alone, "point2d", ds.family, seed=0, probes_per_tuple=2)
    for name in ("cspace_labels", "occupancy_labels", "probe_labels", "probe_offsets"):
        assert np.array_equal(
            getattr(together[0], name), getattr(alone[0] if name != "cspace_labels" else t, name)
        )
    config = TrainConfig(
        kind="mnp",
        preset="tiny",
        epochs=3,
        envs_per_batch=2,
        tuples_per_env=32,
        learning_rate=3e-3,
        validation_fraction=0.34,
        cspace_weight=1.0,
        cspace_points=128,
        cspace_batch=32,
        threads=1,
    )
    ckpt = load_checkpoint(train(config, ds, tmp_path, progress=False))
    assert all(
        h["cspace_bce"] is not None and h["validation_cspace_bce"] is not None for h in ckpt.data["history"]
    )
    assert ckpt.model.cspace is not None and ckpt.model.probe is None and ckpt.model.occupancy is None
    cloud = ds.environments[0].cloud
    current, goal = spec.denormalize(np.array([-0.8, -0.8])), spec.denormalize(np.array([0.8, 0.8]))
    screened = MnpPlanner(ckpt, NeuralPlannerOptions.from_fields(sigma_scale=4, seed=3))
    plain = screened.with_options(screen_candidates=False)
    assert screened.screens_candidates and not plain.screens_candidates

    def head_logits(q):
        return ckpt.model.cspace(
            screened.encode(cloud), torch.from_numpy(spec.normalize(q).astype(np.float32))[None]
        )[0].numpy()

    y = plain.sample_next(cloud, current, goal, 40)
    # three epochs on two scenes leave the head near its base rate: put its threshold among these candidates
    with torch.inference_mode():
        ckpt.model.cspace.mlp[-1].bias -= float(np.median(head_logits(y)))
        predicted_free = head_logits(y) <= 0
    assert 0 < predicted_free.sum() < 40
    first = screened.with_options(screen_edge_points=0)  # the screen of the candidate configurations alone
    x = first.sample_next(cloud, current, goal, 40)  # the same seed: the same candidates, screened
    assert np.allclose(
        x, y[np.argsort(~predicted_free, kind="stable")]
    )  # predicted free first, each group in sampled order

    def segment_logit(
        a, b, n
    ):  # the head's largest logit at n evenly spaced configurations of each segment a[i] -> b[i] past a[i]
        s = np.arange(1, n + 1)[None, :, None] / n
        pts = a[:, None, :] + s * (b - a)[:, None, :]
        with torch.inference_mode():
            return head_logits(pts.reshape(-1, 2)).reshape(len(a), n).max(axis=1)

    def segment_free(a, b, n):
        return segment_logit(a, b, n) <= 0

    edge_free = segment_free(np.repeat(current[None], 40, axis=0), y, 8)
    link_free = segment_free(y, np.repeat(goal[None], 40, axis=0), 7)  # toward the target, its end left out
    tier = np.where(edge_free & link_free, 0, np.where(edge_free, 1, 2))
    assert len(np.unique(tier)) > 1
    x = screened.sample_next(
        cloud, current, goal, 40
    )  # edge and connection predicted free first, then the edge only
    assert np.allclose(x, y[np.argsort(tier, kind="stable")])
    with (
        torch.inference_mode()
    ):  # the screen comes with the candidates, in sampled order, and gives the same tiers a slice at a time
        unscreened, screen = screened.with_options().sampler.propose(
            screened.encode(cloud), current, goal, 40, False
        )
        assert np.allclose(unscreened, y) and np.array_equal(screen.tiers(0, 40), tier)
        assert np.array_equal(
            np.concatenate([screen.tiers(lo, min(lo + 8, 40)) for lo in range(0, 40, 8)]), tier
        )
    sampler = UninformedSampler(**ckpt.data["uninformed"])
    gaussian = UninformedPlanner(
        spec, sampler, NeuralPlannerOptions.from_fields(sigma_scale=4, seed=3), screen=ckpt.model
    )
    g, g_plain = (
        gaussian.sample_next(cloud, current, goal, 40),
        UninformedPlanner(spec, sampler, NeuralPlannerOptions.from_fields(sigma_scale=4, seed=3)).sample_next(
            cloud, current, goal, 40
        ),
    )
    g_edge, g_link = (
        segment_free(np.repeat(current[None], 40, axis=0), g_plain, 8),
        segment_free(g_plain, np.repeat(goal[None], 40, axis=0), 7),
    )
    g_tier = np.where(g_edge & g_link, 0, np.where(g_edge, 1, 2))
    assert (
        np.allclose(g, g_plain[np.argsort(g_tier, kind="stable")])
        and gaussian.sampler.uses_network
        and "screened" in gaussian.name
    )
    with pytest.raises(ValueError, match="screen"):
        UninformedPlanner(
            spec, sampler, screen=load_checkpoint(tiny_checkpoint("point2d")).model
        )  # a model without the head
    world = make_world("point2d", get_family(ds.family).make(t.env))
    near = current + 0.25 * (goal - current)
    y_near = plain.sample_next(cloud, current, near, 40)
    worst = np.maximum(
        segment_logit(np.repeat(current[None], 40, axis=0), y_near, 8),
        segment_logit(y_near, np.repeat(near[None], 40, axis=0), 7),
    )
    with (
        torch.inference_mode()
    ):  # the threshold among these candidates' edges and connections, so that some are predicted free on both
        ckpt.model.cspace.mlp[-1].bias -= float(np.median(worst))
        likely_free = int(
            (
                screened.with_options()
                .sampler.propose(screened.encode(cloud), current, near, 40, False)[1]
                .tiers(0, 40)
                == 0
            ).sum()
        )
    assert 0 < likely_free < 40
    in_order = screened.with_options().sample_next(
        cloud, current, near, 40
    )  # the same seed: the same candidates, fully screened
    free = world.edges_are_free(np.repeat(current[None], 40, axis=0), in_order)
    calls, check = [], world.edges_are_free
    world.edges_are_free = lambda a, b: (calls.append(b.copy()), check(a, b))[1]
    with torch.inference_mode():  # the first group one per Drake call, then batches, up to the first free one
        step = screened.with_options().steps.steer(world, screened.encode(cloud), current, near, PlanStats())
    del world.edges_are_free
    starts = list(range(likely_free)) + list(range(likely_free, 40, screened.options.steps.check_batch))
    first_free = int(np.flatnonzero(free)[0]) if free.any() else 39
    expected = [in_order[s:e] for s, e in zip(starts, starts[1:] + [40]) if s <= first_free]
    assert len(calls) == len(expected) and all(np.allclose(a, b) for a, b in zip(calls, expected))
    assert np.allclose(step, in_order[first_free] if free.any() else in_order[0])
    query = family_queries(world, 1, seed=np.random.default_rng(5))[0]
    for planner in (screened, gaussian):  # both with RRT repair: complete
        result = planner.plan(PlanningProblem(world, query.start, query.goal, cloud))
        assert (
            result and np.allclose(result.path[0], query.start) and np.allclose(result.path[-1], query.goal)
        )
        assert is_feasible(recheck_world(world), result.path)
    swap = cloud_swap_nll(
        tmp_path / "best.pt", ds
    )  # the head's cross-entropy with own and swapped clouds, on fresh labels
    assert swap.cspace_own is not None and swap.cspace_swapped is not None and 0 < swap.cspace_base_rate < 1
    with pytest.raises(ValueError, match="cspace_weight"):
        TrainConfig(kind="mpnet", cspace_weight=1.0)
    with pytest.raises(ValueError, match="screen_edge_points"):
        NeuralPlannerOptions.from_fields(screen_edge_points=-1)


def test_the_mode_objective_moves_modes_off_what_the_head_predicts_colliding_and_leaves_the_head_alone():
    from mnp_drake.networks import MNPModel, mnp_config

    class RightHalfCollides(
        torch.nn.Module
    ):  # a configuration-space head: collides where the first coordinate > 0
        def __init__(self) -> None:
            super().__init__()
            self.scale = torch.nn.Parameter(torch.tensor(40.0))

        def forward(self, z: torch.Tensor, configs: torch.Tensor) -> torch.Tensor:
            return self.scale * configs[..., 0] + 0.0 * z.sum(dim=1, keepdim=True)

    model = MNPModel(mnp_config("tiny", dim=2, workspace_dim=2, cloud_scale=20.0))
    model.cspace = RightHalfCollides()
    z = torch.randn(1, model.config.latent_dim, requires_grad=True)
    current = torch.tensor([[-0.5, 0.0]])
    means = torch.tensor(
        [[[0.5, 0.0], [-0.9, 0.3], [-0.2, -0.4], [0.02, 0.8]]], requires_grad=True
    )  # edges 1 and 4 cross x = 0
    log_w = torch.log(torch.tensor([[0.4, 0.3, 0.2, 0.1]])).requires_grad_()
    value = model.colliding_mode_weight(z, current, log_w, means, edge_points=8)
    expected = 0.4 * 1.0 + 0.1 * float(
        torch.sigmoid(torch.tensor(40.0 * 0.02))
    )  # mode 1 deep in, mode 4 just across
    assert value.shape == (1,) and float(value.detach()) == pytest.approx(expected, abs=2e-3)
    value.sum().backward()
    assert (
        model.cspace.scale.grad is None and z.grad is None
    )  # the head and the latent are left to their own objectives
    assert (
        log_w.grad[0, 0] > 0.3 and log_w.grad[0, 3] > 0 and torch.all(log_w.grad[0, 1:3].abs() < 1e-3)
    )  # weight off the colliding modes
    assert means.grad[0, 3, 0] > 0  # and the mode near the boundary moved back across it
    assert torch.all(means.grad[0, 1:3].abs() < 1e-2)
    assert (
        abs(float(means.grad[0, 0, 0])) < 1e-6
    )  # the probability saturates deep inside: that mode only loses weight
    deep = means.detach().clone().requires_grad_()
    model.colliding_mode_weight(
        z, current, log_w.detach(), deep, edge_points=8, cross_entropy=True
    ).sum().backward()
    assert deep.grad[0, 0, 0] > 1.0  # -log P(free) still pushes the deep mode out
    held, moved = log_w.detach().clone().requires_grad_(), means.detach().clone().requires_grad_()
    fixed = model.colliding_mode_weight(
        z, current, held, moved, edge_points=8, cross_entropy=True, means_only=True
    )
    assert float(fixed.detach()) == pytest.approx(
        float(
            model.colliding_mode_weight(z, current, log_w, means, edge_points=8, cross_entropy=True).detach()
        )
    )
    fixed.sum().backward()
    assert held.grad is None  # means_only: the weights are the NLL's alone
    assert (
        moved.grad[0, 0, 0] > 1.0 and moved.grad[0, 3, 0] > 0
    )  # both colliding modes pushed back across x = 0
    with pytest.raises(ValueError, match="mode_weight"):
        TrainConfig(kind="mnp", mode_weight=1.0)  # without the configuration-space head to ask


def test_the_mode_objective_trains_and_is_recorded(tiny_data, tmp_path):
    ds = load_dataset(tiny_data("point2d"))
    config = TrainConfig(
        kind="mnp",
        preset="tiny",
        epochs=3,
        envs_per_batch=2,
        tuples_per_env=32,
        learning_rate=3e-3,
        validation_fraction=0.34,
        cspace_weight=1.0,
        cspace_points=128,
        cspace_batch=32,
        mode_weight=1.0,
        mode_batch=16,
        patience=10,
        threads=1,
    )
    best = load_checkpoint(train(config, ds, tmp_path, progress=False))
    history = load_checkpoint(tmp_path / "last.pt").data["history"]
    assert len(history) == 3 and all(0.0 <= h["colliding_mode_weight"] <= 1.0 for h in history)
    assert best.data["train_config"]["mode_weight"] == 1.0
    # best.pt is the epoch of the lowest held-out objective the planning net trains on: NLL + mode_weight x
    # modes
    scores = [h["validation"] + config.mode_weight * h["validation_colliding_mode_weight"] for h in history]
    assert best.data["epoch"] == int(np.argmin(scores))
    spec = get_robot("point2d")
    _, held_out = ds.split(config.validation_fraction, config.seed)
    envs = make_tuples(held_out, spec.lower_array, spec.upper_array)
    label_environments(envs, ds.robot, ds.family, seed=config.seed, cspace_points=config.cspace_points)
    recorded = history[best.data["epoch"]]["validation_colliding_mode_weight"]
    assert evaluate_modes(
        best.model, envs, config.mode_edge_points, config.mode_cross_entropy
    ) == pytest.approx(recorded, rel=1e-5)


def test_the_mode_objective_at_the_sigma_points_is_what_trains_and_is_recorded(tiny_data, tmp_path):
    ds = load_dataset(tiny_data("point2d"))
    base = dict(
        kind="mnp",
        preset="tiny",
        epochs=1,
        envs_per_batch=2,
        tuples_per_env=32,
        learning_rate=3e-3,
        validation_fraction=0.34,
        cspace_weight=1.0,
        cspace_points=128,
        cspace_batch=32,
        mode_weight=1.0,
        mode_batch=16,
        threads=1,
    )
    runs = {
        sigma: load_checkpoint(
            train(TrainConfig(**base, mode_sigma_points=sigma), ds, tmp_path / str(sigma), progress=False)
        )
        for sigma in (False, True)
    }
    plain, spread = (runs[s].model.state_dict() for s in (False, True))
    assert any(
        not torch.allclose(plain[name], spread[name]) for name in plain
    )  # the same seed and batches: the objective differs
    spec = get_robot("point2d")
    envs = make_tuples(ds.split(0.34, 0)[1], spec.lower_array, spec.upper_array)
    label_environments(envs, ds.robot, ds.family, seed=0, cspace_points=128)
    recorded = runs[True].data["history"][0]["validation_colliding_mode_weight"]
    trained = runs[True].data["train_config"]
    scored = {
        s: evaluate_modes(
            runs[True].model, envs, trained["mode_edge_points"], trained["mode_cross_entropy"], sigma_points=s
        )
        for s in (False, True)
    }
    assert scored[True] == pytest.approx(recorded, rel=1e-5) and scored[False] != pytest.approx(
        recorded, rel=1e-3
    )
