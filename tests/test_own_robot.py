"""Any Drake robot: a robot from the user's model file, its errors, data-defined scene families, and the
README's worked example (examples/arm4) end to end through the command line."""

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from mnp_drake.checkpoint import load_checkpoint
from mnp_drake.collision import make_world
from mnp_drake.robot import get_robot, robot_from_model, robot_reference

ARM4 = Path(__file__).resolve().parents[1] / "examples" / "arm4"
INERTIAL = (
    '<inertial><mass value="1"/>'
    '<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>'
)


def _urdf(tmp_path: Path, body: str, name: str = "robot.urdf") -> Path:
    path = tmp_path / name
    path.write_text(f'<?xml version="1.0"?>\n<robot name="r">{body}</robot>\n')
    return path


def _link(name: str, geometry: str = '<box size="0.1 0.1 0.3"/>') -> str:
    collision = f'<collision><origin xyz="0 0 0.15"/><geometry>{geometry}</geometry></collision>'
    return f'<link name="{name}">{INERTIAL}{collision}</link>'


def _revolute(
    name: str,
    parent: str,
    child: str,
    extra: str = "",
    kind: str = "revolute",
    limit: str = 'lower="-1.5" upper="1.5"',
) -> str:
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/><origin xyz="0 '
        "0 "
        '0.3"/>'
        f'<axis xyz="0 1 0"/><limit {limit} velocity="1" effort="5"/>{extra}</joint>'
    )


def test_a_spec_from_a_users_urdf_has_the_files_joint_limits():
    spec = get_robot(str(ARM4 / "arm4.urdf"))
    joints = {
        j.get("name"): j.find("limit")
        for j in ET.parse(ARM4 / "arm4.urdf").getroot().iter("joint")
        if j.get("type") == "revolute"
    }
    assert spec.name == "arm4" and spec.joint_names == tuple(joints)
    for i, name in enumerate(spec.joint_names):
        limit = joints[name]
        assert spec.lower[i] == float(limit.get("lower")) and spec.upper[i] == float(limit.get("upper"))
        assert spec.velocity_limits[i] == float(limit.get("velocity")) and spec.effort_limits[i] == float(
            limit.get("effort")
        )
    # the edge step is derived from the plant: no point moves more than twice the padding between two checks
    from mnp_drake.kinematics import motion_bounds

    world = make_world(spec)
    bounds = motion_bounds(
        world.plant,
        world.diagram.scene_graph().model_inspector(),
        world.model_instance,
        spec.lower_array,
        spec.upper_array,
    )
    assert np.max(np.linalg.norm(bounds.rates, axis=1)) * spec.edge_step_size == pytest.approx(
        2 * spec.env_collision_padding
    )


def test_an_srdfs_disabled_pairs_are_filtered():
    pairs = [
        (e.get("link1"), e.get("link2"))
        for e in ET.parse(ARM4 / "arm4.srdf").getroot().iter("disable_collisions")
    ]
    with_srdf = make_world(get_robot(robot_reference(ARM4 / "arm4.urdf", srdf=ARM4 / "arm4.srdf")))
    without = make_world(get_robot(str(ARM4 / "arm4.urdf")))
    for a, b in pairs:

        def body(w, n):
            return w.plant.GetBodyByName(n, w.model_instance)

        assert with_srdf.checker.IsCollisionFilteredBetween(body(with_srdf, a), body(with_srdf, b))
        assert not without.checker.IsCollisionFilteredBetween(body(without, a), body(without, b))


def test_a_mesh_only_robot_loads_obj_as_it_is_and_stl_and_dae_converted_once(tmp_path, monkeypatch):
    import trimesh

    monkeypatch.setenv("MNP_DRAKE_CACHE", str(tmp_path / "cache"))
    cube = trimesh.creation.box(extents=(0.2, 0.2, 0.2))
    for suffix in ("obj", "stl", "dae"):
        cube.export(tmp_path / f"link.{suffix}")
    for suffix in ("obj", "stl", "dae"):
        body = (
            '<link name="world"/>'
            + _link("a", f'<mesh filename="link.{suffix}"/>')
            + _revolute("j", "world", "a").replace('<origin xyz="0 0 0.3"/>', "")
        )
        path = _urdf(tmp_path, body, f"mesh_{suffix}.urdf")
        spec = robot_from_model(path)
        assert (spec.model_path == path) == (
            suffix == "obj"
        )  # the STL model is parsed from its converted copy
        from mnp_drake.scenes import Obstacle, Scene, ShapeKind

        world = make_world(spec, Scene((Obstacle(ShapeKind.SPHERE, (0.05,), (0.0, 0.0, 0.32)),)))
        assert world.is_free(np.zeros(1))
        touching = make_world(spec, Scene((Obstacle(ShapeKind.SPHERE, (0.05,), (0.0, 0.0, 0.2)),)))
        assert not touching.is_free(np.zeros(1))
    converted = sorted((tmp_path / "cache").rglob("*.obj"))
    assert len(converted) == 2
    robot_from_model(tmp_path / "mesh_stl.urdf")
    assert sorted((tmp_path / "cache").rglob("*.obj")) == converted  # converted once


