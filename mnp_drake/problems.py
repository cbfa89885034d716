"""Problem files: a versioned JSON format for a user's own scenes and queries.

Format (``"format": "mnp_drake.problems"``, ``"version": 1``)::

    {
      "format": "mnp_drake.problems",
      "version": 1,
      "robot": "panda",                       # a shipped robot name, or a model file / robot YAML (a relative
                                              # path is relative to the problem file)
      "welded_joints": {"panda_finger_joint1": 0.065, "panda_finger_joint2": 0.065},  # optional: the robot's
                                              # welded joints (spec.yaml) at other positions, m or rad
      "problems": [
        {
          "name": "box/0001",                 # unique within the file
          "family": "panda_cubes", "index": 3, "seed": 123,  # optional: where the scene came from
          "obstacles": [
            {"name": "base", "type": "box", "size": [0.7, 0.7, 0.04],
             "position": [0.57, 0.16, -0.49], "quaternion_wxyz": [1, 0, 0, 0]},
            {"name": "can", "type": "cylinder", "size": [0.03, 0.14], ...}   # cylinder/capsule: [radius,
            length]
          ],                                                                  # sphere: [radius]
          "point_cloud": [[x, y, z], ...],    # optional, (N, 2) or (N, 3), metres
          "queries": [{"start": [...], "goal": [...]}]   # configurations, the robot's joint order
        }
      ]
    }

Unknown keys are errors; every error names the field (``problems[2].queries[0].goal``) and what was expected.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from mnp_drake.files import atomic_write_text
from mnp_drake.robot import RobotSpec, available_robots, get_robot
from mnp_drake.scenes import Obstacle, Scene, ShapeKind

FORMAT_NAME = "mnp_drake.problems"
FORMAT_VERSION = 1


@dataclass(frozen=True)
class Query:
    """A start and a goal configuration, each shape (d,)."""

    start: np.ndarray
    goal: np.ndarray


@dataclass(frozen=True)
class SceneProblem:
    """One scene with its queries and, optionally, a given point cloud (N, 2|3): what a problem file holds per
    problem. (The problem types: a :class:`Query` is a start and a goal; a SceneProblem a scene and its
    queries; a :class:`ProblemSet` a file's scene problems for one robot; a
    :class:`~mnp_drake.planning.PlanningProblem` one query in a built world, what a planner plans.)"""

    name: str
    scene: Scene
    queries: tuple[Query, ...]
    point_cloud: np.ndarray | None = None


@dataclass(frozen=True)
class ProblemSet:
    """Problems for one robot: what a problem file holds.

    Attributes:
        robot: the robot's reference (a shipped robot's name, or a user's model; see mnp_drake.robot).
        problems: the scenes and their queries.
        welded_joints: (joint, position) pairs for the robot's welded joints where they differ from its spec
            (e.g. the Panda's fingers at MotionBenchMaker's 0.065 m); every world of the file is built so.
    """

    robot: str
    problems: tuple[SceneProblem, ...] = field(default_factory=tuple)
    welded_joints: tuple[tuple[str, float], ...] = ()

    def robot_spec(self) -> RobotSpec:
        """The robot the problems are for, with the file's welded-joint positions."""
        spec = get_robot(self.robot)
        return spec.with_welded_joints(dict(self.welded_joints)) if self.welded_joints else spec


def _expect_keys(obj: object, field_name: str, required: set[str], optional: set[str] = frozenset()) -> dict:
    if not isinstance(obj, dict):
        raise ValueError(f"{field_name}: expected an object, got {type(obj).__name__}")
    missing = required - set(obj)
    if missing:
        raise ValueError(f"{field_name}: missing keys {sorted(missing)}")
    unknown = set(obj) - required - set(optional)
    if unknown:
        raise ValueError(
            f"{field_name}: unknown keys {sorted(unknown)}; expected {sorted(required | set(optional))}"
        )
    return obj


def _numbers(value: object, field_name: str, n: int | None = None) -> list[float]:
    if not isinstance(value, list) or not all(
        isinstance(v, (int, float)) and not isinstance(v, bool) for v in value
    ):
        raise ValueError(f"{field_name}: expected a list of numbers, got {value!r}")
    if n is not None and len(value) != n:
        raise ValueError(f"{field_name}: expected {n} numbers, got {len(value)}")
    return [float(v) for v in value]


def _parse_obstacle(raw: object, field_name: str) -> Obstacle:
    ob = _expect_keys(raw, field_name, {"name", "type", "size", "position"}, {"quaternion_wxyz"})
    try:
        kind = ShapeKind(ob["type"])
    except ValueError:
        raise ValueError(
            f"{field_name}.type: expected one of {[k.value for k in ShapeKind]}, got {ob['type']!r}"
        ) from None
    try:
        return Obstacle(
            kind,
            tuple(_numbers(ob["size"], f"{field_name}.size")),
            tuple(_numbers(ob["position"], f"{field_name}.position", 3)),
            tuple(_numbers(ob.get("quaternion_wxyz", [1, 0, 0, 0]), f"{field_name}.quaternion_wxyz", 4)),
            str(ob["name"]),
        )
    except ValueError as exc:
        raise ValueError(f"{field_name}: {exc}") from None


