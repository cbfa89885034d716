from dataclasses import replace

import numpy as np
import pytest
from pydrake.planning import RobotDiagramBuilder, SceneGraphCollisionChecker
from pydrake.trajectories import PiecewisePolynomial

from mnp_drake.checkpoint import Checkpoint, load_checkpoint
from mnp_drake.collision import add_obstacles, make_world, recheck_world
from mnp_drake.learned_planners import (
    MnpPlanner,
    MPNetPlanner,
    NeuralPlannerOptions,
    Replanner,
    pretrained_options,
)
from mnp_drake.networks import MNPModel, mnp_config
from mnp_drake.paths import is_feasible
from mnp_drake.planning import PlanStatus
from mnp_drake.queries import sample_queries
from mnp_drake.robot import available_robots, get_robot
from mnp_drake.scenes import Scene, box_obstacle, make_scene

UNSEEN = {"simple2d": 950, "complex3d": 950, "panda_cubes": 15}


def unseen_world(robot):
    family = get_robot(robot).default_family
    return make_world(robot, make_scene(family, UNSEEN[family]))


@pytest.mark.parametrize("robot", sorted(available_robots()))
def test_mnp_rrt_solves_every_robot_and_rechecks_free(robot, tiny_checkpoint):
    ckpt = load_checkpoint(tiny_checkpoint(robot), robot=get_robot(robot))
    world = unseen_world(robot)
    fine = recheck_world(world)
    # sigma_scale > 1: the ranked first pass, and the sampled-order second pass where it does not connect
    planner = MnpPlanner(
        ckpt, NeuralPlannerOptions.from_fields(time_limit=10.0, seed=1, sigma_scale=4.0), world=world
    )
    for q in sample_queries(world, 2, seed=2):
        result = planner.plan(q.start, q.goal)
        assert result, result.status
        np.testing.assert_array_equal(result.path[0], q.start)
        np.testing.assert_array_equal(result.path[-1], q.goal)
        assert is_feasible(fine, result.path)
        assert result.stats.network_calls >= 1 and result.stats.collision_checks >= 1
        trajectory = result.trajectory  # timed: starts at rest at the start, ends at rest at the goal
        assert isinstance(trajectory, PiecewisePolynomial) and trajectory.end_time() > 0
        np.testing.assert_allclose(trajectory.value(0.0).ravel(), q.start, atol=1e-9)
        np.testing.assert_allclose(trajectory.value(trajectory.end_time()).ravel(), q.goal, atol=1e-9)
        for t in (0.0, trajectory.end_time()):
            assert np.linalg.norm(trajectory.EvalDerivative(t, 1)) < 1e-9
        ts = np.linspace(0.0, trajectory.end_time(), 500)
        speed = np.abs(trajectory.MakeDerivative(1).vector_values(ts))
        assert np.all(speed <= np.asarray(world.robot.velocity_limits)[:, None] * (1 + 1e-6))
        assert isinstance(result.path_trajectory, PiecewisePolynomial)
        assert result.path_trajectory.end_time() == pytest.approx(result.length)
        assert result.planner == "MNP(RRT)"


def _untrained(robot, seed=0):
    import torch

    torch.manual_seed(seed)
    spec = get_robot(robot)
    model = MNPModel(
        mnp_config("tiny", dim=spec.dim, workspace_dim=spec.workspace_dim, cloud_scale=20.0)
    ).eval()
    return Checkpoint("mnp", robot, model, spec.lower_array, spec.upper_array, {})


def test_mnp_origin_reports_infeasible_paths_as_a_status():
    world = unseen_world("link3")
    origin = MnpPlanner(
        _untrained("link3"),
        NeuralPlannerOptions.from_fields(replanner=Replanner.NONE, max_iterations=2),
        world=world,
    )
    statuses = []
    for q in sample_queries(world, 6, seed=0):
        result = origin.plan(q.start, q.goal)
        statuses.append(result.status)
        if result:
            assert is_feasible(world, result.path)
        else:
            assert result.status is PlanStatus.INFEASIBLE_PATH and not is_feasible(world, result.path)
    assert PlanStatus.INFEASIBLE_PATH in statuses
    fine = recheck_world(world)
    for replanner in (
        Replanner.RRT,
        Replanner.RRT_CONNECT,
        Replanner.BKPIECE,
        Replanner.LBKPIECE,
    ):  # an untrained network: the repair does the work
        repaired = origin.with_options(replanner=replanner, time_limit=10.0)
        replanned = 0
        for q in sample_queries(world, 3, seed=0):
            result = repaired.plan(q.start, q.goal)
            assert result, result.status
            assert (
                is_feasible(fine, result.path)
                and np.array_equal(result.path[0], q.start)
                and np.array_equal(result.path[-1], q.goal)
            )
            replanned += result.stats.replanned_segments
        assert replanned >= 1
    assert repaired.name == "MNP(LBKPIECE)" and origin.name == "MNP(Origin)"
    with pytest.raises(ValueError, match="neural_replan_attempts"):
        NeuralPlannerOptions.from_fields(neural_replan_attempts=-1)


