"""The examples run as a user runs them."""

import importlib.util
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def test_plan_in_drake_plans_simulates_and_replays_among_the_scripts_own_obstacles(tmp_path, capsys):
    spec = importlib.util.spec_from_file_location("plan_in_drake", EXAMPLES / "plan_in_drake.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    replay = tmp_path / "replay.html"
    module.main(str(replay))
    out = capsys.readouterr().out
    assert "status: SOLVED" in out and "2000 samples re-checked free: True" in out
    assert "collision-free True" in out
    assert replay.stat().st_size > 100_000


def test_a_callers_checker_gives_its_obstacles_to_the_simulation():
    from pydrake.geometry import Box, Sphere
    from pydrake.math import RigidTransform
    from pydrake.multibody.plant import CoulombFriction
    from pydrake.planning import RobotDiagramBuilder, SceneGraphCollisionChecker

    from mnp_drake.collision import scene_from_checker
    from mnp_drake.robot import get_robot
    from mnp_drake.scenes import ShapeKind

    builder = RobotDiagramBuilder(time_step=0.0)
    plant = builder.plant()
    panda = get_robot("panda").add_to_plant(plant)
    plant.RegisterCollisionGeometry(
        plant.world_body(),
        RigidTransform([0.5, 0.0, 0.2]),
        Box(0.1, 0.2, 0.3),
        "crate",
        CoulombFriction(0.5, 0.5),
    )
    plant.RegisterCollisionGeometry(
        plant.world_body(), RigidTransform([0.0, 0.6, 0.4]), Sphere(0.05), "ball", CoulombFriction(0.5, 0.5)
    )
    plant.Finalize()
    checker = SceneGraphCollisionChecker(
        model=builder.Build(),
        robot_model_instances=[panda],
        edge_step_size=0.01,
        env_collision_padding=0.0,
        self_collision_padding=0.0,
    )
    scene = scene_from_checker(checker)
    kinds = sorted((o.kind, o.size, o.position) for o in scene.obstacles)
    assert kinds == sorted(
        [(ShapeKind.BOX, (0.1, 0.2, 0.3), (0.5, 0.0, 0.2)), (ShapeKind.SPHERE, (0.05,), (0.0, 0.6, 0.4))]
    )
