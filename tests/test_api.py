"""The public API and the import boundaries."""

import ast
import subprocess
import sys
from pathlib import Path

import mnp_drake

PACKAGE = Path(mnp_drake.__file__).parent


def test_public_names_import_from_the_package_and_the_import_stays_cheap():
    for name in mnp_drake.__all__:
        assert getattr(mnp_drake, name) is not None, name
    probe = "import sys, mnp_drake; print(any(m in sys.modules for m in ('torch', 'pydrake', 'ompl')))"
    assert (
        subprocess.run(
            [sys.executable, "-c", probe], capture_output=True, text=True, check=True
        ).stdout.strip()
        == "False"
    )


def _imports(path: Path):
    """(node, imported module names) for every import statement of the Python file ``path``."""
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            yield node, [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            yield node, [node.module or ""]


def test_inference_code_never_imports_training():
    for path in PACKAGE.glob("*.py"):
        for _, names in _imports(path):
            assert not any(n.startswith("mnp_drake.training") for n in names), f"{path.name} imports {names}"


# The data flows one way: robots/scenes -> collision checker -> point cloud -> expert paths -> dataset ->
# model -> planner -> trajectory -> simulation/benchmark. A module may import only modules of its own stage or
# before. (Trajectories share the planning types' stage: a PlanResult hands its path out as a
# PiecewisePolynomial.)
STAGES = {
    "__init__": 0,
    "files": 0,
    "serialization": 0,
    "processes": 0,
    "robot": 1,
    "scenes": 1,
    "family_files": 1,
    "kinematics": 1,
    "meshes": 1,
    "spheres": 1,
    "descriptions": 1,
    "self_collision": 1,
    "collision": 2,
    "certified": 2,
    "paths": 2,
    "fastcheck": 2,
    "pointcloud": 3,
    "queries": 3,
    "problems": 3,
    "planning": 4,
    "options": 4,
    "online": 4,
    "repair": 4,
    "trajectory": 4,
    "ompl_planners": 4,
    "networks": 5,
    "checkpoint": 5,
    "models": 5,
    "samplers": 6,
    "learned_planners": 6,
    "planners": 6,
    "planfile": 6,
    "simulation": 7,
    "visualization": 7,
    "benchmark": 7,
    "reports": 7,
    "multimodality": 7,
    "audit": 7,
    "robot_check": 7,
    "cli": 8,
}


def test_no_module_imports_a_later_stage():
    modules = {p.stem for p in PACKAGE.glob("*.py")}
    assert modules == set(STAGES), f"give every module a stage: {sorted(modules ^ set(STAGES))}"
    for path in PACKAGE.glob("*.py"):
        for node, names in _imports(path):
            for name in names:
                other = name.split(".")[1] if name.startswith("mnp_drake.") else None
                if other in STAGES:
                    assert STAGES[other] <= STAGES[path.stem], (
                        f"{path.stem} (stage {STAGES[path.stem]}) imports {other} (stage {STAGES[other]}), "
                        f"line {node.lineno}"
                    )


def test_nothing_installed_imports_the_experiments():
    root = Path(__file__).parents[1]
    for folder in (PACKAGE, root / "training", root / "robots", root / "scripts", root / "examples"):
        for path in folder.rglob("*.py"):
            for _, names in _imports(path):
                assert not any(n.split(".")[0] == "experiments" for n in names), f"{path} imports {names}"


def test_training_and_robots_are_installed_where_their_import_names_say():
    """training/ and robots/ sit beside mnp_drake/ on disk but are installed as mnp_drake.training and
    mnp_drake.robots (pyproject's package-dir); the remap must hold in an installed package too."""
    import mnp_drake.robots
    import mnp_drake.training

    root = PACKAGE.parent
    assert Path(mnp_drake.training.__file__).resolve().parent in (root / "training", PACKAGE / "training")
    assert Path(mnp_drake.robots.__file__).resolve().parent in (root / "robots", PACKAGE / "robots")
    for path in Path(mnp_drake.training.__file__).parent.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                assert not node.module.startswith(("training", "robots")), (
                    f"{path.name}: import {node.module} (use mnp_drake.{node.module})"
                )


def test_cli_takes_negative_configurations_and_reports_its_version(capsys):
    import pytest

    from mnp_drake.cli import main

    code = main(
        [
            "plan",
            "--family",
            "simple2d",
            "--index",
            "3",
            "--robot",
            "point2d",
            "--planner",
            "rrtconnect",
            "--start",
            "-19.5,-19.5",
            "--goal",
            "19.5,-19.5",
            "--time-limit",
            "5",
        ]
    )
    out = capsys.readouterr().out
    assert (
        code in (0, 1) and "point2d RRT-Connect" in out
    )  # parsed and planned (or the query is in collision)
    with pytest.raises(SystemExit):
        main(["--version"])
    assert mnp_drake.__version__ in capsys.readouterr().out


def test_a_missing_file_is_one_line_not_a_traceback(capsys, tmp_path):
    from mnp_drake.cli import main

    assert main(["simulate", str(tmp_path / "nofile.json")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("mnp-drake simulate: error:") and "nofile.json" in err and "Traceback" not in err


def test_learned_planner_in_an_obstacle_free_world_plans_the_straight_line(tiny_checkpoint):
    import numpy as np

    from mnp_drake.checkpoint import load_checkpoint
    from mnp_drake.collision import make_world
    from mnp_drake.learned_planners import MnpPlanner

    world = make_world("point2d", None)
    planner = MnpPlanner(load_checkpoint(tiny_checkpoint("point2d")), world=world)
    result = planner.plan(np.array([-5.0, -5.0]), np.array([5.0, 5.0]))
    assert result and len(result.path) == 2 and result.stats.network_calls == 0


def test_every_command_has_a_description_and_every_option_a_help_text_with_its_default():
    import argparse

    from mnp_drake.cli import build_parser

    parser = build_parser()
    commands = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    assert {
        "plan",
        "simulate",
        "benchmark",
        "generate",
        "train",
        "publish",
        "scene",
        "export",
        "demo",
    } <= set(commands.choices)
    for name, sub in commands.choices.items():
        assert sub.description and "\n" not in sub.description, name
        for action in sub._actions:
            if isinstance(action, argparse._HelpAction):
                continue
            assert action.help, f"{name} {action.option_strings or action.dest}: no help text"
        text = " ".join(sub.format_help().split())
        shown = [
            a
            for a in sub._actions
            if a.default is not None
            and a.default is not False
            and a.default is not argparse.SUPPRESS
            and a.default != []
            and "%(default)" not in (a.help or "")
        ]
        for a in shown:
            assert f"(default: {a.default})" in text, (
                f"{name} {a.option_strings}: default {a.default!r} not shown"
            )