def test_shortcutting_never_lengthens_a_path_and_it_still_rechecks_free(tiny_checkpoint):
    ckpt = load_checkpoint(tiny_checkpoint("link3"), robot=get_robot("link3"))
    world = unseen_world("link3")
    fine = recheck_world(world)
    plain = MnpPlanner(
        ckpt,
        NeuralPlannerOptions.from_fields(time_limit=10.0, seed=3, sigma_scale=2.0, replanner=Replanner.NONE),
        world=world,
    )
    shortened = plain.with_options(shortcut_steps=50)
    compared = 0
    for q in sample_queries(world, 4, seed=6):
        a, b = plain.plan(q.start, q.goal), shortened.plan(q.start, q.goal)
        assert bool(a) == bool(b)  # the same seeded search; shortcutting only follows a solution
        if b:
            assert (
                np.array_equal(b.path[0], q.start)
                and np.array_equal(b.path[-1], q.goal)
                and is_feasible(fine, b.path)
            )
            assert b.length <= a.length + 1e-9 and b.stats.edge_checks >= a.stats.edge_checks
            # the shortcutting's own checks are all the two runs differ by
            assert a.stats.shortcut_edge_checks == 0
            assert b.stats.shortcut_edge_checks == b.stats.edge_checks - a.stats.edge_checks > 0
            compared += 1
    assert compared >= 1
    with pytest.raises(ValueError, match="shortcut_steps"):
        NeuralPlannerOptions.from_fields(shortcut_steps=-1)


def test_a_second_sampled_pass_only_adds_solutions():
    world = unseen_world("link3")
    base = MnpPlanner(
        _untrained("link3"),
        NeuralPlannerOptions.from_fields(
            replanner=Replanner.NONE, max_iterations=2, sigma_scale=2.0, rank_candidates=False
        ),
        world=world,
    )
    rescued = 0
    for i, q in enumerate(
        sample_queries(world, 8, seed=1)
    ):  # fresh planners, one seed a query: the same first pass
        a = base.with_options(seed=i).plan(q.start, q.goal)
        b = base.with_options(seed=i, sampled_passes=2).plan(q.start, q.goal)
        assert bool(b) or not a  # the first pass is the same seeded pass
        assert b.stats.passes == (1 if a else 2)  # a second pass only where the first found no free path
        assert b.stats.steps >= a.stats.steps
        rescued += bool(b) and not a
    assert rescued >= 1
    with pytest.raises(ValueError, match="sampled_passes"):
        NeuralPlannerOptions.from_fields(sampled_passes=0)


def test_trees_that_connect_through_a_colliding_step_get_another_pass():
    # one candidate a step: a step whose candidate collides keeps it, and the trees may still connect through
    # it
    world = unseen_world("point2d")
    base = MnpPlanner(
        _untrained("point2d"),
        NeuralPlannerOptions.from_fields(
            replanner=Replanner.NONE, max_iterations=6, max_samples=1, sigma_scale=2.0, rank_candidates=False
        ),
        world=world,
    )
    fine = recheck_world(world)
    retried = 0
    for i, q in enumerate(sample_queries(world, 12, seed=3)):
        a = base.with_options(seed=i).plan(q.start, q.goal)
        b = base.with_options(seed=i, sampled_passes=4).plan(q.start, q.goal)
        assert a.stats.passes == 1
        if a:
            assert b and b.stats.passes == 1 and np.array_equal(a.path, b.path)  # the same seeded first pass
        elif a.stats.connected and a.stats.blocked_steps:
            assert a.status is PlanStatus.INFEASIBLE_PATH and not is_feasible(world, a.path)
            assert b.stats.passes > 1  # connected, yet not free: not the end of the search
            retried += 1
        if b:
            assert is_feasible(fine, b.path)
        else:
            assert b.stats.passes == 4
    assert retried >= 1


