"""The shipped models and their profiles: ``robots/models.yaml`` names each trained model (robot, scene
family, network files) with its :class:`ModelProfile` (the sampling and planner fields it plans with, the
network-free ablation's fitted Gaussian); this module reads it, and the profile a published checkpoint
records."""

from __future__ import annotations

import importlib.resources
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from mnp_drake.checkpoint import Checkpoint, load_checkpoint
from mnp_drake.options import NeuralPlannerOptions, SamplingOptions
from mnp_drake.robot import RobotSpec, available_robots, get_robot, robots_root


def _is_checkpoint_path(name: str | Path) -> bool:
    return isinstance(name, Path) or str(name).endswith(".pt")


def shipped_model_name(name: str | Path) -> str | None:
    """The shipped model a name means: a model name as it is, a robot name its model for the robot's default
    family (``panda`` → ``panda_cubes``); None for a checkpoint path or an unknown name."""
    models = pretrained_models()
    key = str(name)
    if _is_checkpoint_path(name):
        return None
    if key in models:
        return key
    mine = [m for m, e in models.items() if e["robot"] == key]
    if not mine:
        return None
    default_family = get_robot(key).default_family if key in available_robots() else None
    return family_model(key, default_family) or mine[0]


def _shipped(name: str | Path, field: str = "name") -> str:
    """The shipped model ``name`` means (see :func:`shipped_model_name`); ValueError naming ``field`` for a
    name that means none."""
    key = shipped_model_name(name)
    if key is None:
        raise ValueError(
            f"{field}: no shipped model {str(name)!r}; expected one of {', '.join(pretrained_models())}, a "
            "robot with one, or a .pt path"
        )
    return key


def family_model(robot: str, family: str | None) -> str | None:
    """The shipped model trained for ``robot`` (a robot name) on scene family ``family`` (``panda`` and
    ``panda_mbm`` → ``panda_mbm``); None where none ships."""
    return next(
        (
            name
            for name, entry in pretrained_models().items()
            if entry["robot"] == robot and entry["family"] == family
        ),
        None,
    )


@dataclass(frozen=True)
class UninformedSampler:
    """The network-free ablation's fitted Gaussian: centred one fixed step from the current configuration
    toward the target (the target itself when it is nearer).

    Fitted by :meth:`fit` to the same expert tuples a model is trained on, it is the best scene-blind,
    one-component sampler of that data: what the network must beat.

    Attributes:
        step: step length, in normalized configuration units (each joint's limits mapped to [-1, 1]).
        sigma: standard deviation per coordinate at ``sigma_scale`` 1, in normalized units.
    """

    step: float
    sigma: float

    def __post_init__(self) -> None:
        for name in ("step", "sigma"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and np.isfinite(v) and v > 0):
                raise ValueError(f"{name}: expected a positive number (normalized units), got {v!r}")

    @staticmethod
    def centres(current: np.ndarray, target: np.ndarray, step: float) -> np.ndarray:
        """Points ``step`` from ``current`` toward ``target`` (or ``target`` when nearer); (B, d) each."""
        delta = target - current
        dist = np.linalg.norm(delta, axis=-1, keepdims=True)
        return current + delta * np.minimum(1.0, step / np.maximum(dist, 1e-12))

    @classmethod
    def fit(cls, current: np.ndarray, goal: np.ndarray, target: np.ndarray) -> UninformedSampler:
        """Maximum-likelihood spread for training tuples (T, d) each, normalized: c_t, c_goal, c_{t+1}. The
        step is the median expert step length."""
        current, goal, target = (np.asarray(a, dtype=float) for a in (current, goal, target))
        if (
            current.ndim != 2
            or len(current) == 0
            or current.shape != goal.shape
            or current.shape != target.shape
        ):
            raise ValueError(
                "current, goal, target: expected three (T, d) arrays with T >= 1, got "
                f"{current.shape}, {goal.shape}, {target.shape}"
            )
        step = float(np.median(np.linalg.norm(target - current, axis=1)))
        residual = target - cls.centres(current, goal, step)
        sigma = float(np.sqrt(np.mean(np.sum(residual**2, axis=1)) / current.shape[1]))
        return cls(step=max(step, 1e-6), sigma=max(sigma, 1e-6))


