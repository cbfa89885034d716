"""Reading expert datasets: shards, validation, and training tuples grouped by environment.

A training tuple is (c_t, c_goal, cloud, c_{t+1}) for every step of every path, in both directions (a path
reversed is an expert path from its goal to its start).
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mnp_drake.collision import make_world
from mnp_drake.paths import interpolate, is_feasible
from mnp_drake.pointcloud import obstacle_occupancy
from mnp_drake.robot import get_robot, normalize_configurations
from mnp_drake.scenes import get_family
from mnp_drake.training.generate import environment_cloud, load_config, shard_path


@dataclass
class EnvironmentData:
    """One environment's cloud and expert paths.

    Attributes:
        env: index in the family.
        cloud: (N, 2|3) float32, metres.
        paths: list of (K_i, d) waypoint arrays.
    """

    env: int
    cloud: np.ndarray
    paths: list[np.ndarray]


@dataclass
class ExpertDataset:
    """All shards of a dataset folder, by environment."""

    robot: str
    family: str
    environments: list[EnvironmentData]
    digest: str
    """SHA-256 of the shard files' bytes, in shard order: what a checkpoint records."""

    @property
    def num_paths(self) -> int:
        return sum(len(e.paths) for e in self.environments)

    def split(self, validation_fraction: float, seed: int) -> tuple[ExpertDataset, ExpertDataset]:
        """Held-out environments (not paths) for validation."""
        rng = np.random.default_rng(seed)
        order = rng.permutation(len(self.environments))
        n_val = max(1, int(round(validation_fraction * len(order)))) if len(order) > 1 else 0
        val = sorted(order[:n_val].tolist())
        train = sorted(order[n_val:].tolist())

        def pick(idx):
            return ExpertDataset(self.robot, self.family, [self.environments[i] for i in idx], self.digest)

        return pick(train), pick(val)


def load_dataset(folder: str | Path) -> ExpertDataset:
    """Read every shard of a dataset folder (all must be present: run generate to finish an interrupted job).
    Clouds left out of the shards (``store_clouds: false``) are remade from the job's seeds."""
    folder = Path(folder)
    config = load_config(folder)
    digest = hashlib.sha256()
    envs: list[EnvironmentData] = []
    for k in range(len(config.shard_ranges())):
        path = shard_path(folder, k)
        if not path.is_file():
            raise ValueError(
                f"{folder}: shard {path.name} is missing; run `mnp-drake generate` again to finish the job"
            )
        data = path.read_bytes()
        digest.update(data)
        try:
            with np.load(path) as z:
                arrays = {key: z[key] for key in z.files}
        except Exception as exc:  # a truncated or foreign file
            raise ValueError(f"{path}: not a readable shard ({exc})") from None
        offsets = arrays["path_offsets"]
        waypoints = arrays["waypoints"]
        clouds = (
            arrays["cloud"]
            if "cloud" in arrays
            else [environment_cloud(config, int(e))[0] for e in arrays["env_index"]]
        )
        by_env = {int(e): EnvironmentData(int(e), c, []) for e, c in zip(arrays["env_index"], clouds)}
        for i, env in enumerate(arrays["path_env"]):
            by_env[int(env)].paths.append(waypoints[offsets[i] : offsets[i + 1]])
        envs.extend(by_env.values())
    return ExpertDataset(config.robot, config.family, envs, digest.hexdigest())


def merge_datasets(datasets: list[ExpertDataset]) -> ExpertDataset:
    """One dataset of several jobs' paths in the same family (for example a second ``generate`` job with
    another seed, which adds paths to the same environments): each environment's paths in the given order, and
    its cloud from the first dataset that has it. The digest is that of the parts' digests, in order."""
    if not datasets:
        raise ValueError("datasets: expected at least one dataset")
    first = datasets[0]
    for d in datasets[1:]:
        if (d.robot, d.family) != (first.robot, first.family):
            raise ValueError(
                f"datasets: expected one robot and family, got {first.robot}/{first.family} and "
                f"{d.robot}/{d.family}"
            )
    if len(datasets) == 1:
        return first
    by_env: dict[int, EnvironmentData] = {}
    for d in datasets:
        for env in d.environments:
            merged = by_env.setdefault(env.env, EnvironmentData(env.env, env.cloud, []))
            merged.paths.extend(env.paths)
    digest = hashlib.sha256("".join(d.digest for d in datasets).encode()).hexdigest()
    return ExpertDataset(first.robot, first.family, [by_env[e] for e in sorted(by_env)], digest)