def _parse_problem(raw: object, field_name: str, spec: RobotSpec) -> SceneProblem:
    pr = _expect_keys(
        raw, field_name, {"name", "obstacles", "queries"}, {"family", "index", "seed", "point_cloud"}
    )
    if not isinstance(pr["obstacles"], list):
        raise ValueError(f"{field_name}.obstacles: expected a list")
    obstacles = tuple(
        _parse_obstacle(o, f"{field_name}.obstacles[{i}]") for i, o in enumerate(pr["obstacles"])
    )
    try:
        scene = Scene(obstacles, pr.get("family"), pr.get("index"), pr.get("seed"))
    except ValueError as exc:
        raise ValueError(f"{field_name}: {exc}") from None
    cloud = None
    if pr.get("point_cloud") is not None:
        cloud = np.asarray(pr["point_cloud"], dtype=float) if isinstance(pr["point_cloud"], list) else None
        if (
            cloud is None
            or cloud.ndim != 2
            or cloud.shape[1] != spec.workspace_dim
            or not np.all(np.isfinite(cloud))
        ):
            raise ValueError(
                f"{field_name}.point_cloud: expected a list of finite [x, "
                f"y{', z' if spec.workspace_dim == 3 else ''}] "
                f"points ({spec.workspace_dim}-D for {spec.name})"
            )
    if not isinstance(pr["queries"], list):
        raise ValueError(f"{field_name}.queries: expected a list")
    queries = []
    for j, q in enumerate(pr["queries"]):
        qf = f"{field_name}.queries[{j}]"
        q = _expect_keys(q, qf, {"start", "goal"})
        queries.append(
            Query(
                spec.validate_configuration(_numbers(q["start"], f"{qf}.start"), f"{qf}.start"),
                spec.validate_configuration(_numbers(q["goal"], f"{qf}.goal"), f"{qf}.goal"),
            )
        )
    return SceneProblem(str(pr["name"]), scene, tuple(queries), cloud)


def _resolve_robot(reference: object, base_dir: Path | None) -> str:
    """A problem file's robot as a reference that does not depend on the working directory."""

    if not isinstance(reference, str) or not reference:
        raise ValueError(f"robot: expected a shipped robot name or a model file, got {reference!r}")
    if reference in available_robots() or reference.startswith("{") or base_dir is None:
        return reference
    path = Path(reference)
    resolved = path if path.is_absolute() else (base_dir / path).resolve()
    if not path.suffix and not resolved.exists():
        raise ValueError(
            f"robot: unknown robot {reference!r}: neither a shipped robot ({', '.join(available_robots())}) "
            "nor a model "
            "file"
        )
    return str(resolved)


def problems_from_dict(raw: object, base_dir: Path | None = None) -> ProblemSet:
    """Validate and parse the JSON object of a problem file (``base_dir``: the file's folder, against which a
    relative model path is read)."""
    top = _expect_keys(raw, "problem file", {"format", "version", "robot", "problems"}, {"welded_joints"})
    if top["format"] != FORMAT_NAME:
        raise ValueError(f"format: expected {FORMAT_NAME!r}, got {top['format']!r}")
    if top["version"] != FORMAT_VERSION:
        raise ValueError(f"version: this mnp_drake reads version {FORMAT_VERSION}, got {top['version']!r}")
    spec = get_robot(_resolve_robot(top["robot"], base_dir))
    welded = top.get("welded_joints") or {}
    if not isinstance(welded, dict) or not all(
        isinstance(v, (int, float)) and not isinstance(v, bool) for v in welded.values()
    ):
        raise ValueError(f"welded_joints: expected an object of joint name to position, got {welded!r}")
    welded = tuple((str(k), float(v)) for k, v in welded.items())
    spec = spec.with_welded_joints(dict(welded))
    if not isinstance(top["problems"], list):
        raise ValueError("problems: expected a list")
    problems = tuple(_parse_problem(p, f"problems[{i}]", spec) for i, p in enumerate(top["problems"]))
    names = [p.name for p in problems]
    if len(set(names)) != len(names):
        raise ValueError(f"problems: names must be unique, got duplicates in {names}")
    return ProblemSet(spec.reference, problems, welded)


def problems_to_dict(problem_set: ProblemSet) -> dict:
    """The JSON object of a problem file."""
    out = []
    for p in problem_set.problems:
        entry: dict = {"name": p.name}
        if p.scene.family is not None:
            entry["family"], entry["index"], entry["seed"] = p.scene.family, p.scene.index, p.scene.seed
        entry["obstacles"] = [o.to_dict() for o in p.scene.obstacles]
        if p.point_cloud is not None:
            entry["point_cloud"] = np.asarray(p.point_cloud).tolist()
        entry["queries"] = [{"start": q.start.tolist(), "goal": q.goal.tolist()} for q in p.queries]
        out.append(entry)
    top = {"format": FORMAT_NAME, "version": FORMAT_VERSION, "robot": problem_set.robot}
    if problem_set.welded_joints:
        top["welded_joints"] = dict(problem_set.welded_joints)
    return {**top, "problems": out}