def test_budget_stops_an_unsolvable_query():
    walls = Scene(
        tuple(
            box_obstacle(f"wall{i}", c, s)
            for i, (c, s) in enumerate(
                [
                    ((0, 3, 0), (8, 1, 2)),
                    ((0, -3, 0), (8, 1, 2)),
                    ((3, 0, 0), (1, 8, 2)),
                    ((-3, 0, 0), (1, 8, 2)),
                ]
            )
        )
    )
    world = make_world("point2d", walls)
    planner = MnpPlanner(_untrained("point2d"), NeuralPlannerOptions.from_fields(time_limit=0.5), world=world)
    result = planner.plan(np.zeros(2), np.array([10.0, 10.0]))
    assert not result and result.status in (PlanStatus.TIMEOUT, PlanStatus.FAILED)
    assert result.planning_time < 0.5 + 1.0


def test_mpnet_planners_solve_with_hybrid_replanning(tiny_checkpoint):
    ckpt = load_checkpoint(tiny_checkpoint("point2d", "mpnet"))
    world = unseen_world("point2d")
    hybrid = MPNetPlanner(
        ckpt, NeuralPlannerOptions.from_fields(replanner=Replanner.HYBRID, time_limit=10.0), world=world
    )
    neural = hybrid.with_options(replanner=Replanner.NEURAL)
    assert (hybrid.name, neural.name) == ("MPNet(HR)", "MPNet(NR)")
    for q in sample_queries(world, 2, seed=3):
        result = hybrid.plan(q.start, q.goal)
        assert result and is_feasible(recheck_world(world), result.path)
        nr = neural.plan(q.start, q.goal)
        assert nr.status in (PlanStatus.SOLVED, PlanStatus.FAILED, PlanStatus.TIMEOUT)
        if nr:
            assert is_feasible(world, nr.path)


def test_plain_drake_script_with_its_own_diagram(tiny_checkpoint):
    builder = RobotDiagramBuilder(time_step=0.0)
    panda = get_robot("panda").add_to_plant(
        builder.plant()
    )  # the URDF, with the fingers welded at their opening
    add_obstacles(builder.plant(), Scene((box_obstacle("crate", (0.5, 0.0, 0.3), (0.2, 0.6, 0.6)),)))
    builder.plant().Finalize()
    checker = SceneGraphCollisionChecker(
        model=builder.Build(),
        robot_model_instances=[panda],
        edge_step_size=0.01,
        env_collision_padding=0.005,
        self_collision_padding=0.0,
    )
    planner = MnpPlanner.from_pretrained(
        tiny_checkpoint("panda"), checker, NeuralPlannerOptions.from_fields(time_limit=20.0)
    )
    start = np.array([-1.3, 0.3, 0.0, -1.5, 0.0, 1.8, 0.785])
    goal = np.array([1.3, 0.3, 0.0, -1.5, 0.0, 1.8, 0.785])
    assert not checker.CheckEdgeCollisionFree(start, goal)
    result = planner.plan(start, goal)
    assert result
    assert all(checker.CheckEdgeCollisionFree(a, b) for a, b in zip(result.path[:-1], result.path[1:]))
    with pytest.raises(ValueError, match=r"point_cloud: expected shape \(N, 3\)"):
        planner.plan(start, goal, point_cloud=np.zeros((10, 2)))
    with pytest.raises(ValueError, match="trained for robot 'panda'"):
        MnpPlanner.from_pretrained(tiny_checkpoint("panda"), make_world("link2"))
    unwelded = RobotDiagramBuilder(time_step=0.0)
    (arm,) = unwelded.parser().AddModels(str(get_robot("panda").model_path))  # fingers left free: 9 positions
    unwelded.plant().Finalize()
    with pytest.raises(ValueError, match="welds panda_finger_joint1"):
        MnpPlanner.from_pretrained(
            tiny_checkpoint("panda"),
            SceneGraphCollisionChecker(
                model=unwelded.Build(), robot_model_instances=[arm], edge_step_size=0.01
            ),
        )


