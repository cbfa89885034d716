"""Robot specs: joint names and limits, edge step and padding, from a robot's model file (URDF or SDF) and an
optional YAML of the facts a model file does not hold.

Every planner, trajectory and training job reads the robot from a :class:`RobotSpec`. A robot is named by a
*reference* string that :func:`get_robot` resolves: a shipped robot's name (``panda``, a folder of ``robots/``
with a ``spec.yaml``), the path of a model file (``arm.urdf``, ``arm.sdf``), the path of a robot YAML (the
keys of ``spec.yaml``, only ``model`` required), or an inline YAML mapping of those keys
(``{model: /abs/arm.urdf, srdf: /abs/arm.srdf, base_frame: base_link}``, what :func:`robot_reference` writes).
"""

from __future__ import annotations

import dataclasses
import functools
import importlib.resources
import logging
import xml.etree.ElementTree as ET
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

from mnp_drake.descriptions import DescriptionOptions, drake_readable_description
from mnp_drake.kinematics import motion_bounds
from mnp_drake.self_collision import auto_collision_filters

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
    "srdf",
    "base_frame",
    "velocity_limits",
    "cloud_points",
    "workspace_extent",
    "planner_range",
    "package_paths",
    "xacro_args",
    "joints",
    "group",
    "continuous_range",
    "collision_from_visual",
    "auto_collision_filters",
}
DEFAULT_CLOUD_POINTS = {2: 1400, 3: 1000}
"""The paper's obstacle-cloud sizes by workspace dimension (a robot YAML's ``cloud_points`` overrides
them)."""

DEFAULT_ACCELERATION_LIMIT = 10.0
"""Acceleration limit (m/s² or rad/s²) of every joint of a model file whose robot YAML gives none."""
DEFAULT_PADDING = 0.005
"""Collision padding (m) of a model file whose robot YAML gives none; its edge step is then chosen so that no
point of the robot moves more than twice the padding between two checked configurations."""
MODEL_SUFFIXES = (".urdf", ".sdf", ".xml", ".xacro")
DEFAULT_CONTINUOUS_RANGE = float(np.pi)
"""A continuous joint is planned over [-range, range] (rad) unless a robot YAML's ``continuous_range`` says
otherwise."""


