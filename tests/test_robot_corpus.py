"""Real robot descriptions (robots/corpus.yaml, from the example-robot-data package) tried as a new user
would: load, sphere model, plan among boxes with RRT-Connect and the network-free planner, time, simulate,
replay."""

import importlib.metadata
import importlib.resources
from pathlib import Path

import numpy as np
import pytest
import yaml

from mnp_drake.robot import get_robot, robot_reference
from mnp_drake.robot_check import check_robot

CORPUS = yaml.safe_load((importlib.resources.files("mnp_drake.robots") / "corpus.yaml").read_text())
ROOT = Path(importlib.metadata.distribution(CORPUS["package"]).locate_file(CORPUS["folder"]))


def _marks(entry: dict) -> list:
    marks = [] if entry.get("quick") else [pytest.mark.corpus]
    if entry.get("known_issue"):
        marks.append(pytest.mark.xfail(reason=entry["known_issue"], strict=False))
    return marks


ENTRIES = [pytest.param(e, id=e["name"], marks=_marks(e)) for e in CORPUS["robots"]]


@pytest.mark.parametrize("entry", ENTRIES)
def test_a_real_description_loads_plans_and_simulates(entry, tmp_path, monkeypatch):
    monkeypatch.setenv("MNP_DRAKE_CACHE", str(tmp_path / "cache"))
    facts = {
        k: v
        for k, v in entry.items()
        if k in ("base_frame", "joints", "welded_joints", "auto_collision_filters")
    }
    if "srdf" in entry:
        facts["srdf"] = ROOT / entry["srdf"]
    spec = get_robot(robot_reference(ROOT / entry["model"], **facts))
    if "joints" in entry:
        assert spec.joint_names == tuple(entry["joints"])
    report = check_robot(spec, seed=0, html=tmp_path / "replay.html")
    assert report.spheres > 0, "the robot got no sphere model"
    assert report.boxes > 0 and report.planned and report.collision_free
    assert report.tracking_error < 0.05 and report.torque_ratio <= 1.0
    assert (tmp_path / "replay.html").stat().st_size > 10_000
    start, goal = report.query
    assert np.all(start >= spec.lower_array) and np.all(goal <= spec.upper_array)
