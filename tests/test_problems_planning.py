import json

import numpy as np
import pytest

from mnp_drake.collision import make_world, recheck_world
from mnp_drake.learned_planners import MnpPlanner, pretrained_options
from mnp_drake.ompl_planners import OmplOptions, RRTConnect
from mnp_drake.paths import is_feasible
from mnp_drake.planning import PlanningProblem, PlanResult, PlanStatus
from mnp_drake.problems import (
    ProblemSet,
    Query,
    SceneProblem,
    load_motionbenchmaker,
    load_problems,
    problems_to_dict,
    save_problems,
)
from mnp_drake.queries import sample_queries
from mnp_drake.robot import get_robot
from mnp_drake.scenes import Obstacle, Scene, ShapeKind, make_scene


def test_problem_file_round_trips(tmp_path):
    scene = make_scene("panda_shelves", 4)
    extra = Scene(
        scene.obstacles
        + (Obstacle(ShapeKind.CAPSULE, (0.03, 0.1), (0.2, 0.2, 0.9), (0.9, 0.1, 0.0, 0.0), "pill"),),
        "panda_shelves",
        4,
    )
    cloud = np.random.default_rng(0).normal(size=(20, 3))
    q = Query(
        np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]),
        np.array([0.5, 0.2, 0.0, -2.0, 0.0, 2.0, 0.0]),
    )
    ps = ProblemSet("panda", (SceneProblem("a", extra, (q, q), cloud), SceneProblem("b", Scene(()), (q,))))
    path = tmp_path / "problems.json"
    save_problems(ps, path)
    back = load_problems(path)
    assert back.robot == "panda" and [p.name for p in back.problems] == ["a", "b"]
    assert back.problems[0].scene == extra
    np.testing.assert_allclose(back.problems[0].point_cloud, cloud)
    np.testing.assert_array_equal(back.problems[0].queries[1].goal, q.goal)
    assert back.problems[1].point_cloud is None
    assert problems_to_dict(back) == problems_to_dict(ps)


def _valid_file():
    q = {"start": [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785], "goal": [0.5, 0.2, 0.0, -2.0, 0.0, 2.0, 0.0]}
    return {
        "format": "mnp_drake.problems",
        "version": 1,
        "robot": "panda",
        "problems": [
            {
                "name": "p",
                "obstacles": [
                    {"name": "b", "type": "box", "size": [0.1, 0.1, 0.1], "position": [0.5, 0, 0.5]}
                ],
                "queries": [q],
            }
        ],
    }


@pytest.mark.parametrize(
    "mutate, message",
    [
        (lambda d: d.update(version=2), "version"),
        (lambda d: d.update(robot="ur5"), "unknown robot"),
        (
            lambda d: d["problems"][0]["queries"][0].update(goal=[0.0] * 6),
            r"problems\[0\]\.queries\[0\]\.goal: expected shape \(7,\)",
        ),
        (
            lambda d: d["problems"][0]["queries"][0].update(start=[0, 0, 0, 0.5, 0, 0, 0]),
            r"queries\[0\]\.start\[3\].*panda_joint4",
        ),
        (lambda d: d["problems"][0]["obstacles"][0].update(type="cone"), r"obstacles\[0\]\.type"),
        (lambda d: d["problems"][0]["obstacles"][0].update(size=[0.1, 0.1]), r"obstacles\[0\].*size"),
        (lambda d: d["problems"][0].update(colour="red"), r"problems\[0\]: unknown keys \['colour'\]"),
        (lambda d: d["problems"][0].update(point_cloud=[[0, 0]]), r"point_cloud"),
        (lambda d: d["problems"].append(dict(d["problems"][0])), "unique"),
    ],
)
def test_malformed_problem_files_name_the_field(tmp_path, mutate, message):
    raw = _valid_file()
    mutate(raw)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(raw))
    with pytest.raises(ValueError, match=message):
        load_problems(path)


