import math

import numpy as np
import pytest

from mnp_drake.collision import make_world
from mnp_drake.robot import available_robots, get_robot
from mnp_drake.scenes import FAMILIES, Obstacle, Scene, ShapeKind, box_obstacle, make_scene

HOME = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])


def one_box(center, size=(2.0, 2.0, 2.0)):
    return Scene((box_obstacle("b", center, size),))


def test_all_six_robots_ship():
    assert set(available_robots()) == {"point2d", "rigid2d", "link2", "link3", "point3d", "panda"}
    dims = {name: get_robot(name).dim for name in available_robots()}
    assert dims == {"point2d": 2, "rigid2d": 3, "link2": 4, "link3": 5, "point3d": 3, "panda": 7}


def test_spec_limits_follow_the_urdf():
    panda = get_robot("panda")
    assert panda.lower[3] == pytest.approx(-3.0718) and panda.upper[3] == pytest.approx(-0.0698)
    assert panda.velocity_limits[4] == pytest.approx(2.61)
    assert get_robot("link3").upper[2:] == pytest.approx((0.75 * math.pi,) * 3)
    assert get_robot("rigid2d").lower[2] == pytest.approx(-math.pi)


@pytest.mark.parametrize(
    "robot, scene, free, colliding",
    [
        ("point2d", one_box((0, 0, 0)), [(3.0, 0.0), (-10, 10)], [(0.0, 0.0), (0.99, -0.99)]),
        ("point3d", one_box((0, 0, 5)), [(0, 0, 0), (0, 0, 3.8)], [(0, 0, 5), (0.5, 0.5, 4.5)]),
        # a 2 x 4 rectangle: along y at theta = 0, along x at theta = pi/2
        (
            "rigid2d",
            one_box((4, 0, 0)),
            [(1.8, 0, 0), (4, 4.2, math.pi / 2)],
            [(3.5, 0, math.pi / 2), (4, 2.9, 0)],
        ),
        # links of 2.5 m from the base along x at zero angles
        (
            "link2",
            one_box((4.5, 0, 0), (1, 1, 1)),
            [(0, 0, math.pi / 2, 0), (0, 0, 0, 2.0)],
            [(0, 0, 0, 0), (2.5, -2.5, math.pi / 2, -math.pi / 2)],
        ),
        (
            "link3",
            one_box((7, 0, 0), (1, 1, 1)),
            [(0, 0, 0, 0, 1.0), (0, 1, 0, 0, 0)],
            [(0, 0, 0, 0, 0), (2, 2.5, -math.pi / 2, math.pi / 2, 0)],
        ),
    ],
)
def test_planar_and_point_robots_classify_known_configurations(robot, scene, free, colliding):
    world = make_world(robot, scene)
    assert all(world.is_free(q) for q in free)
    assert not any(world.is_free(q) for q in colliding)
    batch = world.are_free(np.array(free + colliding, dtype=float))
    assert batch.tolist() == [True] * len(free) + [False] * len(colliding)


def test_the_world_counts_the_configurations_its_checks_cost():
    world = make_world("point2d", one_box((15, 15, 0)))
    step = world.edge_step_size()
    before = world.configurations_checked
    assert world.edge_is_free(
        np.zeros(2), np.array([10.5 * step, 0.0])
    )  # 11 steps: 12 configurations, both ends
    assert world.configurations_checked - before == 12
    world.edges_are_free(
        np.zeros((2, 2)), np.array([[3 * step, 0.0], [0.0, 0.5 * step]])
    )  # 4, then 2 for a short one
    world.is_free(np.ones(2))
    world.are_free(np.ones((3, 2)))
    assert world.configurations_checked - before == 12 + 6 + 1 + 3


def test_link3_folds_into_itself():
    world = make_world("link3")
    assert world.is_free([0, 0, 0, 0, 0])
    # theta2 = theta3 = 0.74 pi bends link3 back across link1
    assert not world.is_free([0, 0, 0, 0.74 * math.pi, 0.74 * math.pi])