def load_problems(path: str | os.PathLike) -> ProblemSet:
    """Read a problem file; a malformed one raises ValueError naming the path and the field."""
    path = Path(path)
    try:
        raw = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(
            f"{path}: not valid JSON (line {exc.lineno}, column {exc.colno}): {exc.msg}"
        ) from None
    try:
        return problems_from_dict(raw, path.resolve().parent)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None


def save_problems(problem_set: ProblemSet, path: str | os.PathLike) -> None:
    """Write a problem file atomically."""
    atomic_write_text(path, json.dumps(problems_to_dict(problem_set), indent=1))


# --- MotionBenchMaker
# -------------------------------------------------------------------------------------------

_MBM_SHAPES = {"box": ShapeKind.BOX, "cylinder": ShapeKind.CYLINDER, "sphere": ShapeKind.SPHERE}


def _mbm_scene(path: Path) -> Scene:
    raw = yaml.safe_load(path.read_text())
    obstacles = []
    for obj in raw.get("world", {}).get("collision_objects", []) or []:
        for k, (prim, pose) in enumerate(zip(obj["primitives"], obj["primitive_poses"])):
            kind = _MBM_SHAPES.get(prim["type"])
            if kind is None:
                raise ValueError(
                    f"{path}: primitive type {prim['type']!r} of {obj['id']}; expected box, cylinder or "
                    "sphere"
                )
            dims = [float(v) for v in prim["dimensions"]]
            size = (
                (dims[1], dims[0]) if kind is ShapeKind.CYLINDER else tuple(dims)
            )  # MoveIt: [height, radius]
            x, y, z, w = (float(v) for v in pose["orientation"])
            name = obj["id"] if len(obj["primitives"]) == 1 else f"{obj['id']}_{k}"
            obstacles.append(
                Obstacle(kind, size, tuple(float(v) for v in pose["position"]), (w, x, y, z), str(name))
            )
    return Scene(tuple(obstacles))


def _mbm_welded(path: Path, spec: RobotSpec) -> tuple[tuple[str, float], ...]:
    """The welded joints' positions (the fingers' opening) in a request's start state."""
    js = yaml.safe_load(path.read_text())["start_state"]["joint_state"]
    by_name = dict(zip(js["name"], js["position"]))
    return tuple((name, float(by_name.get(name, value))) for name, value in spec.welded_joints)


def _mbm_query(path: Path, spec: RobotSpec) -> Query:
    raw = yaml.safe_load(path.read_text())
    js = raw["start_state"]["joint_state"]
    by_name = dict(zip(js["name"], js["position"]))
    start = [float(by_name[j]) for j in spec.joint_names]
    goal_by_name = {
        c["joint_name"]: float(c["position"]) for c in raw["goal_constraints"][0]["joint_constraints"]
    }
    goal = [goal_by_name[j] for j in spec.joint_names]
    # Requests sit on the joint limits to the last digit; clip rounding (< 1e-6) into the limits.
    lo, hi = spec.lower_array, spec.upper_array
    start_arr, goal_arr = (np.clip(np.asarray(v), lo, hi) for v in (start, goal))
    return Query(
        spec.validate_configuration(start_arr, f"{path}: start"),
        spec.validate_configuration(goal_arr, f"{path}: goal"),
    )


def load_motionbenchmaker(set_dir: str | os.PathLike, *, limit: int | None = None) -> ProblemSet:
    """Import a MotionBenchMaker Panda set: ``sceneNNNN.yaml`` (MoveIt planning scene) and
    ``requestNNNN.yaml`` (start state and joint goal) pairs, one problem each, named ``<set>/<NNNN>``. The
    fingers' opening is read from the start states (MotionBenchMaker's robot: 0.065 m) and must be the same in
    every request."""
    set_dir = Path(set_dir)
    spec = get_robot("panda")
    scenes = sorted(set_dir.glob("scene*.yaml"))
    if not scenes:
        raise ValueError(
            f"{set_dir}: no sceneNNNN.yaml files; expected a MotionBenchMaker problem set folder"
        )
    problems, welded = [], None
    for scene_path in scenes[:limit]:
        number = scene_path.stem.removeprefix("scene")
        request_path = set_dir / f"request{number}.yaml"
        if not request_path.is_file():
            raise ValueError(f"{set_dir}: {scene_path.name} has no {request_path.name}")
        opening = _mbm_welded(request_path, spec)
        if welded is not None and opening != welded:
            raise ValueError(
                f"{request_path}: start_state: finger positions {dict(opening)} differ from the set's "
                f"{dict(welded)}"
            )
        welded = opening
        problems.append(
            SceneProblem(
                f"{set_dir.name}/{number}", _mbm_scene(scene_path), (_mbm_query(request_path, spec),)
            )
        )
    return ProblemSet("panda", tuple(problems), welded or ())
