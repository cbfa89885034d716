"""Plan files (JSON): one planned query with its scene, so that ``mnp-drake simulate`` can replay it.

{"format": "mnp_drake.plan", "version": 1, "robot": "panda", "welded_joints": {...},   # optional
 "problem": {...one problem of the problem-file format, with its single query...},
 "planner": "BIT*", "status": "solved", "planning_time": 0.41, "length": 3.2,
 "path": [[...], ...], "duration": 2.1}   # duration: optional, the smooth trajectory's seconds
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mnp_drake.files import atomic_write_text
from mnp_drake.paths import path_length
from mnp_drake.planning import PlanResult, PlanStatus
from mnp_drake.problems import ProblemSet, SceneProblem, problems_from_dict, problems_to_dict
from mnp_drake.robot import RobotSpec

PLAN_FORMAT = "mnp_drake.plan"
PLAN_VERSION = 1


@dataclass(frozen=True)
class PlanRecord:
    """A problem with one query and the plan made for it."""

    robot: str
    problem: SceneProblem
    planner: str
    status: PlanStatus
    planning_time: float
    path: np.ndarray | None
    welded_joints: tuple[tuple[str, float], ...] = ()
    duration: float | None = None
    """Seconds of the result's (smooth) trajectory, where it had one; ``simulate`` times the path again."""

    @classmethod
    def from_result(cls, robot: RobotSpec, problem: SceneProblem, result: PlanResult) -> PlanRecord:
        return cls(
            robot.reference,
            problem,
            result.planner,
            result.status,
            result.planning_time,
            result.path,
            robot.welded_joints,
            float(result.trajectory.end_time()) if result and result.world is not None else None,
        )

    def robot_spec(self) -> RobotSpec:
        """The robot as it was planned for (welded joints included)."""
        return ProblemSet(self.robot, (), self.welded_joints).robot_spec()


def save_plan(record: PlanRecord, path: str | os.PathLike) -> None:
    """Write a plan file atomically."""
    problem = problems_to_dict(ProblemSet(record.robot, (record.problem,)))["problems"][0]
    out = {
        "format": PLAN_FORMAT,
        "version": PLAN_VERSION,
        "robot": record.robot,
        **({"welded_joints": dict(record.welded_joints)} if record.welded_joints else {}),
        "problem": problem,
        "planner": record.planner,
        "status": record.status.value,
        "planning_time": record.planning_time,
        "length": None if record.path is None else path_length(record.path),
        "path": None if record.path is None else np.asarray(record.path).tolist(),
        **({} if record.duration is None else {"duration": record.duration}),
    }
    atomic_write_text(path, json.dumps(out, indent=1))


def load_plan(path: str | os.PathLike) -> PlanRecord:
    """Read a plan file; a malformed one raises ValueError naming the field."""
    path = Path(path)
    try:
        raw = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: not valid JSON (line {exc.lineno}): {exc.msg}") from None
    if not isinstance(raw, dict) or raw.get("format") != PLAN_FORMAT:
        raise ValueError(f"{path}: format: expected {PLAN_FORMAT!r}")
    if raw.get("version") != PLAN_VERSION:
        raise ValueError(f"{path}: version: expected {PLAN_VERSION}, got {raw.get('version')!r}")
    expected = {
        "format",
        "version",
        "robot",
        "problem",
        "planner",
        "status",
        "planning_time",
        "length",
        "path",
    }
    if not expected <= set(raw) <= expected | {"welded_joints", "duration"}:
        raise ValueError(
            f"{path}: expected keys {sorted(expected)} (and optionally welded_joints, duration), got "
            f"{sorted(raw)}"
        )
    problems = problems_from_dict(
        {
            "format": "mnp_drake.problems",
            "version": 1,
            "robot": raw["robot"],
            "problems": [raw["problem"]],
            **({"welded_joints": raw["welded_joints"]} if "welded_joints" in raw else {}),
        },
        path.resolve().parent,
    )
    try:
        status = PlanStatus(raw["status"])
    except ValueError:
        raise ValueError(
            f"{path}: status: expected one of {[s.value for s in PlanStatus]}, got {raw['status']!r}"
        ) from None
    plan_path = None
    if raw["path"] is not None:
        plan_path = np.asarray(raw["path"], dtype=float)
        d = len(problems.problems[0].queries[0].start)
        if plan_path.ndim != 2 or plan_path.shape[1] != d:
            raise ValueError(f"{path}: path: expected a list of {d}-number waypoints")
    return PlanRecord(
        problems.robot,
        problems.problems[0],
        str(raw["planner"]),
        status,
        float(raw["planning_time"]),
        plan_path,
        problems.welded_joints,
        None if raw.get("duration") is None else float(raw["duration"]),
    )