def test_bad_inputs_raise(tiny_checkpoint):
    world = unseen_world("point2d")
    planner = MnpPlanner(load_checkpoint(tiny_checkpoint("point2d")), world=world)
    with pytest.raises(ValueError, match="start: expected shape"):
        planner.plan(np.zeros(3), np.zeros(2))
    with pytest.raises(ValueError, match="goal: contains NaN"):
        planner.plan(np.zeros(2), np.array([np.nan, 0.0]))
    with pytest.raises(ValueError, match=r"goal\[0\].*outside the limits"):
        planner.plan(np.zeros(2), np.array([25.0, 0.0]))
    with pytest.raises(ValueError, match="needs an mpnet checkpoint"):
        MPNetPlanner(load_checkpoint(tiny_checkpoint("point2d")))
    for field in ("sigma_scale", "weight_temperature"):
        with pytest.raises(ValueError, match=f"{field}: expected a positive number"):
            NeuralPlannerOptions.from_fields(**{field: 0.0})
    inside = np.array(world.scene.obstacles[0].position[:2])
    assert planner.plan(inside, sample_queries(world, 1, 0)[0].goal).status is PlanStatus.START_IN_COLLISION


def test_every_shipped_model_loads():
    from mnp_drake.models import PLANNER_KEYS, pretrained_models

    models = pretrained_models()
    assert models, "robots/models.yaml lists no shipped model"
    for name, entry in models.items():
        world = make_world(entry["robot"])
        planner = MnpPlanner.from_pretrained(name, world)
        assert (
            planner.robot.name == entry["robot"]
            and planner.options.sampling.sigma_scale == entry["sigma_scale"]
        )
        assert planner.options.sampling.weight_temperature == entry.get("weight_temperature", 1.0)
        assert planner.options.sampling.rank_candidates is entry.get("rank_candidates", True)
        assert planner.options.repair.replanner.value == entry.get(
            "replanner", "rrt"
        )  # the repair models.yaml recommends
        for field_name in set(PLANNER_KEYS) - {"replanner"}:  # the other planner fields, or the defaults
            assert planner.options.flat()[field_name] == entry.get(
                field_name, NeuralPlannerOptions().flat()[field_name]
            )
        assert pretrained_options(name, time_limit=3.0) == replace(planner.options, time_limit=3.0)
        if "mpnet" in entry:
            assert MPNetPlanner.from_pretrained(name, world).name == "MPNet(HR)"
    panda = MnpPlanner.from_pretrained(
        "panda", make_world("panda")
    )  # a robot name: its default family's model
    assert (
        panda.robot.name == "panda"
        and panda.options.sampling.sigma_scale == models["panda_cubes"]["sigma_scale"]
    )
    assert panda.name == "MNP(LBKPIECE)"  # the repair that solved the most MotionBenchMaker problems
    with pytest.raises(ValueError, match="no shipped model"):
        MnpPlanner.from_pretrained("ur5")
    from mnp_drake.models import ModelProfile

    with pytest.raises(ValueError, match="check_batch"):
        ModelProfile.from_entry({"check_batch": 1.5}, "panda_cubes")
    with pytest.raises(ValueError, match="screen_edge_points: expected an integer"):
        ModelProfile.from_entry({"screen_edge_points": "4"}, "rigid2d")
    with pytest.raises(ValueError, match="check_batch"):
        ModelProfile.from_entry({"check_batch": 0}, "panda_cubes")