@dataclass(frozen=True)
class RobotSpec:
    """One robot: what the planners need to know about it.

    Attributes:
        name: registry name (``panda``, ``point2d``, ...).
        model_path: the URDF or SDF file Drake parses (for a model with STL or DAE meshes, its converted
            copy); None for a robot read from a caller's plant.
        joint_names: the planned joints, in configuration order.
        lower, upper: position limits (m or rad), shape (d,).
        velocity_limits: (m/s or rad/s), shape (d,).
        acceleration_limits: (m/s² or rad/s²), shape (d,).
        effort_limits: (N or N·m), shape (d,).
        edge_step_size: interpolation step for edge collision checks, in configuration units (m or rad).
        env_collision_padding, self_collision_padding: padding added to collision geometry (m).
        workspace_dim: 2 for planar robots (obstacle clouds are 2-D), 3 otherwise.
        default_family: the scene family this robot is meant for ("" for a user's robot without one).
        collision_filters: body-name pairs never checked against each other.
        welded_joints: (joint name, position) pairs: joints of the model that are not planned but welded at
            that position (m or rad) when the robot is added to a plant, such as the Panda's fingers at their
            opening. :meth:`with_welded_joints` gives the same robot welded elsewhere.
        base_frame: a frame of the model welded to the world when the robot is added to a plant (for a model
            whose base is not welded in the file); None: the file welds it.
        reference: the string :func:`get_robot` resolves to this robot (its name for a shipped robot), what
            checkpoints, datasets and problem files record.
        cloud_points: how many points an obstacle cloud of this robot's scenes has (the paper: 1400 planar,
            1000 in 3-D, 500 for the Panda).
        workspace_extent: half-width (m) of the region the robot works in: networks divide clouds by it. A
            model file's default is the robot's reach from its first joint.
        planner_range: the longest step (configuration units) OMPL's tree planners (RRT, RRT-Connect, RRT*,
            Informed-RRT*) extend by, where their options give none; 0 keeps OMPL's default, a fifth of the
            joint-limit box's diagonal (2.6 rad for the Panda).
    """

    name: str
    model_path: Path | None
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
    base_frame: str | None = None
    reference: str = ""
    cloud_points: int = 0
    workspace_extent: float = 1.0
    planner_range: float = 0.0

    def __post_init__(self) -> None:
        if not self.reference:
            object.__setattr__(self, "reference", self.name)
        if self.cloud_points <= 0:
            object.__setattr__(self, "cloud_points", DEFAULT_CLOUD_POINTS[self.workspace_dim])
        if not (np.isfinite(self.workspace_extent) and self.workspace_extent > 0):
            raise ValueError(
                f"workspace_extent: expected a positive half-width in metres, got {self.workspace_extent!r}"
            )
        if not (np.isfinite(self.planner_range) and self.planner_range >= 0):
            raise ValueError(
                "planner_range: expected a step >= 0 in configuration units (0: OMPL's default), got "
                f"{self.planner_range!r}"
            )

    @property
    def is_shipped(self) -> bool:
        """Whether this is one of the robots in ``robots/`` (its reference is its name)."""
        return self.reference == self.name and self.name in available_robots()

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

    def add_to_plant(self, plant: MultibodyPlant, *, actuated: bool = False) -> ModelInstanceIndex:
        """Parse the robot's model file into ``plant`` (not finalized), weld its ``base_frame`` and
        ``welded_joints``, and return its model instance. ``actuated``: give every planned joint that the file
        leaves without an actuator (a URDF joint without a transmission) one with the joint's effort limit, as
        a simulated controller needs."""
        if self.model_path is None:
            raise ValueError(
                f"robot: {self.name} was read from a caller's plant and has no model file to add to another"
            )
        before = set(plant.GetConstraintIds())
        (instance,) = Parser(plant).AddModels(str(self.model_path))
        _drop_mimic_constraints(plant, before)
        if self.base_frame is not None:
            plant.WeldFrames(plant.world_frame(), plant.GetFrameByName(self.base_frame, instance))
        for name, position in self.welded_joints:
            _weld_joint(plant, plant.GetJointByName(name, instance), position)
        if actuated:
            actuators = [plant.get_joint_actuator(a) for a in plant.GetJointActuatorIndices()]
            driven = {a.joint().name() for a in actuators if a.model_instance() == instance}
            for name, effort in zip(self.joint_names, self.effort_limits):
                if name not in driven:
                    plant.AddJointActuator(
                        f"{name}_actuator", plant.GetJointByName(name, instance), float(effort)
                    )
        return instance

    def with_welded_joints(self, positions: Mapping[str, float]) -> RobotSpec:
        """The same robot with some welded joints at other positions (m or rad), e.g. the Panda's fingers at
        MotionBenchMaker's 0.065 m: ``spec.with_welded_joints({"panda_finger_joint1": 0.065, ...})``."""
        current = dict(self.welded_joints)
        for name, value in positions.items():
            if name not in current:
                raise ValueError(
                    f"welded_joints: {self.name} has no welded joint {name!r}; expected one of "
                    f"{sorted(current) or 'none'}"
                )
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
        return normalize_configurations(q, self.lower_array, self.upper_array)

    def denormalize(self, x: np.ndarray) -> np.ndarray:
        """Inverse of :meth:`normalize`."""
        lo, hi = self.lower_array, self.upper_array
        return lo + (np.asarray(x) + 1.0) * 0.5 * (hi - lo)

    def sample_uniform(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``n`` configurations uniform in the joint limits, shape (n, d)."""
        return rng.uniform(self.lower_array, self.upper_array, size=(n, self.dim))


def normalize_configurations(q: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """Configurations (..., d) mapped from the limits [lower, upper] (d,) to [-1, 1]: the networks' units."""
    return 2.0 * (np.asarray(q) - lower) / (upper - lower) - 1.0


def _drop_mimic_constraints(plant: MultibodyPlant, before: set) -> None:
    """Remove the coupler constraints Drake's parser made of the model's ``<mimic>`` tags (those not in
    ``before``): a mimic joint is welded where its leader's position puts it (:func:`_joint_plan`), so its
    constraint has nothing left to couple, and Drake removes no joint that a constraint holds."""
    for constraint in plant.GetConstraintIds():
        if constraint not in before:
            plant.RemoveConstraint(constraint)


def _weld_joint(plant: MultibodyPlant, joint: Joint, position: float) -> None:
    """Replace a one-dof joint of a plant that is not finalized by a weld at ``position`` (m or rad)."""
    if isinstance(joint, PrismaticJoint):
        X_FM = RigidTransform(np.asarray(joint.translation_axis()) * position)
    elif isinstance(joint, RevoluteJoint):
        X_FM = RigidTransform(AngleAxis(position, np.asarray(joint.revolute_axis())), np.zeros(3))
    else:
        raise ValueError(
            f"welded_joints: joint {joint.name()} is a {type(joint).__name__}; expected a prismatic or "
            "revolute joint"
        )
    lo, hi = float(joint.position_lower_limits()[0]), float(joint.position_upper_limits()[0])
    if not lo - 1e-9 <= position <= hi + 1e-9:
        logger.debug("welding joint %s at %g, outside its limits [%g, %g]", joint.name(), position, lo, hi)
    X_PF = joint.frame_on_parent().GetFixedPoseInBodyFrame()
    X_CM = joint.frame_on_child().GetFixedPoseInBodyFrame()
    parent, child = joint.parent_body(), joint.child_body()
    for index in plant.GetJointActuatorIndices():
        if plant.get_joint_actuator(index).joint().index() == joint.index():
            plant.RemoveJointActuator(plant.get_joint_actuator(index))
    plant.RemoveJoint(joint)
    plant.WeldFrames(parent.body_frame(), child.body_frame(), X_PF @ X_FM @ X_CM.inverse())


def robots_root() -> importlib.resources.abc.Traversable:
    """The installed package's ``robots/`` folder (the shipped robots' folders and ``models.yaml``)."""
    return importlib.resources.files("mnp_drake.robots")


def available_robots() -> tuple[str, ...]:
    """Names of the robots shipped in ``robots/`` (each a folder with a ``spec.yaml``)."""
    return tuple(
        sorted(p.name for p in robots_root().iterdir() if p.is_dir() and (p / "spec.yaml").is_file())
    )


def _as_float_tuple(values: object, n: int, field: str) -> tuple[float, ...]:
    arr = np.asarray(values, dtype=float)
    if arr.shape != (n,) or not np.all(np.isfinite(arr)):
        raise ValueError(f"{field}: expected {n} finite numbers, got {values!r}")
    return tuple(float(v) for v in arr)


def _read_srdf(path: Path) -> tuple[tuple[str, str], ...]:
    """The ``disable_collisions`` link pairs of an SRDF file."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as exc:
        raise ValueError(f"srdf: cannot read {path}: {exc}") from exc
    pairs = []
    for element in root.iter("disable_collisions"):
        a, b = element.get("link1"), element.get("link2")
        if not a or not b:
            raise ValueError(f"srdf: {path}: a disable_collisions element needs link1 and link2")
        pairs.append((a, b))
    return tuple(pairs)


@dataclass(frozen=True)
class _UrdfJoint:
    name: str
    kind: str
    parent: str
    child: str
    lower: float
    upper: float
    effort: float
    mimic: tuple[str, float, float] | None  # (leader, multiplier, offset)


def _urdf_joints(model_path: Path) -> dict[str, _UrdfJoint]:
    """A URDF's joints by name (empty for an SDF): type, links, limits, ``<limit effort>`` (Drake keeps effort
    limits only for joints with a transmission) and mimic."""
    if model_path.suffix.lower() != ".urdf":
        return {}
    try:
        root = ET.parse(model_path).getroot()
    except ET.ParseError as exc:
        raise ValueError(f"model: {model_path} is not valid XML: {exc}") from exc
    out = {}
    for j in root.iter("joint"):
        if j.find("parent") is None or j.find("child") is None:
            continue  # a transmission's <joint>
        limit, mimic = j.find("limit"), j.find("mimic")

        def number(el, key, default):
            return float(el.get(key, default)) if el is not None else float(default)

        out[j.get("name", "?")] = _UrdfJoint(
            j.get("name", "?"),
            j.get("type", "fixed"),
            j.find("parent").get("link", ""),
            j.find("child").get("link", ""),
            number(limit, "lower", "nan"),
            number(limit, "upper", "nan"),
            number(limit, "effort", "inf"),
            None
            if mimic is None
            else (mimic.get("joint", ""), number(mimic, "multiplier", 1.0), number(mimic, "offset", 0.0)),
        )
    return out


def _srdf_group(path: Path, group: str, joints: Mapping[str, _UrdfJoint]) -> list[str]:
    """The joints of an SRDF planning group (its ``<joint>``s, ``<chain>``s and subgroups)."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as exc:
        raise ValueError(f"srdf: cannot read {path}: {exc}") from exc
    groups = {g.get("name"): g for g in root.findall("group")}
    if group not in groups:
        raise ValueError(f"group: {path.name} has no group {group!r}; expected one of {sorted(groups)}")
    parent_joint = {j.child: j for j in joints.values()}
    out: list[str] = []
    for element in groups[group]:
        if element.tag == "joint":
            out.append(element.get("name", ""))
        elif element.tag == "chain":
            chain, link = [], element.get("tip_link")
            while link != element.get("base_link"):
                if link not in parent_joint:
                    raise ValueError(
                        f"group: {path.name}: chain {element.get('base_link')} -> {element.get('tip_link')} "
                        "is not a chain of the model"
                    )
                chain.append(parent_joint[link].name)
                link = parent_joint[link].parent
            out.extend(reversed(chain))
        elif element.tag == "group":
            out.extend(_srdf_group(path, element.get("name", ""), joints))
    return [n for n in dict.fromkeys(out) if n in joints and joints[n].kind not in ("fixed", "floating")]