@pytest.mark.parametrize(
    "case, body, match",
    [
        ("floating base", _link("a") + _link("b") + _revolute("j", "a", "b"), "'a' has a floating base"),
        (
            "no collision geometry",
            f'<link name="world"/><link name="a">{INERTIAL}</link>' + _revolute("j", "world", "a"),
            "no collision geometry",
        ),
    ],
)
def test_each_model_that_cannot_be_planned_names_what_is_wrong(tmp_path, case, body, match):
    with pytest.raises(ValueError, match=match):
        robot_from_model(_urdf(tmp_path, body))


def test_a_floating_base_is_welded_by_base_frame(tmp_path):
    path = _urdf(tmp_path, _link("a") + _link("b") + _revolute("j", "a", "b"))
    spec = get_robot(robot_reference(path, base_frame="a"))
    assert spec.joint_names == ("j",) and make_world(spec).is_free(np.zeros(1))


def test_a_data_defined_family_is_seeded_split_and_checked(tmp_path):
    from mnp_drake.family_files import DataFamily
    from mnp_drake.scenes import get_family

    family = get_family(str(ARM4 / "workcell.yaml"))
    assert family.split(0) == "seen" and family.split(family.num_seen) == "unseen"
    a, b = family.make(210), get_family(str(ARM4 / "workcell.yaml")).make(210)
    assert a == b and a != family.make(211)
    names = [o.name for o in a.obstacles]
    assert (
        "table_top" in names
        and any(n.startswith("shelf") for n in names)
        and any(n.startswith("cube") for n in names)
    )
    family.check_robot(get_robot(str(ARM4 / "arm4.urdf")))
    with pytest.raises(ValueError, match="2-D"):
        DataFamily(
            {
                "name": "f",
                "workspace_dim": 2,
                "objects": [{"kind": "box", "size": [1, 1, 1], "position": [0, 0, 0]}],
            }
        ).check_robot(get_robot("panda"))
    with pytest.raises(ValueError, match=r"objects\[0\].size"):
        DataFamily({"name": "f", "objects": [{"kind": "box", "size": [1, 1], "position": [0, 0, 0]}]})
    with pytest.raises(ValueError, match=r"objects\[0\]: unknown keys \['colour'\]"):
        DataFamily(
            {
                "name": "f",
                "objects": [{"kind": "sphere", "radius": 1, "position": [0, 0, 0], "colour": "red"}],
            }
        )
    with pytest.raises(ValueError, match="low .* is above high"):
        DataFamily(
            {
                "name": "f",
                "objects": [{"kind": "sphere", "radius": {"low": 2, "high": 1}, "position": [0, 0, 0]}],
            }
        )


def test_a_built_in_family_can_be_written_as_a_family_file():
    """simple2d as data: seven 5 m blocks with centres uniform in [-15, 15]² (its own seeds differ by
    name)."""
    from mnp_drake.family_files import DataFamily

    family = DataFamily(
        {
            "name": "simple2d_as_data",
            "workspace_dim": 2,
            "robots": ["point2d", "rigid2d", "link2", "link3"],
            "objects": [
                {
                    "kind": "box",
                    "name": "block",
                    "count": 7,
                    "size": [5, 5, 2],
                    "position": {"low": [-15, -15, 0], "high": [15, 15, 0]},
                }
            ],
        }
    )
    scene = family.make(3)
    centres = np.array([o.position for o in scene.obstacles])
    assert (
        len(scene.obstacles) == 7
        and np.all(np.abs(centres[:, :2]) <= 15)
        and all(o.size == (5.0, 5.0, 2.0) for o in scene.obstacles)
    )
    family.check_robot(get_robot("point2d"))
    with pytest.raises(ValueError, match="meant for"):
        family.check_robot(get_robot("point3d"))


def test_a_problem_file_may_name_a_model_file_relative_to_it(tmp_path):
    from mnp_drake.problems import load_problems

    spec = get_robot(str(ARM4 / "arm4.urdf"))
    world = make_world(spec)
    q = np.zeros(spec.dim)
    assert world.is_free(q)
    model = ARM4 / "arm4.urdf"
    (tmp_path / "models").mkdir()
    (tmp_path / "models" / "arm4.urdf").write_text(model.read_text())
    (tmp_path / "problems.json").write_text(
        json.dumps(
            {
                "format": "mnp_drake.problems",
                "version": 1,
                "robot": "models/arm4.urdf",
                "problems": [
                    {
                        "name": "empty",
                        "obstacles": [],
                        "queries": [{"start": q.tolist(), "goal": [0.5, 0.2, 0.1, 0.0]}],
                    }
                ],
            }
        )
    )
    problems = load_problems(tmp_path / "problems.json")
    assert Path(problems.robot) == (tmp_path / "models" / "arm4.urdf").resolve()
    assert problems.robot_spec().joint_names == spec.joint_names


