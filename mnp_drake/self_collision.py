"""A self-collision matrix for a robot that ships none: the body pairs to leave unchecked, found by sampling
the way MoveIt's Setup Assistant finds them.

A description without an SRDF often has links whose collision meshes overlap where the links meet (a shoulder
mesh inside its column, a wrist inside the next link). Checked as they are, nearly every configuration is in
collision. :func:`auto_collision_filters` returns the pairs that are

- in collision at the default configuration (every planned joint at zero, clipped into its limits): MoveIt's
  "default" pairs, and
- in collision in at least ``always_fraction`` of ``samples`` uniform random configurations: its "always"
  pairs;
- never touching in any sample, but within the padding in at least ``near_fraction`` of them: links that sit
  a few millimetres apart across a joint, which the padding alone makes collide. (MoveIt leaves every pair
  that never touched unchecked, its "never" pairs; here only those the padding would otherwise fail.)

Every other pair stays checked: they are the self-collisions a planner must avoid. "In collision" is a signed
distance below the self-collision padding; "touching", below zero. The result is cached on disk under the hash
of the model file and the options (see :func:`mnp_drake.meshes.cache_dir`).
"""

from __future__ import annotations

import hashlib
import json
import logging
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from mnp_drake.files import atomic_write_text
from mnp_drake.meshes import cache_dir

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class CollisionMatrixOptions:
    """How :func:`auto_collision_filters` samples.

    Attributes:
        samples: uniform random configurations drawn within the joint limits.
        always_fraction: a pair colliding in at least this fraction of them is never checked.
        near_fraction: a pair that never touches but is within the padding in at least this fraction of them
            is never checked.
        seed: the sampler's seed.
    """

    samples: int = 1000
    always_fraction: float = 0.95
    near_fraction: float = 0.1
    seed: int = 0

    def __post_init__(self) -> None:
        if not (isinstance(self.samples, int) and self.samples >= 1):
            raise ValueError(f"samples: expected an integer >= 1, got {self.samples!r}")
        for name in ("always_fraction", "near_fraction"):
            if not (0 < getattr(self, name) <= 1):
                raise ValueError(f"{name}: expected a fraction in (0, 1], got {getattr(self, name)!r}")


def _close_body_pairs(plant, query_port, context, padding: float) -> dict[tuple[str, str], float]:
    """The body pairs closer than ``padding`` (m), each with its least signed distance."""
    query = query_port.Eval(context)
    inspector = query.inspector()
    pairs: dict[tuple[str, str], float] = {}
    for pair in query.ComputeSignedDistancePairwiseClosestPoints(max(padding, 0.0)):
        if pair.distance >= padding:
            continue
        a, b = (plant.GetBodyFromFrameId(inspector.GetFrameId(g)).name() for g in (pair.id_A, pair.id_B))
        if a != b:
            key = tuple(sorted((a, b)))
            pairs[key] = min(pairs.get(key, np.inf), float(pair.distance))
    return pairs


def auto_collision_filters(
    diagram,
    plant,
    scene_graph,
    lower: np.ndarray,
    upper: np.ndarray,
    padding: float,
    model_path: Path,
    options: CollisionMatrixOptions = CollisionMatrixOptions(),
) -> tuple[tuple[str, str], ...]:
    """The body pairs of the robot alone in ``diagram`` (its finalized ``plant`` and ``scene_graph``; the
    plant's positions are the planned joints, within ``lower``/``upper``) to leave unchecked: those closer
    than ``padding`` (m) at the default configuration or in ``always_fraction`` of the random ones, and those
    that never touch but come that close in ``near_fraction`` of them (see the module docstring). Cached under
    the hash of ``model_path`` (the repaired copy, whose folder is named by the hash of its meshes) and the
    arguments."""
    lower, upper = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
    digest = hashlib.sha256(str(Path(model_path).resolve()).encode())
    digest.update(Path(model_path).read_bytes())
    digest.update(json.dumps([lower.tolist(), upper.tolist(), padding, repr(options)]).encode())
    path = cache_dir() / "collision_matrix" / f"{digest.hexdigest()[:24]}.json"
    if path.is_file():
        return tuple(tuple(p) for p in json.loads(path.read_text())["pairs"])
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyContextFromRoot(context)
    sg_context = scene_graph.GetMyContextFromRoot(context)
    port = scene_graph.get_query_output_port()

    def close(q: np.ndarray) -> dict[tuple[str, str], float]:
        plant.SetPositions(plant_context, q)
        return _close_body_pairs(plant, port, sg_context, padding)

    default = set(close(np.clip(np.zeros(len(lower)), lower, upper)))
    rng = np.random.default_rng(options.seed)
    colliding, touching = Counter(), Counter()
    for q in tqdm(
        rng.uniform(lower, upper, (options.samples, len(lower))), desc="self-collision matrix", leave=False
    ):
        pairs = close(q)
        colliding.update(pairs.keys())
        touching.update(p for p, d in pairs.items() if d < 0)
    always = {p for p, n in colliding.items() if n >= options.always_fraction * options.samples}
    near = {
        p for p, n in colliding.items() if touching[p] == 0 and n >= options.near_fraction * options.samples
    }
    pairs = tuple(sorted(default | always | near))
    logger.info(
        "%s: %d self-collision pairs left unchecked (%d in collision at the default configuration, %d in "
        "%.0f%% of %d random ones, %d never touching but within the padding in %.0f%%): %s",
        Path(model_path).name,
        len(pairs),
        len(default),
        len(always),
        100 * options.always_fraction,
        options.samples,
        len(near),
        100 * options.near_fraction,
        ", ".join(f"{a}-{b}" for a, b in pairs),
    )
    record = {
        "pairs": [list(p) for p in pairs],
        "default": sorted(map(list, default)),
        "always": sorted(map(list, always)),
        "near": sorted(map(list, near)),
        "colliding": {f"{a} {b}": n / options.samples for (a, b), n in sorted(colliding.items())},
        "touching": {f"{a} {b}": n / options.samples for (a, b), n in sorted(touching.items())},
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path, json.dumps(record, indent=1))
    return pairs