def _joint_plan(
    joints: Mapping[str, _UrdfJoint], facts: Mapping[str, object], model_name: str
) -> dict[str, float]:
    """The joints welded (name → position) for the planning group the facts give: every movable joint outside
    ``joints`` (or the SRDF ``group``) at its ``welded_joints`` value, else at zero clipped into its limits; a
    mimic joint at its leader's welded position times its multiplier plus its offset."""
    welded = dict(_welded_joints(facts))
    movable = [j for j in joints.values() if j.kind in ("revolute", "prismatic", "continuous")]
    group: list[str] | None = None
    if facts.get("joints"):
        group = [str(n) for n in facts["joints"]]  # type: ignore[union-attr]
    elif facts.get("group"):
        if not facts.get("srdf"):
            raise ValueError("group: a planning group is read from an SRDF; give srdf (--srdf) too")
        group = _srdf_group(Path(str(facts["srdf"])), str(facts["group"]), joints)
    if group is not None:
        for n in group:
            if n not in joints or joints[n].kind not in ("revolute", "prismatic", "continuous"):
                raise ValueError(
                    f"joints: {model_name} has no revolute, prismatic or continuous joint {n!r}; "
                    f"expected some of {[j.name for j in movable]}"
                )
    out: dict[str, float] = {}

    def default(j: _UrdfJoint) -> float:
        lo = j.lower if np.isfinite(j.lower) and j.kind != "continuous" else -np.inf
        hi = j.upper if np.isfinite(j.upper) and j.kind != "continuous" else np.inf
        return float(np.clip(0.0, lo, hi))

    leaders_first = sorted(movable, key=lambda j: j.mimic is not None)
    for j in leaders_first:
        planned = j.name not in welded and (group is None or j.name in group)
        if j.mimic is not None:
            if group is not None and j.name in group:
                raise ValueError(
                    f"joints: {j.name!r} mimics {j.mimic[0]!r}; it cannot be planned on its own (leave it "
                    "out)"
                )
            leader, multiplier, offset = j.mimic
            if j.name in welded:
                out[j.name] = welded[j.name]
            elif leader in out:
                out[j.name] = multiplier * out[leader] + offset
            else:
                out[j.name] = default(j)
                logger.warning(
                    "%s: joint %r mimics %r, which is planned; it is welded at %g (give --weld %s=VALUE)",
                    model_name,
                    j.name,
                    leader,
                    out[j.name],
                    j.name,
                )
            continue
        if not planned:
            out[j.name] = welded.get(j.name, default(j))
    return out