def test_panda_free_and_colliding():
    world = make_world("panda")
    assert world.is_free(HOME)
    assert world.is_free([0, 0.3, 0, -1.5, 0, 1.8, 0.785])
    # a box around the hand at home collides; the same box 0.5 m to the side does not
    hand = world.plant.EvalBodyPoseInWorld(
        _context_at(world, HOME), world.plant.GetBodyByName("panda_hand")
    ).translation()
    assert not make_world("panda", one_box(tuple(hand), (0.05, 0.05, 0.05))).is_free(HOME)
    assert make_world("panda", one_box(tuple(hand + [0, 0.5, 0]), (0.05, 0.05, 0.05))).is_free(HOME)
    # the table top under the base does not collide with the base, but the arm folded down does
    table = Scene((box_obstacle("table", (0.5, 0, -0.02), (1.0, 1.0, 0.04)),))
    tw = make_world("panda", table)
    assert tw.is_free(HOME)
    assert not tw.is_free([0, 1.7, 0, -0.5, 0, 1.5, 0])


def _context_at(world, q):
    ctx = world.plant.CreateDefaultContext()
    world.plant.SetPositions(ctx, q)
    return ctx


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_families_are_reproducible_and_split(family):
    fam = FAMILIES[family]
    a, b = fam.make(3), fam.make(3)
    assert a == b and a.name == f"{family}/3"
    assert fam.make(4) != a
    assert fam.split(0) == "seen" and fam.split(fam.num_seen) == "unseen"
    assert set(fam.indices("seen")).isdisjoint(fam.indices("unseen"))
    with pytest.raises(ValueError, match="index"):
        fam.make(fam.num_seen + fam.num_unseen)
    for robot in fam.robots:  # the family works for its robots: some free configurations exist
        world = make_world(robot, a)
        qs = world.robot.sample_uniform(np.random.default_rng(0), 200)
        assert world.are_free(qs).any()


def test_simple2d_matches_the_paper():
    scene = make_scene("simple2d", 0)
    assert len(scene.obstacles) == 7
    for ob in scene.obstacles:
        assert ob.size[:2] == (5.0, 5.0) and max(abs(ob.position[0]), abs(ob.position[1])) <= 15.0


def test_panda_cubes_one_per_octant():
    scene = make_scene("panda_cubes", 2)
    cubes = [o for o in scene.obstacles if o.name.startswith("cube")]
    assert len(cubes) == 8
    octants = {(o.position[0] > 0, o.position[1] > 0, o.position[2] > 0.45) for o in cubes}
    assert len(octants) == 8
    assert all(0.07 <= o.size[0] <= 0.08 for o in cubes)


def test_obstacle_validation():
    with pytest.raises(ValueError, match="size"):
        Obstacle(ShapeKind.BOX, (1.0, 2.0))
    with pytest.raises(ValueError, match="position"):
        Obstacle(ShapeKind.SPHERE, (1.0,), (0.0, float("nan"), 0.0))
    with pytest.raises(ValueError, match="unique"):
        Scene((box_obstacle("a", (0, 0, 0), (1, 1, 1)), box_obstacle("a", (1, 0, 0), (1, 1, 1))))
    with pytest.raises(ValueError, match="unknown robot"):
        get_robot("ur5")


def test_mbm_family_has_every_kind_and_grasp_goals_hold_a_can():
    import numpy as np

    from mnp_drake.collision import make_world
    from mnp_drake.queries import SIDE_GRASP_BELOW_TOP, SIDE_GRASP_STANDOFF, TCP_OFFSET, grasp_queries

    family = FAMILIES["panda_mbm"]
    first = {make_scene("panda_mbm", i).obstacles[0].name for i in range(40)}
    assert {"shelf_0", "box_base", "table_top"} <= first
    solved = boxes = 0
    for index in range(1, 8):
        scene = make_scene("panda_mbm", index)
        world = make_world("panda", scene)
        try:
            queries = grasp_queries(world, 1, seed=index)
        except ValueError:
            continue
        q = queries[0]
        assert world.is_free(q.start) and world.is_free(q.goal) and not world.edge_is_free(q.start, q.goal)
        plant = world.plant
        context = plant.CreateDefaultContext()
        plant.SetPositions(context, q.goal)
        hand = plant.EvalBodyPoseInWorld(context, plant.GetBodyByName("panda_hand"))
        tcp = hand.multiply([0.0, 0.0, TCP_OFFSET])

        # the fingertips' midpoint at a can's top where the hand comes from above; from the side, near its top
        # and just short of its axis, as MotionBenchMaker's goals hold their cans
        def held(c):
            centre = np.asarray(c.position, dtype=float)
            if c.name.startswith("can_top"):
                return centre + [0.0, 0.0, c.size[1] / 2]
            radial = np.array([centre[0], centre[1], 0.0]) / np.linalg.norm(centre[:2])
            return centre + [0.0, 0.0, c.size[1] / 2 - SIDE_GRASP_BELOW_TOP] - SIDE_GRASP_STANDOFF * radial

        distance, can = min(
            (np.linalg.norm(tcp - held(c)), c.name) for c in scene.obstacles if c.name.startswith("can")
        )
        assert distance < 0.02
        pointing = hand.rotation().matrix()[:, 2]  # the hand's approach axis
        if can.startswith("can_top"):  # in a box: from above, as MotionBenchMaker's box goals
            assert pointing[2] < -0.9
            boxes += 1
        else:  # on a shelf or a table: horizontal
            assert abs(pointing[2]) < 0.05
        solved += 1
    assert solved >= 3 and boxes >= 1 and family.split(0) == "seen" and family.split(450) == "unseen"


