"""Model checkpoints: the state dict with everything needed to use it safely.

A checkpoint (``torch.save`` of a plain dict, read with ``weights_only=True``) holds: format and version, the
model kind (``mnp`` or ``mpnet``), the robot's name and joint limits (the normalization), the model config,
the state dict, the dataset's digest and summary, the seed and training config, package versions, the loss
history, and for resuming the optimizer state and epoch.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from mnp_drake.files import atomic_write
from mnp_drake.networks import MNPConfig, MNPModel, MPNetConfig, MPNetModel
from mnp_drake.robot import RobotSpec

CHECKPOINT_FORMAT = "mnp_drake.checkpoint"
CHECKPOINT_VERSION = 1

_KINDS: dict[str, tuple[type, type]] = {"mnp": (MNPConfig, MNPModel), "mpnet": (MPNetConfig, MPNetModel)}


@dataclass
class Checkpoint:
    """A loaded checkpoint: the model (eval mode) and its metadata."""

    kind: str
    robot: str
    """The robot's reference (:func:`mnp_drake.robot.get_robot` resolves it): a shipped name or the user's
    model."""
    model: torch.nn.Module
    lower: np.ndarray
    upper: np.ndarray
    data: dict[str, Any]

    @property
    def dataset_digest(self) -> str | None:
        """The digest of the dataset the model was trained on (None where the checkpoint records none)."""
        return self.data.get("dataset", {}).get("digest")


def model_kind(model: torch.nn.Module) -> str:
    for kind, (_, cls) in _KINDS.items():
        if isinstance(model, cls):
            return kind
    raise ValueError(f"model: expected an MNPModel or MPNetModel, got {type(model).__name__}")


def save_checkpoint(
    path: str | os.PathLike, model: torch.nn.Module, robot: RobotSpec, **metadata: Any
) -> None:
    """Write a checkpoint atomically; ``metadata`` (dataset digest, seed, configs, history, optimizer...) is
    kept."""
    kind = model_kind(model)
    data = {
        "format": CHECKPOINT_FORMAT,
        "version": CHECKPOINT_VERSION,
        "kind": kind,
        "robot": robot.name,
        "robot_reference": robot.reference,
        "joint_names": list(robot.joint_names),
        "lower": list(robot.lower),
        "upper": list(robot.upper),
        "model_config": _plain(model.config.to_dict()),
        "state_dict": model.state_dict(),
        **metadata,
    }
    atomic_write(path, lambda f: torch.save(data, f))


def update_checkpoint(path: str | os.PathLike, **metadata: Any) -> None:
    """Add or replace metadata entries of a checkpoint file in place (atomically), such as the sampling
    spreads ``publish`` tunes (``recommended``); the model and the format keys are left as they are."""
    # the whole file as read (a readable checkpoint of this format, or ValueError)
    data = load_checkpoint(path).data
    reserved = {
        "format",
        "version",
        "kind",
        "robot",
        "robot_reference",
        "joint_names",
        "lower",
        "upper",
        "model_config",
        "state_dict",
    }
    if reserved & set(metadata):
        raise ValueError(
            f"metadata: {sorted(reserved & set(metadata))} describe the model and cannot be replaced"
        )
    data.update(metadata)
    atomic_write(path, lambda f: torch.save(data, f))


def _plain(d: dict) -> dict:
    return {k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}


def load_checkpoint(
    path: str | os.PathLike, *, robot: RobotSpec | None = None, kind: str | None = None
) -> Checkpoint:
    """Read a checkpoint; raises ValueError if it is corrupted, of another format, for another robot (when
    ``robot`` is given) or of another kind (when ``kind`` is given)."""
    path = Path(path)
    try:
        data = torch.load(path, map_location="cpu", weights_only=True)
    except FileNotFoundError:
        raise ValueError(f"checkpoint: {path} does not exist") from None
    except Exception as exc:
        raise ValueError(
            f"checkpoint: {path} is not a readable mnp_drake checkpoint ({type(exc).__name__}: {exc})"
        ) from None
    if not isinstance(data, dict) or data.get("format") != CHECKPOINT_FORMAT:
        raise ValueError(
            f"checkpoint: {path} is not an mnp_drake checkpoint (format {CHECKPOINT_FORMAT!r} expected)"
        )
    if data.get("version") != CHECKPOINT_VERSION:
        raise ValueError(
            f"checkpoint: {path} has version {data.get('version')!r}; this mnp_drake reads "
            f"{CHECKPOINT_VERSION}"
        )
    if data.get("kind") not in _KINDS:
        raise ValueError(f"checkpoint: {path} kind {data.get('kind')!r}; expected one of {sorted(_KINDS)}")
    if kind is not None and data["kind"] != kind:
        raise ValueError(f"checkpoint: {path} holds an {data['kind']} model, expected {kind}")
    if robot is not None:
        if data["robot"] != robot.name:
            raise ValueError(
                f"checkpoint: {path} was trained for robot {data['robot']!r}, not {robot.name!r}"
            )
        if "joint_names" in data and tuple(data["joint_names"]) != robot.joint_names:
            raise ValueError(
                f"checkpoint: {path} was trained for joints {data['joint_names']}, robot {robot.name!r} has "
                f"{list(robot.joint_names)}"
            )
        if not (np.allclose(data["lower"], robot.lower) and np.allclose(data["upper"], robot.upper)):
            raise ValueError(
                f"checkpoint: {path} was trained with other joint limits than robot {robot.name!r} has"
            )
    config_cls, model_cls = _KINDS[data["kind"]]
    cfg = dict(data["model_config"])
    for k, v in cfg.items():
        if isinstance(v, list):
            cfg[k] = tuple(v)
    try:
        model = model_cls(config_cls(**cfg))
        model.load_state_dict(data["state_dict"])
    except (TypeError, RuntimeError) as exc:
        raise ValueError(f"checkpoint: {path} does not match its model config ({exc})") from None
    model.eval()
    return Checkpoint(
        data["kind"],
        data.get("robot_reference", data["robot"]),
        model,
        np.asarray(data["lower"]),
        np.asarray(data["upper"]),
        data,
    )