def _step_and_reach(
    plant: MultibodyPlant,
    instance: ModelInstanceIndex,
    inspector,
    lower: np.ndarray,
    upper: np.ndarray,
    motion: float,
) -> tuple[float, float]:
    """From the plant's motion bounds: the edge step (configuration units) at which no point of the robot's
    collision geometry moves farther than ``motion`` (m) between two checked configurations, and the reach
    (m): the largest distance of a robot point from a joint axis."""

    bounds = motion_bounds(plant, inspector, instance, lower, upper)
    worst = float(np.max(np.linalg.norm(bounds.rates, axis=1)))
    reach = float(np.max(bounds.rates)) if bounds.rates.size else 1.0
    return (motion / worst if worst > 0 else 0.05), (reach if reach > 0 else 1.0)


def _planned_joints(
    plant: MultibodyPlant,
    instance: ModelInstanceIndex,
    model_path: Path,
    continuous_range: float = DEFAULT_CONTINUOUS_RANGE,
) -> tuple[list[str], list[float], list[float], list[float], list[float]]:
    """Names, position limits, velocity and effort limits of the robot's one-dof joints, in configuration
    order; ValueError naming the joint or body for a model that cannot be planned."""
    floating = [
        plant.get_body(b).name()
        for b in plant.GetFloatingBaseBodies()
        if plant.get_body(b).model_instance() == instance
    ]
    if floating:
        raise ValueError(
            f"model: {model_path.name}: body {floating[0]!r} has a floating base; weld it (base_frame, "
            f"--base-frame NAME) or add a fixed joint to the world in the file"
        )
    names, lower, upper, vel = [], [], [], []
    for idx in plant.GetJointIndices(instance):
        joint = plant.get_joint(idx)
        if joint.num_positions() == 0:
            continue
        if joint.num_positions() != 1:
            raise ValueError(
                f"model: {model_path.name}: joint {joint.name()!r} is a {type(joint).__name__} with "
                f"{joint.num_positions()} positions; expected one-dof joints"
            )
        lo, hi = float(joint.position_lower_limits()[0]), float(joint.position_upper_limits()[0])
        if not (np.isfinite(lo) and np.isfinite(hi)):
            if not isinstance(joint, RevoluteJoint):
                raise ValueError(
                    f"model: {model_path.name}: joint {joint.name()!r} has no position limits; "
                    f"give it <limit lower=... upper=...> or weld it (welded_joints, --weld)"
                )
            lo, hi = max(lo, -continuous_range), min(hi, continuous_range)
        names.append(joint.name())
        lower.append(lo)
        upper.append(hi)
        vel.append(float(joint.velocity_upper_limits()[0]))
    if plant.num_positions() != len(names):
        raise ValueError(
            f"model: {model_path.name}: the plant has {plant.num_positions()} positions, {len(names)} of "
            "them "
            "the robot's"
        )
    if not names:
        raise ValueError(f"model: {model_path.name} has no joint to plan")
    effort_by_joint = {
        plant.get_joint_actuator(a).joint().name(): float(plant.get_joint_actuator(a).effort_limit())
        for a in plant.GetJointActuatorIndices(instance)
    }
    effort = [effort_by_joint.get(n, np.inf) for n in names]
    if not any(
        plant.GetCollisionGeometriesForBody(plant.get_body(b)) for b in plant.GetBodyIndices(instance)
    ):
        raise ValueError(f"model: {model_path.name} has no collision geometry; nothing could be checked")
    return names, lower, upper, vel, effort