SAMPLING_KEYS = ("sigma_scale", "weight_temperature", "rank_candidates")
"""The sampling a profile records for MNP (the ablation: ``sigma_scale`` and ``rank_candidates``)."""
PLANNER_KEYS = (
    "replanner",
    "shortcut_steps",
    "sampled_passes",
    "check_batch",
    "shortest_of",
    "clipped_last",
    "screen_candidates",
    "screen_edge_points",
)
"""The online planner's fields a profile may set, for MNP and its ablation alike."""
_FLAGS = ("clipped_last", "screen_candidates")
"""The :data:`PLANNER_KEYS` that are true or false; ``replanner`` is a name, the rest are counts."""


@dataclass(frozen=True)
class ModelProfile:
    """What a model plans with: MNP's sampling, the planner fields its entry sets, and the ablation's fitted
    Gaussian with its own sampling. Serialised as a ``robots/models.yaml`` entry holds it (``sigma_scale``,
    ``weight_temperature``, ``rank_candidates``, the :data:`PLANNER_KEYS`, and ``uninformed: {step, sigma,
    sigma_scale, rank_candidates}``); a published checkpoint records the same dict as ``profile``.

    Attributes:
        sampling: MNP's sampling (the tuned spread, weight temperature and candidate order).
        planner: the :data:`PLANNER_KEYS` the profile sets (the rest keep their defaults).
        uninformed: the ablation's Gaussian; None where the model records none.
        uninformed_sampling: the ablation's tuned spread and order.
    """

    sampling: SamplingOptions = SamplingOptions()
    planner: tuple[tuple[str, object], ...] = ()
    uninformed: UninformedSampler | None = None
    uninformed_sampling: SamplingOptions = SamplingOptions()

    def options(self, kind: str = "mnp") -> NeuralPlannerOptions:
        """The options ``kind`` plans with: ``mnp`` and ``uninformed`` at their sampling and the planner
        fields; ``mpnet`` at the defaults with the hybrid repair (MPNet(HR))."""
        if kind == "mpnet":
            return NeuralPlannerOptions.from_fields(replanner="hybrid")
        if kind not in ("mnp", "uninformed"):
            raise ValueError(f"kind: expected mnp, uninformed or mpnet, got {kind!r}")
        sampling = self.sampling if kind == "mnp" else self.uninformed_sampling
        return NeuralPlannerOptions(sampling=sampling).updated(**dict(self.planner))

    def to_entry(self) -> dict:
        """The profile as a ``models.yaml`` entry (and a checkpoint's ``profile``) records it."""
        out: dict = {k: getattr(self.sampling, k) for k in SAMPLING_KEYS}
        out.update(dict(self.planner))
        if self.uninformed is not None:
            out["uninformed"] = {
                "step": self.uninformed.step,
                "sigma": self.uninformed.sigma,
                "sigma_scale": self.uninformed_sampling.sigma_scale,
                "rank_candidates": self.uninformed_sampling.rank_candidates,
            }
        return out

    @classmethod
    def from_entry(cls, entry: dict, where: str) -> ModelProfile:
        """The profile a ``models.yaml`` entry or a checkpoint's ``profile`` records; ValueError naming the
        field and ``where`` for a value of the wrong type."""
        sampling = _sampling(entry, SAMPLING_KEYS, where)
        planner = {k: entry[k] for k in PLANNER_KEYS if k in entry}
        for key, value in planner.items():
            if key in _FLAGS and not isinstance(value, bool):
                raise ValueError(f"{key}: expected true or false in {where}, got {value!r}")
            if key not in ("replanner", *_FLAGS) and (isinstance(value, bool) or not isinstance(value, int)):
                raise ValueError(f"{key}: expected an integer in {where}, got {value!r}")
        try:
            NeuralPlannerOptions.from_fields(**planner)
        except ValueError as exc:
            raise ValueError(f"{exc} (in {where})") from None
        u = entry.get("uninformed")
        fit = None if u is None else UninformedSampler(step=float(u["step"]), sigma=float(u["sigma"]))
        u_sampling = _sampling(u or {}, ("sigma_scale", "rank_candidates"), f"{where}, uninformed")
        return cls(sampling, tuple(sorted(planner.items())), fit, u_sampling)


def _sampling(entry: dict, keys: tuple[str, ...], where: str) -> SamplingOptions:
    found = {k: entry[k] for k in keys if k in entry}
    if not isinstance(found.get("rank_candidates", False), bool):
        raise ValueError(
            f"rank_candidates: expected true or false in {where}, got {found['rank_candidates']!r}"
        )
    for k in ("sigma_scale", "weight_temperature"):
        if k in found:
            found[k] = float(found[k])
    return SamplingOptions(**found)


