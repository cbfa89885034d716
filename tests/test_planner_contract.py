"""One planner contract: every registry planner made and called the same way, on a world or a user's
checker."""

import numpy as np
import pytest

from mnp_drake.collision import make_world, recheck_world
from mnp_drake.paths import is_feasible
from mnp_drake.planners import PLANNERS, make_planner
from mnp_drake.planning import Planner, PlanningProblem
from mnp_drake.queries import sample_queries
from mnp_drake.scenes import get_family


@pytest.fixture(scope="module")
def point2d_world():
    return make_world("point2d", get_family("simple2d").make(905))


@pytest.mark.parametrize("name", list(PLANNERS))
def test_every_registry_planner_plans_one_seeded_query_through_the_same_call(name, point2d_world):
    planner = make_planner(name, point2d_world, seed=4, time_limit=2.0)
    assert isinstance(planner, Planner) and planner.optimizing == PLANNERS[name].optimizes
    query = sample_queries(point2d_world, 1, seed=11)[0]
    result = planner.plan(query.start, query.goal)
    assert result.planner == planner.name
    if PLANNERS[name].threshold_factor is None:  # BIT*(40%) is BIT* with the benchmark's stop rule
        assert planner.name == PLANNERS[name].label
    if result.path is not None:
        assert np.allclose(result.path[0], query.start) and np.allclose(result.path[-1], query.goal)
    if result:
        assert is_feasible(recheck_world(point2d_world), result.path)
    stats = result.stats
    assert stats.config_checks >= 2 and stats.edge_checks >= 1
    assert stats.collision_checks == stats.edge_checks + stats.config_checks
    assert (
        stats.configurations > stats.edge_checks
    )  # every fixed-step edge asks Drake about both ends at least
    again = planner.plan(PlanningProblem(point2d_world, query.start, query.goal), time_limit=2.0)
    assert again.status.value in {s.value for s in type(result.status)}


def test_an_ompl_planner_plans_on_a_users_own_checker():
    """The robot is read from the checker's plant: no RobotSpec and no mnp_drake world needed."""
    from pydrake.planning import CollisionCheckerParams, RobotDiagramBuilder, SceneGraphCollisionChecker

    from mnp_drake.collision import add_obstacles
    from mnp_drake.robot import get_robot

    builder = RobotDiagramBuilder(time_step=0.0)
    (instance,) = builder.parser().AddModels(str(get_robot("link2").model_path))
    add_obstacles(builder.plant(), get_family("simple2d").make(3))
    builder.plant().Finalize()
    params = CollisionCheckerParams()
    params.model = builder.Build()
    params.robot_model_instances = [instance]
    params.edge_step_size = 0.02
    params.env_collision_padding = 0.1
    checker = SceneGraphCollisionChecker(params)
    planner = make_planner("rrtconnect", checker, seed=1, time_limit=5.0)
    assert planner.world.robot.joint_names == get_robot("link2").joint_names
    world = make_world("link2", get_family("simple2d").make(3))
    query = sample_queries(world, 1, seed=2)[0]
    result = planner.plan(query.start, query.goal)
    assert result and all(
        checker.CheckEdgeCollisionFree(a, b) for a, b in zip(result.path[:-1], result.path[1:])
    )


def test_options_that_do_not_apply_are_errors(point2d_world):
    with pytest.raises(ValueError, match="model"):
        make_planner("bitstar", point2d_world, model="point2d")
    with pytest.raises(ValueError, match="planner"):
        make_planner("bitstar_99", point2d_world)
    from mnp_drake.cli import main

    assert main(["plan", "--problems", "x.json", "--robot", "point2d"]) == 2
    assert main(["plan", "--family", "simple2d", "--planner", "rrtconnect", "--model", "point2d"]) == 2
    assert main(["plan", "--family", "panda_cubes", "--planner", "rrtconnect", "--png", "x.png"]) == 2


def test_a_model_for_another_robot_is_refused_the_same_way_in_every_command(capsys, tmp_path):
    from mnp_drake.cli import main

    assert (
        main(["plan", "--family", "simple2d", "--robot", "link2", "--planner", "mnp", "--model", "point2d"])
        == 2
    )
    plan_error = capsys.readouterr().err
    assert (
        main(
            [
                "benchmark",
                "--robots",
                "link2",
                "--planners",
                "mnp",
                "--model",
                "link2=point2d",
                "--envs",
                "1",
                "--queries",
                "1",
                "--splits",
                "unseen",
                "--out",
                str(tmp_path / "b"),
            ]
        )
        == 2
    )
    bench_error = capsys.readouterr().err
    for err in (plan_error, bench_error):
        assert "point2d" in err and "link2" in err and "Traceback" not in err
    assert (
        main(
            ["benchmark", "--robots", "point2d", "--model", "panda=panda_cubes", "--out", str(tmp_path / "c")]
        )
        == 2
    )
    assert "not one of the robots benchmarked" in capsys.readouterr().err