def robot_from_model(
    model: str | Path, facts: Mapping[str, object] | None = None, *, reference: str | None = None
) -> RobotSpec:
    """A robot from its model file (URDF or SDF; meshes in OBJ, glTF or VTK, or STL and DAE, which are
    converted once to OBJ: :mod:`mnp_drake.meshes`) and ``facts``: the keys
    of a ``spec.yaml``, each optional (``srdf``: a file whose ``disable_collisions`` pairs are filtered;
    ``base_frame``: a frame welded to the world; ``acceleration_limits``: one per joint, default
    :data:`DEFAULT_ACCELERATION_LIMIT`; ``velocity_limits``: where the file has none; ``edge_step_size`` and
    the paddings: default :data:`DEFAULT_PADDING` and an edge step from the plant's motion bounds).

    A description as ROS users have it is repaired in a cached copy (:mod:`mnp_drake.descriptions`: xacro with
    ``xacro_args``, ``package://`` URIs with ``package_paths``, undefined materials, STL/DAE meshes;
    ``collision_from_visual``). With ``auto_collision_filters``, the body pairs in collision at the default
    configuration or nearly always are never checked (:mod:`mnp_drake.self_collision`), for a description
    that ships no SRDF. The planning group is ``joints`` (names), or the SRDF's ``group``, else every
    movable joint; the others are welded at their ``welded_joints`` value or at zero clipped into their
    limits, a mimic joint at its leader's position times its multiplier plus its offset. A continuous joint is
    planned over [-continuous_range, continuous_range] (default pi).

    Joint names, position, velocity and effort limits come from the model. Raises ValueError naming the joint
    or body for what cannot be planned: a floating base, a mimic joint in the group, no collision geometry.
    """
    facts = dict(facts or {})
    unknown = set(facts) - _SPEC_KEYS
    if unknown:
        raise ValueError(f"robot: unknown keys {sorted(unknown)}; expected a subset of {sorted(_SPEC_KEYS)}")
    model_path = Path(model)
    if not model_path.is_file():
        raise ValueError(f"model: no such file {model_path}")
    if model_path.suffix.lower() not in MODEL_SUFFIXES:
        raise ValueError(
            f"model: {model_path.name}: expected a URDF or SDF file ({', '.join(MODEL_SUFFIXES)})"
        )
    from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
    from pydrake.systems.framework import DiagramBuilder

    options = DescriptionOptions(
        package_paths={str(k): str(v) for k, v in dict(facts.get("package_paths") or {}).items()},
        xacro_args={str(k): str(v) for k, v in dict(facts.get("xacro_args") or {}).items()},
        collision_from_visual=bool(facts.get("collision_from_visual", False)),
    )
    parsed = drake_readable_description(model_path, options)
    joints = _urdf_joints(parsed)
    file_efforts = {j.name: j.effort for j in joints.values()}
    welded = tuple(_joint_plan(joints, facts, model_path.name).items()) if joints else _welded_joints(facts)
    facts["welded_joints"] = dict(welded)
    base_frame = facts.get("base_frame")
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
    try:
        (instance,) = Parser(plant).AddModels(str(parsed))
    except (RuntimeError, ValueError) as exc:
        raise ValueError(f"model: Drake cannot parse {model_path.name}: {str(exc).splitlines()[0]}") from exc
    _drop_mimic_constraints(plant, set())
    if base_frame is not None:
        if not plant.HasFrameNamed(str(base_frame), instance):
            raise ValueError(f"base_frame: {model_path.name} has no frame {base_frame!r}")
        plant.WeldFrames(plant.world_frame(), plant.GetFrameByName(str(base_frame), instance))
    for name, position in welded:
        if not plant.HasJointNamed(name, instance):
            raise ValueError(f"welded_joints: {model_path.name} has no joint {name!r}")
        _weld_joint(plant, plant.GetJointByName(name, instance), position)
    plant.Finalize()
    if facts.get("auto_collision_filters"):
        _, lower, upper, _, _ = _planned_joints(
            plant, instance, model_path, float(facts.get("continuous_range", DEFAULT_CONTINUOUS_RANGE))
        )
        found = auto_collision_filters(
            builder.Build(), plant, scene_graph, lower, upper, _self_padding(facts), parsed
        )
        facts["collision_filters"] = [*(facts.get("collision_filters") or []), *found]
    return _spec_from_plant(
        plant,
        scene_graph.model_inspector(),
        instance,
        facts,
        model_path=parsed,
        name=str(facts.get("name") or model_path.name.split(".")[0]),
        reference=reference or str(model_path),
        file_efforts=file_efforts,
    )