def test_blocked_queries_go_straight_through_a_block_and_refuse_other_robots():
    from mnp_drake.queries import BLOCKED_BEHIND, BLOCKED_GAP, blocked_queries

    family = FAMILIES["simple2d"]
    world = make_world(get_robot("point2d"), family.make(3))
    queries = blocked_queries(world, 12, seed=0)
    assert len(queries) == 12
    ends = np.array([[q.start, q.goal] for q in queries])  # (12, 2, 2)
    assert world.are_free(ends.reshape(-1, 2)).all()
    assert not world.edges_are_free(ends[:, 0], ends[:, 1]).any()  # each straight line is blocked
    span = np.linalg.norm(ends[:, 1] - ends[:, 0], axis=1)
    sizes = [min(o.size[:2]) for o in world.scene.obstacles]
    assert np.all(span >= BLOCKED_GAP[0] + BLOCKED_BEHIND[0] + min(sizes) - 1e-9)
    assert [q.start.tolist() for q in blocked_queries(world, 12, seed=0)] == [
        q.start.tolist() for q in queries
    ]
    with pytest.raises(ValueError, match="2-D point robot"):
        blocked_queries(make_world(get_robot("link2"), family.make(3)), 2)


def test_an_expert_job_names_its_query_sampler():
    from mnp_drake.training.generate import GenerateConfig

    assert GenerateConfig(robot="point2d", family="simple2d", queries="blocked").queries == "blocked"
    with pytest.raises(ValueError, match="queries: expected one of"):
        GenerateConfig(robot="point2d", family="simple2d", queries="corners")


@pytest.mark.parametrize(
    ("family_name", "robot_name"),
    [("traps2d", "point2d"), ("traps2d_wide", "rigid2d"), ("traps3d", "point3d")],
)
def test_trap_queries_lead_away_from_the_goal_and_defeat_the_scene_blind_gaussian(family_name, robot_name):
    from mnp_drake.learned_planners import UninformedPlanner
    from mnp_drake.models import uninformed_fit
    from mnp_drake.ompl_planners import OmplOptions, RRTConnect
    from mnp_drake.options import NeuralPlannerOptions
    from mnp_drake.queries import family_queries

    family = FAMILIES[family_name]
    robot, fit = uninformed_fit(robot_name)
    solved, queries = [], 0
    for env in list(family.indices("unseen"))[:4]:
        world = make_world(robot_name, family.make(env))
        traps = {o.name.split("_")[0]: o for o in world.scene.obstacles if o.name.endswith("_back")}
        assert sorted(traps) == ["trap0", "trap1"]
        for q in family_queries(world, 3, seed=np.random.default_rng([0, env, 2])):
            queries += 1
            # start and goal lie behind different back walls, and the straight line between them is blocked
            wd = world.robot.workspace_dim
            backs = [np.asarray(traps[t].position[:wd]) for t in ("trap0", "trap1")]
            nearest = [int(np.argmin([np.linalg.norm(p[:wd] - b) for b in backs])) for p in (q.start, q.goal)]
            assert nearest[0] != nearest[1] and not world.edge_is_free(q.start, q.goal)
            if (
                robot_name != "rigid2d"
            ):  # the rigid body's RRT-Connect takes seconds: its data shows it solves
                assert RRTConnect(OmplOptions(time_limit=10.0, seed=env), world=world).plan(q.start, q.goal)
            # MNP(Origin)'s planner with the scene-blind Gaussian, bounded by its steps, not by the clock
            for scale in (1.0, 2.0):
                options = NeuralPlannerOptions.from_fields(
                    replanner="none", sigma_scale=scale, time_limit=60.0
                )
                solved.append(bool(UninformedPlanner(robot, fit, options, world=world).plan(q.start, q.goal)))
    assert queries == 12 and np.mean(solved) <= 0.6