def test_the_readme_worked_example_runs_end_to_end(tmp_path, capsys):
    """examples/arm4 through the command line: plan with RRT-Connect and BIT*, generate a small dataset on the
    workcell family, train a small MNP, plan with it (and its ablation), simulate, replay."""
    from mnp_drake.cli import main

    robot = ["--robot-model", str(ARM4 / "arm4.urdf"), "--srdf", str(ARM4 / "arm4.srdf")]
    scene = robot + ["--family", str(ARM4 / "workcell.yaml"), "--index", "210"]
    for planner in ("rrtconnect", "bitstar"):
        assert main(["plan", *scene, "--planner", planner, "--time-limit", "1", "--seed", "1"]) == 0
    data, run = tmp_path / "data", tmp_path / "run"
    assert (
        main(
            [
                "generate",
                *robot,
                "--family",
                str(ARM4 / "workcell.yaml"),
                "--env-start",
                "0",
                "--env-stop",
                "4",
                "--paths-per-env",
                "4",
                "--time-limit",
                "0.2",
                "--workers",
                "1",
                "--out",
                str(data),
            ]
        )
        == 0
    )
    assert main(["validate", str(data)]) == 0
    assert (
        main(
            [
                "train",
                "--data",
                str(data),
                "--kind",
                "mnp",
                "--preset",
                "tiny",
                "--epochs",
                "3",
                "--out",
                str(run),
            ]
        )
        == 0
    )
    plan = tmp_path / "plan.json"
    assert (
        main(
            [
                "plan",
                *scene,
                "--planner",
                "mnp",
                "--model",
                str(run / "best.pt"),
                "--time-limit",
                "5",
                "--json",
                str(plan),
            ]
        )
        == 0
    )
    assert (
        main(
            ["plan", *scene, "--planner", "uninformed", "--model", str(run / "best.pt"), "--time-limit", "5"]
        )
        == 0
    )
    out = capsys.readouterr().out
    assert (
        "arm4 MNP(RRT): solved" in out
        and "arm4 Uninformed(RRT): solved" in out
        and "arm4 BIT*: solved" in out
    )
    html = tmp_path / "replay.html"
    assert main(["simulate", str(plan), "--html", str(html)]) == 0
    assert "collision-free: True" in capsys.readouterr().out and html.stat().st_size > 10_000
    bench = tmp_path / "bench"
    assert (
        main(
            [
                "benchmark",
                *robot,
                "--family",
                str(ARM4 / "workcell.yaml"),
                "--planners",
                "mnp",
                "uninformed",
                "rrtconnect",
                "--model",
                f"arm4={run / 'best.pt'}",
                "--envs",
                "1",
                "--queries",
                "2",
                "--splits",
                "unseen",
                "--workers",
                "1",
                "--baseline-time-limit",
                "2",
                "--out",
                str(bench),
            ]
        )
        == 0
    )
    assert "| arm4 |" in (bench / "tables.md").read_text() and (bench / "time_arm4.png").is_file()
    # publish on a user's robot: tunes both spreads, records them in the checkpoint, writes the card in the
    # run
    assert (
        main(
            [
                "publish",
                "--run",
                str(run),
                "--name",
                "arm4_workcell",
                "--tune-envs",
                "1",
                "--eval-envs",
                "1",
                "--queries",
                "2",
            ]
        )
        == 0
    )
    from mnp_drake.models import model_profile

    recorded = load_checkpoint(run / "best.pt").data["profile"]
    sampling = model_profile(str(run / "best.pt")).options("mnp").sampling
    assert (sampling.sigma_scale, sampling.weight_temperature, sampling.rank_candidates) == (
        recorded["sigma_scale"],
        recorded["weight_temperature"],
        recorded["rank_candidates"],
    )
    u_sampling = model_profile(str(run / "best.pt")).options("uninformed").sampling
    assert (u_sampling.sigma_scale, u_sampling.rank_candidates) == (
        recorded["uninformed"]["sigma_scale"],
        recorded["uninformed"]["rank_candidates"],
    )
    card = (run / "arm4_workcell.md").read_text()
    assert (
        "Uninformed(RRT)" in card
        and "another environment's cloud" in card
        and "components with weight > 0.1" in card
    )
    # a checkpoint for the user's robot is refused for another robot
    assert main(["plan", "--family", "panda_cubes", "--planner", "mnp", "--model", str(run / "best.pt")]) == 2