def robot_from_plant(
    plant: MultibodyPlant,
    scene_graph_inspector,
    instance: ModelInstanceIndex,
    facts: Mapping[str, object] | None = None,
    *,
    name: str | None = None,
) -> RobotSpec:
    """A robot from a caller's finalized plant (for example a ``SceneGraphCollisionChecker`` 's), whose
    positions are exactly the robot's one-dof joints; ``facts`` as in :func:`robot_from_model`. The spec has
    no model file: it plans on that plant, but cannot be added to another (:meth:`RobotSpec.add_to_plant`)."""
    facts = dict(facts or {})
    label = name or plant.GetModelInstanceName(instance)
    return _spec_from_plant(
        plant, scene_graph_inspector, instance, facts, model_path=None, name=label, reference=label
    )


def _self_padding(facts: Mapping[str, object]) -> float:
    """The robot YAML's ``self_collision_padding`` (m), defaulting to its environment padding."""
    return float(facts.get("self_collision_padding", facts.get("env_collision_padding", DEFAULT_PADDING)))


def _welded_joints(facts: Mapping[str, object]) -> tuple[tuple[str, float], ...]:
    """The robot YAML's ``welded_joints`` mapping as (joint name, position) pairs."""
    raw = facts.get("welded_joints") or {}
    if not isinstance(raw, Mapping):
        raise ValueError("welded_joints: expected a mapping of joint name to position")
    return tuple((str(k), float(v)) for k, v in raw.items())