def _legacy_profile(data: dict) -> dict:
    """A checkpoint published before profiles: its ``recommended`` fields (``uninformed_``-prefixed for the
    ablation) and training's ``uninformed`` fit, as a profile entry."""
    recommended = data.get("recommended") or {}
    entry = {k: recommended[k] for k in SAMPLING_KEYS if k in recommended}
    if data.get("uninformed") is not None:
        entry["uninformed"] = {**data["uninformed"]} | {
            k: recommended["uninformed_" + k]
            for k in ("sigma_scale", "rank_candidates")
            if "uninformed_" + k in recommended
        }
    return entry


def _checkpoint_profile(data: dict, name: str | Path) -> ModelProfile:
    entry = dict(data.get("profile") or _legacy_profile(data))
    if "uninformed" not in entry and data.get("uninformed") is not None:
        entry["uninformed"] = data["uninformed"]
    return ModelProfile.from_entry(entry, f"checkpoint {name}")


def model_profile(name: str | Path) -> ModelProfile:
    """The profile of a shipped model (as :func:`shipped_model_name` reads ``name``) or of a checkpoint path
    (what ``publish`` recorded in it, else the ablation fit training recorded and the defaults). A name that
    is neither gives the defaults."""
    if _is_checkpoint_path(name):
        return _checkpoint_profile(load_checkpoint(name).data, name)
    model = shipped_model_name(name)
    if model is None:
        return ModelProfile()
    return ModelProfile.from_entry(pretrained_models()[model], f"{model}'s entry of models.yaml")


def uninformed_fit(name: str | Path) -> tuple[RobotSpec, UninformedSampler]:
    """The robot and the ablation's fitted Gaussian of a shipped model or a checkpoint path; ValueError where
    none is recorded."""
    if _is_checkpoint_path(name):
        checkpoint = load_checkpoint(name)
        robot, profile = checkpoint.robot, _checkpoint_profile(checkpoint.data, name)
    else:
        model = _shipped(name)
        robot, profile = pretrained_models()[model]["robot"], model_profile(model)
    if profile.uninformed is None:
        raise ValueError(
            f"name: {name} records no uninformed calibration (train or publish it with this version)"
        )
    return get_robot(robot), profile.uninformed


def installed_robots_dir() -> Path:
    """The installed package's ``robots/`` folder on disk, whose ``models.yaml`` the shipped models are loaded
    from by name (where ``publish`` writes a shipped robot's model)."""
    return Path(str(robots_root()))


def pretrained_models() -> dict[str, dict]:
    """The shipped models, from ``robots/models.yaml``: name → {robot, family, mnp, mpnet} (files in
    robots/)."""
    text = (robots_root() / "models.yaml").read_text()
    return yaml.safe_load(text)["models"]


def load_pretrained(name: str | Path, kind: str) -> Checkpoint:
    """The ``kind`` network (``mnp`` or ``mpnet``) of a shipped model (as :func:`shipped_model_name` reads
    ``name``) or of a checkpoint path; ValueError for an unknown name or a model without that network."""
    if _is_checkpoint_path(name):
        return load_checkpoint(name, kind=kind)
    key = _shipped(name)
    entry = pretrained_models()[key]
    if kind not in entry:
        raise ValueError(f"name: the shipped model {key!r} has no {kind} network")
    resource = robots_root() / entry["robot"] / entry[kind]
    with importlib.resources.as_file(resource) as path:
        return load_checkpoint(path, robot=get_robot(entry["robot"]), kind=kind)


def check_model_robot(model: str | Path, robot: RobotSpec, field: str = "model") -> None:
    """ValueError naming ``field`` unless ``model`` (a shipped model name or a checkpoint path) was trained
    for ``robot``: its name, joints and joint limits."""
    if _is_checkpoint_path(model):
        try:
            load_checkpoint(model, robot=robot)
        except ValueError as exc:
            raise ValueError(f"{field}: {exc}") from None
        return
    key = _shipped(model, field)
    trained = pretrained_models()[key]["robot"]
    if trained != robot.name:
        raise ValueError(
            f"{field}: the shipped model {key!r} was trained for robot {trained!r}, not {robot.name!r}"
        )
