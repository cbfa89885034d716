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
    assert subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True).stdout.strip() == "False"


def test_inference_code_never_imports_training():
    for path in PACKAGE.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module or ""] if isinstance(node, ast.ImportFrom) else []
            assert not any(n.startswith("mnp_drake.training") for n in names), f"{path.name} imports {names}"


def test_cli_takes_negative_configurations_and_reports_its_version(capsys):
    import pytest

    from mnp_drake.cli import main

    code = main(["plan", "--family", "simple2d", "--index", "3", "--robot", "point2d", "--planner", "rrtconnect",
                 "--start", "-19.5,-19.5", "--goal", "19.5,-19.5", "--time-limit", "5"])
    out = capsys.readouterr().out
    assert code in (0, 1) and "point2d RRTConnect" in out  # parsed and planned (or the query is in collision)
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