def _spec_from_plant(
    plant: MultibodyPlant,
    inspector,
    instance: ModelInstanceIndex,
    facts: dict,
    *,
    model_path: Path | None,
    name: str,
    reference: str,
    file_efforts: Mapping[str, float] | None = None,
) -> RobotSpec:
    label = Path(model_path.name) if model_path is not None else Path(name)
    continuous_range = float(facts.get("continuous_range", DEFAULT_CONTINUOUS_RANGE))
    if not (np.isfinite(continuous_range) and continuous_range > 0):
        raise ValueError(f"continuous_range: expected a positive angle in rad, got {continuous_range!r}")
    names, lower, upper, vel, effort = _planned_joints(plant, instance, label, continuous_range)
    effort = [e if np.isfinite(e) else (file_efforts or {}).get(n, np.inf) for n, e in zip(names, effort)]
    d = len(names)
    if "velocity_limits" in facts:
        vel = list(_as_float_tuple(facts["velocity_limits"], d, "velocity_limits"))
    bad = [n for n, v in zip(names, vel) if not (np.isfinite(v) and v > 0)]
    if bad:
        raise ValueError(
            f"velocity_limits: {label} gives no velocity limit for joint {bad[0]!r}; give velocity_limits"
        )
    accel = facts.get("acceleration_limits", [DEFAULT_ACCELERATION_LIMIT] * d)
    filters = [tuple(map(str, pair)) for pair in facts.get("collision_filters", []) or []]
    bodies = {plant.get_body(b).name() for b in plant.GetBodyIndices(instance)}
    for a, b in filters:
        for body in (a, b):
            if body not in bodies:
                raise ValueError(f"collision_filters: {label} has no body {body!r} (pair {a}-{b})")
    if facts.get("srdf"):
        # an SRDF written for a larger model (a whole humanoid for one of its arms) names links this one lacks
        pairs = _read_srdf(Path(str(facts["srdf"])))
        kept = [(a, b) for a, b in pairs if a in bodies and b in bodies]
        if len(kept) < len(pairs):
            logger.warning(
                "srdf: %d of its %d disable_collisions pairs name links %s does not have; they are ignored",
                len(pairs) - len(kept),
                len(pairs),
                label,
            )
        filters += kept
    env_pad = float(facts.get("env_collision_padding", DEFAULT_PADDING))
    self_pad = _self_padding(facts)
    step, reach = _step_and_reach(
        plant, instance, inspector, np.asarray(lower), np.asarray(upper), 2.0 * max(env_pad, 1e-3)
    )
    step = float(facts.get("edge_step_size", step))
    if not (np.isfinite(step) and step > 0):
        raise ValueError(f"edge_step_size: expected a positive step, got {step!r}")
    base_frame = facts.get("base_frame")
    return RobotSpec(
        name=name,
        model_path=model_path,
        joint_names=tuple(names),
        lower=tuple(lower),
        upper=tuple(upper),
        velocity_limits=tuple(vel),
        acceleration_limits=_as_float_tuple(accel, d, "acceleration_limits"),
        effort_limits=tuple(effort),
        edge_step_size=step,
        env_collision_padding=env_pad,
        self_collision_padding=self_pad,
        workspace_dim=int(facts.get("workspace_dim", 3)),
        default_family=str(facts.get("default_family", "")),
        collision_filters=tuple(dict.fromkeys(filters)),
        welded_joints=_welded_joints(facts),
        base_frame=None if base_frame is None else str(base_frame),
        reference=reference,
        cloud_points=int(facts.get("cloud_points", 0)),
        workspace_extent=float(facts.get("workspace_extent", reach)),
        planner_range=float(facts.get("planner_range", 0.0)),
    )