def load_datasets(folders: list[str | Path]) -> ExpertDataset:
    """:func:`load_dataset` of each folder, merged (:func:`merge_datasets`)."""
    return merge_datasets([load_dataset(f) for f in folders])


@dataclass
class ValidationReport:
    paths: int
    infeasible: list[tuple[int, int]]
    """(environment, path number) of each path with a colliding edge."""

    @property
    def ok(self) -> bool:
        return not self.infeasible


def validate_dataset(folder: str | Path) -> ValidationReport:
    """Re-check every stored path with the robot's planning checker (every edge at its edge step)."""

    dataset = load_dataset(folder)
    family = get_family(dataset.family)
    bad: list[tuple[int, int]] = []
    for env in dataset.environments:
        world = make_world(dataset.robot, family.make(env.env))
        for j, path in enumerate(env.paths):
            if not is_feasible(world, path):
                bad.append((env.env, j))
    return ValidationReport(dataset.num_paths, bad)


@dataclass
class EnvironmentTuples:
    """Training tuples of one environment, normalized to [-1, 1] by the joint limits.

    Attributes:
        env: the environment's index in its family.
        cloud: (N, wd) float32, metres (the networks normalize it themselves).
        current, goal, target: (T, d) float32 each: c_t, c_goal, c_{t+1}.
        occupancy_points: (M, wd) float32 workspace points (m) for the encoder's occupancy objective, or None.
        occupancy_labels: (M,) float32, 1 where the point lies inside an obstacle, or None.
        probe_offsets: (T, P, d) float32 offsets δ (normalized units) around each c_t for the planning net's
            collision-probe objective, or None.
        probe_labels: (T, P) float32, 1 where c_t + δ collides, or None.
        cspace_configs: (C, d) float32 configurations (normalized units), uniform in the joint limits, for the
            encoder's configuration-space occupancy objective, or None.
        cspace_labels: (C,) float32, 1 where the configuration collides, or None.
    """

    env: int
    cloud: np.ndarray
    current: np.ndarray
    goal: np.ndarray
    target: np.ndarray
    occupancy_points: np.ndarray | None = None
    occupancy_labels: np.ndarray | None = None
    probe_offsets: np.ndarray | None = None
    probe_labels: np.ndarray | None = None
    cspace_configs: np.ndarray | None = None
    cspace_labels: np.ndarray | None = None


def make_tuples(
    dataset: ExpertDataset,
    lower: np.ndarray,
    upper: np.ndarray,
    *,
    max_step: float | None = None,
    blocked_only: bool = False,
) -> list[EnvironmentTuples]:
    """Tuples of every path step in both directions, per environment.

    Args:
        lower, upper: joint limits (d,) used to normalize configurations to [-1, 1].
        max_step: when given, paths are first resampled so that no step is longer than this (configuration
            units), so the network learns steps of a bounded size.
        blocked_only: drop the tuples on each path's last straight segment (in each direction), where the goal
            is in straight sight of c_t. The online planner never asks the network there (it tries the direct
            connection first), and those tuples, whose target is the goal itself, dominate the NLL.
    """

    def scale(q):
        return normalize_configurations(q, lower, upper).astype(np.float32)

    out = []
    for env in dataset.environments:
        cur, goal, nxt = [], [], []
        for path in env.paths:
            for way in (path, path[::-1]):
                seq = interpolate(way, max_step) if max_step else way
                keep = len(seq) - 1  # tuples: seq[i] -> seq[i + 1] for i < keep
                if (
                    blocked_only
                ):  # stop at the corner where the last straight segment starts (interpolation is per segment)
                    keep = len(interpolate(way[:-1], max_step)) - 1 if max_step else len(way) - 2
                cur.append(seq[:keep])
                nxt.append(seq[1 : keep + 1])
                goal.append(np.repeat(seq[-1:], keep, axis=0))
        if cur:
            out.append(
                EnvironmentTuples(
                    env.env,
                    env.cloud.astype(np.float32),
                    scale(np.concatenate(cur)),
                    scale(np.concatenate(goal)),
                    scale(np.concatenate(nxt)),
                )
            )
    return out


def dataset_summary(dataset: ExpertDataset) -> str:
    return json.dumps(
        {
            "robot": dataset.robot,
            "family": dataset.family,
            "environments": len(dataset.environments),
            "paths": dataset.num_paths,
        }
    )


