"""The shipped models: ``robots/models.yaml`` names each trained model (robot, scene family, network files, the
recommended ``sigma_scale`` and the network-free ablation's calibration); this module reads it."""

from __future__ import annotations

import importlib.resources
from dataclasses import replace
from pathlib import Path
from typing import TypeVar

import yaml

from mnp_drake.checkpoint import Checkpoint, load_checkpoint
from mnp_drake.robot import RobotSpec, available_robots, get_robot, robots_root

OptionsT = TypeVar("OptionsT")


def shipped_model_name(name: str | Path) -> str | None:
    """The shipped model a name means: a model name as it is, a robot name its model for the robot's default
    family (``panda`` → ``panda_cubes``); None for a checkpoint path or an unknown name."""
    models = pretrained_models()
    key = str(name)
    if isinstance(name, Path) or key.endswith(".pt"):
        return None
    if key in models:
        return key
    mine = [m for m, e in models.items() if e["robot"] == key]
    if not mine:
        return None
    default_family = get_robot(key).default_family if key in available_robots() else None
    return family_model(key, default_family) or mine[0]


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


SAMPLING_FIELDS = {
    "mnp": ("sigma_scale", "weight_temperature", "rank_candidates"),
    "uninformed": ("sigma_scale", "rank_candidates"),
}
"""The sampling options a published model recommends, by planner kind (tuned on seen environments)."""


def recommended_options(name: str | Path, options: OptionsT, kind: str = "mnp") -> OptionsT:
    """``options`` with the model's recommended sampling for ``kind`` (``mnp``: ``sigma_scale``,
    ``weight_temperature`` and ``rank_candidates``; ``uninformed``: its ``sigma_scale`` and ``rank_candidates``;
    each where recorded): a shipped model's from ``models.yaml``, a checkpoint's from what ``publish`` recorded in
    it; unchanged for an MPNet or a checkpoint never published. ValueError for a recorded order that is not a
    boolean."""
    if kind not in SAMPLING_FIELDS:
        return options
    if isinstance(name, Path) or str(name).endswith(".pt"):
        recommended = load_checkpoint(name).data.get("recommended") or {}
        prefix = "" if kind == "mnp" else f"{kind}_"
        found = {f: recommended[prefix + f] for f in SAMPLING_FIELDS[kind] if prefix + f in recommended}
    else:
        model = shipped_model_name(name)
        entry = pretrained_models()[model] if model else None
        if entry is not None and kind == "uninformed":
            entry = entry.get("uninformed")
        found = {f: entry[f] for f in SAMPLING_FIELDS[kind] if f in entry} if entry else {}
    if not isinstance(found.get("rank_candidates", False), bool):
        raise ValueError(
            f"rank_candidates: expected true or false in {name}'s recommended sampling, got {found['rank_candidates']!r}"
        )
    return (
        replace(options, **{k: v if k == "rank_candidates" else float(v) for k, v in found.items()})
        if found
        else options
    )


PLANNER_FIELDS = (
    "replanner",
    "shortcut_steps",
    "sampled_passes",
    "check_batch",
    "shortest_of",
    "clipped_last",
    "screen_edge_points",
)
"""The online planner's options a shipped model's entry may recommend, for MNP and its ablation alike (chosen by a
benchmark, not by ``publish``): the repair (``lbkpiece`` for the Panda, which solved the most MotionBenchMaker
problems), the shortcutting after it, the sampled passes before it, the candidates checked per Drake call
(1 for the Panda, whose edge checks cost milliseconds each on one thread), how a step chooses among its free
candidates (``shortest_of``, ``clipped_last``), and at how many configurations of each segment the screen asks the
configuration-space head (``screen_edge_points``)."""

_PLANNER_FLAGS = ("clipped_last",)
"""The :data:`PLANNER_FIELDS` that are true or false; ``replanner`` is a name, the rest are counts."""


def recommended_planner_options(name: str | Path) -> dict:
    """The :data:`PLANNER_FIELDS` a shipped model's entry in ``models.yaml`` sets; empty for a checkpoint path.
    ValueError for a count (every field but ``replanner`` and the flags) that is not an integer (the options check
    the range), or a flag (``clipped_last``) that is not true or false."""
    model = shipped_model_name(name)
    return planner_fields(pretrained_models()[model], model) if model else {}


def planner_fields(entry: dict, model: str = "the model") -> dict:
    """The :data:`PLANNER_FIELDS` that a ``models.yaml`` ``entry`` (of ``model``) sets, checked as
    :func:`recommended_planner_options` checks them."""
    found = {k: entry[k] for k in PLANNER_FIELDS if k in entry}
    for field_name, value in found.items():
        if field_name in _PLANNER_FLAGS:
            if not isinstance(value, bool):
                raise ValueError(
                    f"{field_name}: expected true or false in {model}'s entry of models.yaml, got {value!r}"
                )
        elif field_name != "replanner" and (isinstance(value, bool) or not isinstance(value, int)):
            raise ValueError(
                f"{field_name}: expected an integer in {model}'s entry of models.yaml, got {value!r}"
            )
    return found


def installed_robots_dir() -> Path:
    """The installed package's ``robots/`` folder on disk, whose ``models.yaml`` the shipped models are loaded from
    by name (where ``publish`` writes a shipped robot's model)."""
    return Path(str(robots_root()))


def pretrained_models() -> dict[str, dict]:
    """The shipped models, from ``robots/models.yaml``: name → {robot, family, mnp, mpnet} (files in robots/)."""
    text = (robots_root() / "models.yaml").read_text()
    return yaml.safe_load(text)["models"]


def load_pretrained(name: str | Path, kind: str) -> Checkpoint:
    """The ``kind`` network (``mnp`` or ``mpnet``) of a shipped model (as :func:`shipped_model_name` reads
    ``name``) or of a checkpoint path; ValueError for an unknown name or a model without that network."""
    models = pretrained_models()
    if isinstance(name, Path) or str(name).endswith(".pt"):
        return load_checkpoint(name, kind=kind)
    key = shipped_model_name(name)
    if key is None:
        raise ValueError(
            f"name: no shipped model {str(name)!r}; expected one of {', '.join(models)}, a robot with one, or a .pt path"
        )
    entry = models[key]
    if kind not in entry:
        raise ValueError(f"name: the shipped model {key!r} has no {kind} network")
    resource = robots_root() / entry["robot"] / entry[kind]
    with importlib.resources.as_file(resource) as path:
        return load_checkpoint(path, robot=get_robot(entry["robot"]), kind=kind)


def check_model_robot(model: str | Path, robot: RobotSpec, field: str = "model") -> None:
    """ValueError naming ``field`` unless ``model`` (a shipped model name or a checkpoint path) was trained for
    ``robot``: its name, joints and joint limits."""
    if isinstance(model, Path) or str(model).endswith(".pt"):
        try:
            load_checkpoint(model, robot=robot)
        except ValueError as exc:
            raise ValueError(f"{field}: {exc}") from None
        return
    key = shipped_model_name(model)
    if key is None:
        raise ValueError(
            f"{field}: no shipped model {str(model)!r}; expected one of {', '.join(pretrained_models())}, a robot with one, or a .pt path"
        )
    trained = pretrained_models()[key]["robot"]
    if trained != robot.name:
        raise ValueError(
            f"{field}: the shipped model {key!r} was trained for robot {trained!r}, not {robot.name!r}"
        )