def test_invalid_json_names_the_line(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text('{"format": "mnp_drake.problems",\n "version": 1,,}')
    with pytest.raises(ValueError, match="line 2"):
        load_problems(path)


def test_motionbenchmaker_problems_load(mbm_root):
    for name in ("bookshelf_small", "box", "table_pick"):
        ps = load_motionbenchmaker(mbm_root / name, limit=3)
        assert ps.robot == "panda" and len(ps.problems) == 3
        p = ps.problems[0]
        assert p.name == f"{name}/0001" and len(p.scene.obstacles) > 0
        world = make_world("panda", p.scene)
        assert world.is_free(p.queries[0].start) and world.is_free(p.queries[0].goal)
    cylinders = [
        o
        for o in load_motionbenchmaker(mbm_root / "box", limit=1).problems[0].scene.obstacles
        if o.kind is ShapeKind.CYLINDER
    ]
    assert cylinders and cylinders[0].size == (
        0.03,
        0.14,
    )  # MoveIt's [height, radius] becomes (radius, length)


def test_motionbenchmaker_grasp_goals_are_free_at_the_sets_finger_opening(mbm_root, tmp_path):
    ps = load_motionbenchmaker(mbm_root / "table_pick", limit=12)
    assert dict(ps.welded_joints) == {"panda_finger_joint1": 0.065, "panda_finger_joint2": 0.065}
    save_problems(ps, tmp_path / "mbm.json")
    back = load_problems(tmp_path / "mbm.json")
    assert back.welded_joints == ps.welded_joints and back.robot_spec() == ps.robot_spec()
    for problem in ps.problems:
        world = make_world(ps.robot_spec(), problem.scene, env_collision_padding=0.0)
        assert world.is_free(problem.queries[0].start) and world.is_free(problem.queries[0].goal), (
            problem.name
        )
    with pytest.raises(ValueError, match="welded_joints: panda has no welded joint 'panda_joint1'"):
        get_robot("panda").with_welded_joints({"panda_joint1": 0.0})


def test_plan_in_a_bookshelf_rechecks_free_unpadded_at_a_quarter_step(mbm_root):
    ps = load_motionbenchmaker(mbm_root / "bookshelf_thin", limit=1)
    problem = ps.problems[0]
    world = make_world(ps.robot_spec(), problem.scene)
    result = RRTConnect(OmplOptions(time_limit=20.0, seed=2)).plan(
        PlanningProblem(world, problem.queries[0].start, problem.queries[0].goal)
    )
    assert result, result.status
    assert is_feasible(recheck_world(world), result.path)
    # the planner a user gets for the Panda: MNP with the lazy bidirectional KPIECE repair
    mnp = MnpPlanner.from_pretrained(
        "panda_shelves", world, pretrained_options("panda_shelves", time_limit=20.0, seed=2)
    )
    result = mnp.plan(
        PlanningProblem(world, problem.queries[0].start, problem.queries[0].goal, problem.point_cloud)
    )
    assert result, result.status
    assert result.planner == "MNP(LBKPIECE)" and is_feasible(recheck_world(world), result.path)


@pytest.mark.parametrize(
    "robot, family",
    [("point2d", "simple2d"), ("link3", "simple2d"), ("point3d", "complex3d"), ("panda", "panda_cubes")],
)
def test_queries_are_valid_non_trivial_and_seeded(robot, family):
    world = make_world(robot, make_scene(family, 2))
    qs = sample_queries(world, 5, seed=4)
    again = sample_queries(world, 5, seed=4)
    assert len(qs) == 5
    for a, b in zip(qs, again):
        np.testing.assert_array_equal(a.start, b.start)
    starts, goals = np.stack([q.start for q in qs]), np.stack([q.goal for q in qs])
    assert world.are_free(starts).all() and world.are_free(goals).all()
    assert not world.edges_are_free(starts, goals).any()


def test_planning_problem_validation():
    world = make_world("link2", make_scene("simple2d", 0))
    ok = np.array([-19.0, -19.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"start: expected shape \(4,\)"):
        PlanningProblem(world, np.zeros(3), ok)
    with pytest.raises(ValueError, match="goal: contains NaN"):
        PlanningProblem(world, ok, np.array([0, 0, np.nan, 0]))
    with pytest.raises(ValueError, match=r"goal\[2\].*theta1"):
        PlanningProblem(world, ok, np.array([0, 0, 3.0, 0]))
    with pytest.raises(ValueError, match="goal: contains NaN or inf"):
        PlanningProblem(world, ok, np.array([0, np.inf, 0, 0]))
    with pytest.raises(ValueError, match=r"point_cloud: expected shape \(N, 2\)"):
        PlanningProblem(world, ok, ok, point_cloud=np.zeros((10, 3)))
    block = world.scene.obstacles[0].position
    inside = np.array([block[0], block[1], 0.0, 0.0])
    assert PlanningProblem(world, inside, ok).endpoint_status() is PlanStatus.START_IN_COLLISION
    assert PlanningProblem(world, ok, inside).endpoint_status() is PlanStatus.GOAL_IN_COLLISION
    assert PlanningProblem(world, ok, ok).endpoint_status() is None


def test_plan_result_is_truthy_only_when_solved():
    path = np.array([[0.0, 0.0], [3.0, 4.0]])
    assert PlanResult(PlanStatus.SOLVED, path, 0.1, "x")
    assert PlanResult(PlanStatus.SOLVED, path, 0.1, "x").length == pytest.approx(5.0)
    for status in PlanStatus:
        if status is not PlanStatus.SOLVED:
            assert not PlanResult(status, path, 0.1, "x")