def load_spec_file(path: Path, *, reference: str | None = None) -> RobotSpec:
    """Read a robot YAML (``spec.yaml``): ``model`` (and ``srdf``) relative to the YAML, the other keys as in
    :func:`robot_from_model`."""
    path = Path(path)
    try:
        raw = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise ValueError(f"{path}: not valid YAML: {exc}") from exc
    if not isinstance(raw, dict) or "model" not in raw:
        raise ValueError(f"{path}: expected a mapping with at least a 'model' key")
    facts = dict(raw)
    model = path.parent / str(facts.pop("model"))
    if facts.get("srdf"):
        facts["srdf"] = str(path.parent / str(facts["srdf"]))
    return robot_from_model(model, facts, reference=reference or str(path))


def robot_reference(
    model: str | Path, *, srdf: str | Path | None = None, base_frame: str | None = None, **facts: object
) -> str:
    """The reference string of a user's robot (see the module docstring): the model file's absolute path, or
    an inline mapping when an SRDF, a base frame or other ``facts`` (keys of a robot YAML: ``package_paths``,
    ``xacro_args``, ``welded_joints``, ``joints``, ``group``, ...) go with it; empty facts are left out. A
    robot YAML's path is a reference as it is."""
    model = Path(model).resolve()
    extra = {k: v for k, v in facts.items() if v not in (None, {}, [], (), False)}
    unknown = set(extra) - _SPEC_KEYS
    if unknown:
        raise ValueError(f"robot: unknown keys {sorted(unknown)}; expected a subset of {sorted(_SPEC_KEYS)}")
    if srdf is None and base_frame is None and not extra:
        return str(model)
    mapping: dict[str, object] = {"model": str(model)}
    if srdf is not None:
        mapping["srdf"] = str(Path(srdf).resolve())
    if base_frame is not None:
        mapping["base_frame"] = base_frame
    if "package_paths" in extra:
        extra["package_paths"] = {
            str(k): str(Path(v).resolve()) for k, v in dict(extra["package_paths"]).items()
        }
    for key, value in extra.items():
        mapping[key] = list(value) if isinstance(value, tuple) else value
    return yaml.safe_dump(mapping, default_flow_style=True, width=10**6).strip()


@functools.cache
def get_robot(reference: str) -> RobotSpec:
    """The robot a reference names (a shipped robot, a model file, a robot YAML or an inline mapping; see the
    module docstring); ValueError listing the shipped robots for anything else."""
    reference = str(reference)
    if reference in available_robots():
        with importlib.resources.as_file(robots_root() / reference / "spec.yaml") as spec_path:
            return load_spec_file(spec_path, reference=reference)
    if reference.startswith("{"):
        try:
            facts = yaml.safe_load(reference)
        except yaml.YAMLError as exc:
            raise ValueError(f"robot: {reference!r} is not a valid inline mapping: {exc}") from exc
        if not isinstance(facts, dict) or "model" not in facts:
            raise ValueError(f"robot: an inline robot needs a 'model' key, got {reference!r}")
        facts = dict(facts)
        return robot_from_model(str(facts.pop("model")), facts, reference=reference)
    path = Path(reference)
    if path.suffix.lower() in (".yaml", ".yml") and path.is_file():
        return load_spec_file(path, reference=reference)
    if path.suffix.lower() in MODEL_SUFFIXES:
        return robot_from_model(path, reference=reference)
    raise ValueError(
        f"robot: unknown robot {reference!r}; expected one of {', '.join(available_robots())}, "
        f"or a model file ({', '.join(MODEL_SUFFIXES)}) or robot YAML"
    )
