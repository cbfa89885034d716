"""Scene families defined by data: a YAML file places parametrised furniture with ranges for poses and sizes.

A family file (every length in metres, every angle in radians)::

    name: workcell            # the family's name; environment seeds derive from it and the index
    workspace_dim: 3          # 2 for planar robots (their obstacles are read in the z = 0 plane)
    robots: []                # shipped robots it is meant for (names); empty: any. Your own robot may
                              # plan in any family of its workspace dimension
    seen: 200                 # environments [0, seen) are the seen split (training) ...
    unseen: 50                # ... the next `unseen` the unseen split (evaluation)
    objects:
      - kind: table           # table | shelf | box | sphere | cylinder | capsule
        position: [0.55, 0.0, 0.0]            # table: centre of the top's upper face
        size: [1.0, 0.8]                      # table: top extents (x, y)
      - kind: box
        name: cube
        count: {low: 2, high: 5}              # how many, an integer range (both ends included)
        position: {low: [0.3, -0.5, 0.05], high: [0.8, 0.5, 0.4]}
        size: {low: [0.05, 0.05, 0.05], high: [0.12, 0.12, 0.12]}
        yaw: {low: -3.1416, high: 3.1416}

Any number or list of numbers may be given as ``{low: ..., high: ...}``: a uniform draw per object (per
coordinate for lists). The keys of each kind, with their defaults:

- ``box``: ``size`` [x, y, z] (full extents), ``position`` (centre), ``yaw``.
- ``sphere``: ``radius``, ``position``.
- ``cylinder``, ``capsule``: ``radius``, ``length``, ``position`` (centre; the axis is vertical).
- ``table``: ``size`` [x, y], ``position`` (centre of the upper face), ``height`` (top face above the legs'
  feet; default 0: no legs), ``thickness`` (0.04), ``leg`` (leg side, 0.05), ``yaw``.
- ``shelf``: ``size`` [width, depth, height], ``position`` (centre of the bottom face), ``levels`` (boards
  between bottom and top, 1), ``thickness`` (0.02), ``yaw`` (0: open toward -x).

Every object may also have ``name`` and ``count`` (default 1). Unknown keys are errors naming the object.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import yaml

from mnp_drake.scenes import Obstacle, SceneFamily, ShapeKind, box_obstacle

_COMMON = {"kind", "name", "count"}
_KEYS = {
    "box": {"size", "position", "yaw"},
    "sphere": {"radius", "position"},
    "cylinder": {"radius", "length", "position"},
    "capsule": {"radius", "length", "position"},
    "table": {"size", "position", "height", "thickness", "leg", "yaw"},
    "shelf": {"size", "position", "levels", "thickness", "yaw"},
}
_REQUIRED = {
    "box": {"size", "position"},
    "sphere": {"radius", "position"},
    "cylinder": {"radius", "length", "position"},
    "capsule": {"radius", "length", "position"},
    "table": {"size", "position"},
    "shelf": {"size", "position"},
}
_TOP_KEYS = {"name", "workspace_dim", "robots", "seen", "unseen", "objects"}


def _check_value(value: object, field: str, n: int | None) -> None:
    """``value``: a number (n None) or n numbers, or {low, high} of that form; ValueError naming ``field``."""
    if isinstance(value, dict):
        if set(value) != {"low", "high"}:
            raise ValueError(f"{field}: a range is {{low: ..., high: ...}}, got keys {sorted(value)}")
        lo, hi = value["low"], value["high"]
        _check_value(lo, f"{field}.low", n)
        _check_value(hi, f"{field}.high", n)
        if np.any(np.asarray(lo, dtype=float) > np.asarray(hi, dtype=float)):
            raise ValueError(f"{field}: low {lo} is above high {hi}")
        return
    if n is None:
        if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
            raise ValueError(f"{field}: expected a number or {{low, high}}, got {value!r}")
        return
    if (
        not isinstance(value, list)
        or len(value) != n
        or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
    ):
        raise ValueError(f"{field}: expected {n} numbers or {{low: [...], high: [...]}}, got {value!r}")


def _draw(value: object, rng: np.random.Generator) -> float | np.ndarray:
    if isinstance(value, dict):
        lo, hi = np.asarray(value["low"], dtype=float), np.asarray(value["high"], dtype=float)
        out = np.asarray(rng.uniform(lo, hi))
        return float(out) if out.ndim == 0 else out
    return float(value) if not isinstance(value, list) else np.asarray(value, dtype=float)


def _yawed(offset: np.ndarray, yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([c * offset[0] - s * offset[1], s * offset[0] + c * offset[1], offset[2]])


def _place(name: str, centre: np.ndarray, local: np.ndarray, size: np.ndarray, yaw: float) -> Obstacle:
    """A box of ``size`` whose centre is ``local`` in a frame at ``centre`` turned by ``yaw``."""
    return box_obstacle(name, tuple(map(float, centre + _yawed(local, yaw))), tuple(map(float, size)), yaw)


def _table(
    name: str, p: np.ndarray, size: np.ndarray, height: float, thickness: float, leg: float, yaw: float
) -> list[Obstacle]:
    out = [
        _place(
            f"{name}_top",
            p,
            np.array([0.0, 0.0, -thickness / 2]),
            np.array([size[0], size[1], thickness]),
            yaw,
        )
    ]
    if height > thickness:
        h = height - thickness
        for i, (sx, sy) in enumerate(((1, 1), (1, -1), (-1, 1), (-1, -1))):
            local = np.array([sx * (size[0] - leg) / 2, sy * (size[1] - leg) / 2, -thickness - h / 2])
            out.append(_place(f"{name}_leg{i}", p, local, np.array([leg, leg, h]), yaw))
    return out


def _shelf(name: str, p: np.ndarray, size: np.ndarray, levels: int, t: float, yaw: float) -> list[Obstacle]:
    w, d, h = size
    parts = [
        ("side0", [0.0, -(w - t) / 2, h / 2], [d, t, h]),
        ("side1", [0.0, (w - t) / 2, h / 2], [d, t, h]),
        ("back", [(d - t) / 2, 0.0, h / 2], [t, w, h]),
        ("bottom", [0.0, 0.0, t / 2], [d, w, t]),
        ("top", [0.0, 0.0, h - t / 2], [d, w, t]),
    ]
    for k in range(levels):
        parts.append((f"board{k}", [0.0, 0.0, h * (k + 1) / (levels + 1)], [d, w, t]))
    return [
        _place(f"{name}_{part}", p, np.array(local), np.array(extent), yaw) for part, local, extent in parts
    ]


def _check_object(obj: object, field: str) -> dict:
    if not isinstance(obj, dict) or "kind" not in obj:
        raise ValueError(f"{field}: expected a mapping with a 'kind' ({', '.join(_KEYS)})")
    kind = obj["kind"]
    if kind not in _KEYS:
        raise ValueError(f"{field}.kind: expected one of {', '.join(_KEYS)}, got {kind!r}")
    unknown = set(obj) - _KEYS[kind] - _COMMON
    if unknown:
        raise ValueError(
            f"{field}: unknown keys {sorted(unknown)} for a {kind}; expected {sorted(_KEYS[kind] | _COMMON)}"
        )
    missing = _REQUIRED[kind] - set(obj)
    if missing:
        raise ValueError(f"{field}: a {kind} needs {sorted(missing)}")
    sizes = {"box": 3, "table": 2, "shelf": 3}
    for key in obj:
        if key in ("kind", "name"):
            continue
        n = 3 if key == "position" else sizes.get(kind) if key == "size" else None
        _check_value(obj[key], f"{field}.{key}", n)
    return obj


class DataFamily(SceneFamily):
    """A scene family read from a family file (see the module docstring), seeded and split like the built-in
    ones: environment ``index`` is the same on every machine."""

    def __init__(self, raw: dict, source: str = "family file") -> None:
        if not isinstance(raw, dict):
            raise ValueError(f"{source}: expected a mapping with keys {sorted(_TOP_KEYS)}")
        unknown = set(raw) - _TOP_KEYS
        if unknown:
            raise ValueError(f"{source}: unknown keys {sorted(unknown)}; expected {sorted(_TOP_KEYS)}")
        for key in ("name", "objects"):
            if key not in raw:
                raise ValueError(f"{source}: missing key {key!r}")
        self.name = str(raw["name"])
        self.workspace_dim = int(raw.get("workspace_dim", 3))
        if self.workspace_dim not in (2, 3):
            raise ValueError(f"{source}: workspace_dim: expected 2 or 3, got {self.workspace_dim}")
        self.robots = tuple(str(r) for r in raw.get("robots") or ())
        self.num_seen, self.num_unseen = int(raw.get("seen", 900)), int(raw.get("unseen", 100))
        if self.num_seen < 1 or self.num_unseen < 0:
            raise ValueError(
                f"{source}: seen >= 1 and unseen >= 0 environments expected, got {self.num_seen}, "
                f"{self.num_unseen}"
            )
        if not isinstance(raw["objects"], list) or not raw["objects"]:
            raise ValueError(f"{source}: objects: expected a non-empty list")
        self.objects = [_check_object(o, f"{source}: objects[{i}]") for i, o in enumerate(raw["objects"])]

    def _generate(self, rng: np.random.Generator) -> list[Obstacle]:
        out: list[Obstacle] = []
        for i, obj in enumerate(self.objects):
            kind, base = obj["kind"], str(obj.get("name", f"{obj['kind']}{i}"))
            count = obj.get("count", 1)
            n = (
                int(rng.integers(int(count["low"]), int(count["high"]) + 1))
                if isinstance(count, dict)
                else int(count)
            )
            for k in range(n):
                name = base if n == 1 else f"{base}{k}"
                p = np.asarray(_draw(obj["position"], rng), dtype=float)
                yaw = float(_draw(obj.get("yaw", 0.0), rng))
                if kind == "box":
                    out.append(
                        box_obstacle(
                            name, tuple(map(float, p)), tuple(map(float, _draw(obj["size"], rng))), yaw
                        )
                    )
                elif kind == "sphere":
                    out.append(
                        Obstacle(
                            ShapeKind.SPHERE,
                            (float(_draw(obj["radius"], rng)),),
                            tuple(map(float, p)),
                            name=name,
                        )
                    )
                elif kind in ("cylinder", "capsule"):
                    shape = ShapeKind.CYLINDER if kind == "cylinder" else ShapeKind.CAPSULE
                    size = (float(_draw(obj["radius"], rng)), float(_draw(obj["length"], rng)))
                    out.append(Obstacle(shape, size, tuple(map(float, p)), name=name))
                elif kind == "table":
                    out += _table(
                        name,
                        p,
                        np.asarray(_draw(obj["size"], rng)),
                        float(_draw(obj.get("height", 0.0), rng)),
                        float(_draw(obj.get("thickness", 0.04), rng)),
                        float(_draw(obj.get("leg", 0.05), rng)),
                        yaw,
                    )
                else:
                    out += _shelf(
                        name,
                        p,
                        np.asarray(_draw(obj["size"], rng)),
                        int(round(_draw(obj.get("levels", 1), rng))),
                        float(_draw(obj.get("thickness", 0.02), rng)),
                        yaw,
                    )
        return out


def load_family(path: str | Path) -> DataFamily:
    """Read a family file; a malformed one raises ValueError naming the file and the field."""
    path = Path(path)
    try:
        raw = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise ValueError(f"{path}: not valid YAML: {exc}") from None
    return DataFamily(raw, str(path))