def test_a_step_keeps_its_shortest_free_candidate_and_tries_clipped_ones_last():
    from mnp_drake.learned_planners import UninformedPlanner, UninformedSampler
    from mnp_drake.planning import PlanStats

    world = unseen_world("point2d")
    robot = get_robot("point2d")
    no_cloud = np.zeros((0, 2))
    # a spread of half the normalized box: many candidates fall beyond the joint limits and are clipped onto
    # them
    first = UninformedPlanner(
        robot,
        UninformedSampler(step=0.3, sigma=0.5),
        NeuralPlannerOptions.from_fields(check_batch=40),
        world=world,
    )
    shortest, clipped_last = first.with_options(shortest_of=2), first.with_options(clipped_last=True)
    z = first.encode(no_cloud)
    chose_differently = reordered = 0
    for i, q in enumerate(sample_queries(world, 6, seed=3)):
        # fresh planners with one seed draw the same candidates
        drawn = first.with_options(seed=i).sample_next(no_cloud, q.start, q.goal, 40)
        free = world.edges_are_free(np.repeat(q.start[None], 40, axis=0), drawn)
        assert free.any()
        a = first.with_options(seed=i).steps.steer(world, z, q.start, q.goal, PlanStats())
        b = shortest.with_options(seed=i).steps.steer(world, z, q.start, q.goal, PlanStats())
        np.testing.assert_array_equal(
            a, drawn[np.flatnonzero(free)[0]]
        )  # the paper's rule: the first free one

        def via(x, q=q):
            return np.linalg.norm(x - q.start, axis=1) + np.linalg.norm(q.goal - x, axis=1)

        assert via(b[None])[0] == pytest.approx(via(drawn[free]).min())
        chose_differently += not np.array_equal(a, b)

        ordered = clipped_last.with_options(seed=i).sample_next(no_cloud, q.start, q.goal, 40)
        on_limits = np.isclose(np.abs(robot.normalize(ordered)), 1.0).any(axis=1)
        assert on_limits.any() and not on_limits.all()
        assert not (
            on_limits[:-1] & ~on_limits[1:]
        ).any()  # no candidate on the limits before one inside them
        assert sorted(map(tuple, ordered)) == sorted(map(tuple, drawn))  # the same draws, reordered
        reordered += not np.array_equal(ordered, drawn)
    assert chose_differently >= 1 and reordered >= 1

    import torch

    torch.manual_seed(
        0
    )  # MNP with a screen (an untrained head): its predicted-connecting candidates checked in pairs
    model = MNPModel(mnp_config("tiny", dim=2, workspace_dim=2, cloud_scale=20.0, cspace_hidden=(16,))).eval()
    ckpt = Checkpoint("mnp", "point2d", model, robot.lower_array, robot.upper_array, {})
    planner = MnpPlanner(
        ckpt,
        NeuralPlannerOptions.from_fields(
            time_limit=10.0, seed=1, sigma_scale=2.0, shortest_of=2, clipped_last=True
        ),
        world=world,
    )
    assert planner.screens_candidates
    fine = recheck_world(world)
    for q in sample_queries(world, 2, seed=4):
        result = planner.plan(q.start, q.goal)
        assert result and is_feasible(fine, result.path)
        assert np.array_equal(result.path[0], q.start) and np.array_equal(result.path[-1], q.goal)
    with pytest.raises(ValueError, match="shortest_of"):
        NeuralPlannerOptions.from_fields(shortest_of=0)
    from mnp_drake.models import ModelProfile

    with pytest.raises(ValueError, match="clipped_last"):
        ModelProfile.from_entry({"clipped_last": 1}, "point2d")


def test_options_nest_by_part_and_take_fields_by_their_own_names():
    from mnp_drake.options import RepairOptions, SamplingOptions, StepOptions

    options = NeuralPlannerOptions.from_fields(
        sigma_scale=2.0, replanner="none", max_samples=12, time_limit=3.0
    )
    assert options.sampling == SamplingOptions(sigma_scale=2.0)
    assert options.repair == RepairOptions(replanner=Replanner.NONE) and options.steps == StepOptions(
        max_samples=12
    )
    assert NeuralPlannerOptions.from_fields(**options.flat()) == options
    assert options.updated(steps=StepOptions(check_batch=2)).steps == StepOptions(check_batch=2)
    with pytest.raises(ValueError, match="sigma_scal"):
        options.updated(sigma_scal=2.0)
    with pytest.raises(ValueError, match="steps"):
        NeuralPlannerOptions(steps=SamplingOptions())


def test_a_model_profile_reads_back_as_written_for_shipped_models_and_checkpoints(tiny_checkpoint, tmp_path):
    import shutil

    from mnp_drake.checkpoint import update_checkpoint
    from mnp_drake.models import ModelProfile, UninformedSampler, model_profile, pretrained_models

    for name, entry in pretrained_models().items():
        profile = model_profile(name)
        assert ModelProfile.from_entry(profile.to_entry(), name) == profile
        assert profile.options("mnp").sampling.sigma_scale == entry["sigma_scale"]
        assert profile.uninformed == UninformedSampler(
            entry["uninformed"]["step"], entry["uninformed"]["sigma"]
        )
        assert profile.options("mpnet").repair.replanner is Replanner.HYBRID
    ckpt = tmp_path / "published.pt"
    shutil.copyfile(tiny_checkpoint("point2d"), ckpt)
    written = ModelProfile.from_entry(
        {
            "sigma_scale": 3.0,
            "shortcut_steps": 20,
            "uninformed": {"step": 0.2, "sigma": 0.1, "sigma_scale": 2.0},
        },
        "a test",
    )
    update_checkpoint(ckpt, profile=written.to_entry())
    assert model_profile(ckpt) == written
    assert model_profile(ckpt).options("uninformed").flat()["shortcut_steps"] == 20
    with pytest.raises(ValueError, match="kind"):
        written.options("bitstar")
