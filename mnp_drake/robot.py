"""Robot specs: joint names and limits, edge step and padding, read from `robots/<name>/spec.yaml` and the URDF.

Every planner, trajectory and training job reads the robot from a :class:`RobotSpec`; nothing hard-codes a robot.
"""

from __future__ import annotations

import dataclasses
import functools
import importlib.resources
import logging
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml
from pydrake.common.eigen_geometry import AngleAxis
from pydrake.math import RigidTransform
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import Joint, ModelInstanceIndex, PrismaticJoint, RevoluteJoint

logger = logging.getLogger(__name__)

_SPEC_KEYS = {
    "name",
    "model",
    "workspace_dim",
    "edge_step_size",
    "env_collision_padding",
    "self_collision_padding",
    "acceleration_limits",
    "default_family",
    "collision_filters",
    "welded_joints",
}


@dataclass(frozen=True)
class RobotSpec:
    """One robot: what the planners need to know about it.

    Attributes:
        name: registry name (``panda``, ``point2d``, ...).
        model_path: the URDF file.
        joint_names: the planned joints, in configuration order.
        lower, upper: position limits (m or rad), shape (d,).
        velocity_limits: (m/s or rad/s), shape (d,).
        acceleration_limits: (m/s² or rad/s²), shape (d,).
        effort_limits: (N or N·m), shape (d,).
        edge_step_size: interpolation step for edge collision checks, in configuration units (m or rad).
        env_collision_padding, self_collision_padding: padding added to collision geometry (m).
        workspace_dim: 2 for planar robots (obstacle clouds are 2-D), 3 otherwise.
        default_family: the scene family this robot is meant for.
        collision_filters: body-name pairs never checked against each other.
        welded_joints: (joint name, position) pairs: joints of the model that are not planned but welded at that
            position (m or rad) when the robot is added to a plant, such as the Panda's fingers at their opening.
            :meth:`with_welded_joints` gives the same robot welded elsewhere.
    """

    name: str
    model_path: Path
    joint_names: tuple[str, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    velocity_limits: tuple[float, ...]
    acceleration_limits: tuple[float, ...]
    effort_limits: tuple[float, ...]
    edge_step_size: float
    env_collision_padding: float
    self_collision_padding: float
    workspace_dim: int
    default_family: str
    collision_filters: tuple[tuple[str, str], ...] = ()
    welded_joints: tuple[tuple[str, float], ...] = ()

    @property
    def dim(self) -> int:
        """Configuration-space dimension d."""
        return len(self.joint_names)

    @property
    def lower_array(self) -> np.ndarray:
        return np.asarray(self.lower, dtype=float)

    @property
    def upper_array(self) -> np.ndarray:
        return np.asarray(self.upper, dtype=float)

    def add_to_plant(self, plant: MultibodyPlant) -> ModelInstanceIndex:
        """Parse the robot's URDF into ``plant`` (not finalized), weld its ``welded_joints`` at their positions,
        and return its model instance."""
        (instance,) = Parser(plant).AddModels(str(self.model_path))
        for name, position in self.welded_joints:
            _weld_joint(plant, plant.GetJointByName(name, instance), position)
        return instance

    def with_welded_joints(self, positions: Mapping[str, float]) -> "RobotSpec":
        """The same robot with some welded joints at other positions (m or rad), e.g. the Panda's fingers at
        MotionBenchMaker's 0.065 m: ``spec.with_welded_joints({"panda_finger_joint1": 0.065, ...})``."""
        current = dict(self.welded_joints)
        for name, value in positions.items():
            if name not in current:
                raise ValueError(f"welded_joints: {self.name} has no welded joint {name!r}; expected one of {sorted(current) or 'none'}")
            if not np.isfinite(value):
                raise ValueError(f"welded_joints.{name}: expected a finite position, got {value!r}")
            current[name] = float(value)
        return dataclasses.replace(self, welded_joints=tuple(current.items()))

    def validate_configuration(self, q: object, field: str) -> np.ndarray:
        """Return ``q`` as a float array of shape (d,), or raise ValueError naming ``field``.

        Checks the dimension, NaN/inf, and the joint limits (with a 1e-9 tolerance).
        """
        try:
            arr = np.asarray(q, dtype=float)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{field}: expected {self.dim} numbers for {self.name}, got {q!r}") from exc
        if arr.shape != (self.dim,):
            raise ValueError(
                f"{field}: expected shape ({self.dim},) for {self.name} ({', '.join(self.joint_names)}), "
                f"got shape {arr.shape}"
            )
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"{field}: contains NaN or inf: {arr.tolist()}")
        lo, hi = self.lower_array, self.upper_array
        bad = np.flatnonzero((arr < lo - 1e-9) | (arr > hi + 1e-9))
        if bad.size:
            i = int(bad[0])
            raise ValueError(
                f"{field}[{i}] = {arr[i]:.6g} is outside the limits [{lo[i]:.6g}, {hi[i]:.6g}] "
                f"of joint {self.joint_names[i]} of {self.name}"
            )
        return arr

    def normalize(self, q: np.ndarray) -> np.ndarray:
        """Map configurations (..., d) from the joint limits to [-1, 1]."""
        lo, hi = self.lower_array, self.upper_array
        return 2.0 * (np.asarray(q) - lo) / (hi - lo) - 1.0

    def denormalize(self, x: np.ndarray) -> np.ndarray:
        """Inverse of :meth:`normalize`."""
        lo, hi = self.lower_array, self.upper_array
        return lo + (np.asarray(x) + 1.0) * 0.5 * (hi - lo)

    def sample_uniform(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``n`` configurations uniform in the joint limits, shape (n, d)."""
        return rng.uniform(self.lower_array, self.upper_array, size=(n, self.dim))


def _weld_joint(plant: MultibodyPlant, joint: Joint, position: float) -> None:
    """Replace a one-dof joint of a plant that is not finalized by a weld at ``position`` (m or rad)."""
    if isinstance(joint, PrismaticJoint):
        X_FM = RigidTransform(np.asarray(joint.translation_axis()) * position)
    elif isinstance(joint, RevoluteJoint):
        X_FM = RigidTransform(AngleAxis(position, np.asarray(joint.revolute_axis())), np.zeros(3))
    else:
        raise ValueError(f"welded_joints: joint {joint.name()} is a {type(joint).__name__}; expected a prismatic or revolute joint")
    lo, hi = float(joint.position_lower_limits()[0]), float(joint.position_upper_limits()[0])
    if not lo - 1e-9 <= position <= hi + 1e-9:
        logger.debug("welding joint %s at %g, outside its limits [%g, %g]", joint.name(), position, lo, hi)
    X_PF = joint.frame_on_parent().GetFixedPoseInBodyFrame()
    X_CM = joint.frame_on_child().GetFixedPoseInBodyFrame()
    parent, child = joint.parent_body(), joint.child_body()
    plant.RemoveJoint(joint)
    plant.WeldFrames(parent.body_frame(), child.body_frame(), X_PF @ X_FM @ X_CM.inverse())


def _robots_root() -> importlib.resources.abc.Traversable:
    return importlib.resources.files("mnp_drake.robots")


def available_robots() -> tuple[str, ...]:
    """Names of the robots shipped in ``robots/`` (each a folder with a ``spec.yaml``)."""
    return tuple(sorted(p.name for p in _robots_root().iterdir() if p.is_dir() and (p / "spec.yaml").is_file()))


def _as_float_tuple(values: object, n: int, field: str) -> tuple[float, ...]:
    arr = np.asarray(values, dtype=float)
    if arr.shape != (n,) or not np.all(np.isfinite(arr)):
        raise ValueError(f"{field}: expected {n} finite numbers, got {values!r}")
    return tuple(float(v) for v in arr)


def load_spec_file(path: Path) -> RobotSpec:
    """Read a ``spec.yaml`` (and the URDF it names, for joint names and limits)."""
    raw = yaml.safe_load(Path(path).read_text())
    if not isinstance(raw, dict):
        raise ValueError(f"{path}: expected a mapping of spec keys")
    unknown = set(raw) - _SPEC_KEYS
    if unknown:
        raise ValueError(f"{path}: unknown keys {sorted(unknown)}; expected a subset of {sorted(_SPEC_KEYS)}")
    model_path = Path(path).parent / raw["model"]
    welded_raw = raw.get("welded_joints") or {}
    if not isinstance(welded_raw, dict):
        raise ValueError(f"{path}: welded_joints: expected a mapping of joint name to position")
    welded = tuple((str(k), float(v)) for k, v in welded_raw.items())
    plant = MultibodyPlant(0.0)
    instance = Parser(plant).AddModels(str(model_path))[0]
    for name, position in welded:
        if not plant.HasJointNamed(name, instance):
            raise ValueError(f"{path}: welded_joints: {model_path.name} has no joint {name!r}")
        _weld_joint(plant, plant.GetJointByName(name, instance), position)
    plant.Finalize()
    names, lower, upper, vel, effort = [], [], [], [], []
    for idx in plant.GetJointIndices(instance):
        joint = plant.get_joint(idx)
        if joint.num_positions() == 0:
            continue
        if joint.num_positions() != 1:
            raise ValueError(f"{model_path}: joint {joint.name()} has {joint.num_positions()} positions; expected 1")
        names.append(joint.name())
        lower.append(float(joint.position_lower_limits()[0]))
        upper.append(float(joint.position_upper_limits()[0]))
        vel.append(float(joint.velocity_upper_limits()[0]))
    for idx in plant.GetJointActuatorIndices(instance):
        effort.append(float(plant.get_joint_actuator(idx).effort_limit()))
    d = len(names)
    if not np.all(np.isfinite(lower + upper)):
        raise ValueError(f"{model_path}: every planned joint needs finite position limits")
    filters = tuple((str(a), str(b)) for a, b in raw.get("collision_filters", []) or [])
    return RobotSpec(
        name=str(raw["name"]),
        model_path=model_path,
        joint_names=tuple(names),
        lower=tuple(lower),
        upper=tuple(upper),
        velocity_limits=tuple(vel),
        acceleration_limits=_as_float_tuple(raw["acceleration_limits"], d, f"{path}: acceleration_limits"),
        effort_limits=tuple(effort) if len(effort) == d else tuple([np.inf] * d),
        edge_step_size=float(raw["edge_step_size"]),
        env_collision_padding=float(raw.get("env_collision_padding", 0.0)),
        self_collision_padding=float(raw.get("self_collision_padding", 0.0)),
        workspace_dim=int(raw["workspace_dim"]),
        default_family=str(raw["default_family"]),
        collision_filters=filters,
        welded_joints=welded,
    )


@functools.cache
def get_robot(name: str) -> RobotSpec:
    """The shipped robot ``name``; raises ValueError listing the known robots otherwise."""
    if name not in available_robots():
        raise ValueError(f"robot: unknown robot {name!r}; expected one of {', '.join(available_robots())}")
    with importlib.resources.as_file(_robots_root() / name / "spec.yaml") as spec_path:
        return load_spec_file(spec_path)