def label_environments(
    envs: list[EnvironmentTuples],
    robot: str,
    family: str,
    *,
    seed: int,
    occupancy_points: int = 0,
    probes_per_tuple: int = 0,
    cspace_points: int = 0,
) -> None:
    """Add the auxiliary objectives' labels to each environment's tuples, in place, building each
    environment's world once for all of them: ``occupancy_points`` workspace points (see
    ``_label_occupancy``), ``probes_per_tuple`` configurations around each c_t (``_label_probes``) and
    ``cspace_points`` configurations uniform in the joint limits (``_label_cspace``); 0 skips a kind."""

    if not (occupancy_points or probes_per_tuple or cspace_points):
        return
    fam, spec = get_family(family), get_robot(robot)
    for t in envs:
        world = make_world(robot, fam.make(t.env))
        if occupancy_points:
            _label_occupancy(t, world, occupancy_points, np.random.default_rng([seed, t.env, 11]))
        if probes_per_tuple:
            _label_probes(t, world, spec, probes_per_tuple, np.random.default_rng([seed, t.env, 13]))
        if cspace_points:
            _label_cspace(t, world, spec, cspace_points, np.random.default_rng([seed, t.env, 17]))


def _label_occupancy(t: EnvironmentTuples, world, points_per_env: int, rng: np.random.Generator) -> None:
    """Label ``points_per_env`` workspace points inside/outside the environment's obstacles (by SceneGraph's
    signed distance): half uniform in the cloud's bounding box grown by 10 %, half near the cloud (each a
    cloud point moved by 2 % of the box's size), where the boundary is."""

    lo, hi = t.cloud.min(axis=0), t.cloud.max(axis=0)
    pad = 0.1 * (hi - lo) + 1e-3
    n_uniform = points_per_env // 2
    uniform = rng.uniform(lo - pad, hi + pad, size=(n_uniform, t.cloud.shape[1]))
    near = t.cloud[rng.integers(0, len(t.cloud), size=points_per_env - n_uniform)]
    near = near + rng.normal(scale=0.02 * (hi - lo + 1e-3), size=near.shape)
    points = np.concatenate([uniform, near])
    t.occupancy_points = points.astype(np.float32)
    t.occupancy_labels = obstacle_occupancy(world, points).astype(np.float32)


def _label_probes(t: EnvironmentTuples, world, spec, per_tuple: int, rng: np.random.Generator) -> None:
    """Label ``per_tuple`` configurations around each tuple's c_t free or colliding (by the robot's collision
    checker). Each probe is c_t + δ, δ a step as long as the tuple's own (|c_{t+1} − c_t|, times U(0.3, 1.2))
    toward c_{t+1}, toward c_goal or in a random direction (a third each), plus Gaussian noise of 15 % of the
    step per coordinate, clipped to the joint limits: the places the planner's candidates fall, on both sides
    of the obstacle the expert went round."""
    n, d = t.current.shape
    step = t.target - t.current  # (T, d)
    length = np.linalg.norm(step, axis=1, keepdims=True)[:, None, :]  # (T, 1, 1)

    def unit(v):
        return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-9)

    directions = np.stack([unit(step), unit(t.goal - t.current)], axis=1)  # (T, 2, d)
    kind = rng.integers(0, 3, size=(n, per_tuple))
    random_dirs = unit(rng.normal(size=(n, per_tuple, d)))
    chosen = np.where(
        (kind < 2)[..., None], directions[np.arange(n)[:, None], np.minimum(kind, 1)], random_dirs
    )
    offsets = (
        chosen * length * rng.uniform(0.3, 1.2, size=(n, per_tuple, 1))
        + rng.normal(size=(n, per_tuple, d)) * 0.15 * length
    )
    t.probe_offsets = (np.clip(t.current[:, None, :] + offsets, -1.0, 1.0) - t.current[:, None, :]).astype(
        np.float32
    )
    free = world.are_free(spec.denormalize(t.current[:, None, :] + t.probe_offsets).reshape(-1, d))
    t.probe_labels = (~free).reshape(n, per_tuple).astype(np.float32)


def _label_cspace(t: EnvironmentTuples, world, spec, points_per_env: int, rng: np.random.Generator) -> None:
    """Label ``points_per_env`` configurations, uniform in the joint limits (normalized [-1, 1]^d), free or
    colliding by the robot's collision checker: the configuration-space obstacles that the planning net has to
    go round, which a workspace cloud shows only through the robot's kinematics."""
    configs = rng.uniform(-1.0, 1.0, size=(points_per_env, t.current.shape[1])).astype(np.float32)
    t.cspace_configs = configs
    t.cspace_labels = (~world.are_free(spec.denormalize(configs))).astype(np.float32)
