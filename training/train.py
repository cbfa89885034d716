"""Training MNP (negative log-likelihood) and MPNet (MSE) on an expert dataset.

Batches are grouped by environment: each step takes ``envs_per_batch`` environments and ``tuples_per_env``
tuples from each, so the encoder runs once per environment per step, not once per tuple (on a CPU the encoder
over a 1400-point cloud for every tuple of a 512 batch would be hundreds of GFLOP a step).

The output folder holds ``last.pt`` (with the optimizer state, to resume), ``best.pt`` (lowest validation
score: see ``TrainConfig.patience``), ``train.yaml`` (the config), ``loss.png`` and, after export,
``model.pt2`` (a torch.export program).
"""

from __future__ import annotations

import logging
import math
import os
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
import torch.distributed as dist
from torch.nn.parallel import DistributedDataParallel
from tqdm import tqdm

from mnp_drake.checkpoint import load_checkpoint, save_checkpoint
from mnp_drake.files import atomic_write, atomic_write_text
from mnp_drake.models import UninformedSampler, check_model_robot, load_pretrained
from mnp_drake.networks import MNPModel, MPNetModel, mixture_log_likelihood, mnp_config, mpnet_config
from mnp_drake.robot import RobotSpec, get_robot
from mnp_drake.serialization import dump_yaml, to_dict
from mnp_drake.training.dataset import (
    EnvironmentTuples,
    ExpertDataset,
    dataset_summary,
    label_environments,
    make_tuples,
)
from mnp_drake.training.generate import versions

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class TrainConfig:
    """A training job.

    Attributes:
        kind: ``mnp`` (mixture density, NLL) or ``mpnet`` (MSE with dropout).
        preset: network sizes, ``paper``, ``small`` or ``tiny`` (see mnp_drake.networks).
        num_components: mixture components K for MNP (None: the preset's).
        epochs: maximum passes over the training tuples.
        envs_per_batch, tuples_per_env: a step's batch is envs_per_batch × tuples_per_env tuples.
        learning_rate: Adam's initial step size; it follows a cosine schedule down to 5 % of it.
        weight_decay: Adam's L2 penalty.
        validation_fraction: share of environments held out for validation.
        patience: stop after this many epochs without a better validation score: the held-out NLL, plus
            ``mode_weight`` times the held-out mode objective where that is trained (``best.pt`` is the epoch
            of the best score).
        max_step: resample expert paths so that no step is longer than this (configuration units); None keeps
            the planner's waypoints (the paper's tuples).
        blocked_only: train only on tuples whose goal is not in straight sight along the expert path (drop
            each path's last straight segment; see training.dataset.make_tuples): the states the planner asks
            about.
        point_frequencies: MNP: Fourier features per point coordinate in the encoder (see MNPConfig); None:
            the preset's.
        latent_norm: MNP: layer-normalize Z (see MNPConfig); None: the preset's.
        occupancy_weight: MNP: weight of the encoder's auxiliary objective (binary cross-entropy of whether a
            workspace point lies inside an obstacle, predicted from [Z, point]); 0 trains by the NLL alone,
            which leaves Z nearly the same in every environment (docs/design.md).
        occupancy_hidden: widths of the occupancy head's MLP.
        occupancy_points: labelled points per environment (half uniform, half near the obstacles' surfaces).
        occupancy_batch: of those, points per environment in a training step.
        probe_weight: MNP: weight of the planning net's auxiliary objective (binary cross-entropy of whether a
            configuration c_t + δ near each tuple's c_t collides, predicted from the planning MLP's features
            and δ; see training.dataset.label_environments); 0 for none.
        probe_hidden: widths of the probe head's MLP.
        probe_per_tuple: labelled configurations per tuple.
        cspace_weight: MNP: weight of the encoder's configuration-space objective (binary cross-entropy of
            whether the robot collides at a configuration uniform in its joint limits, predicted from [Z,
            configuration]); 0 for none. It makes Z describe the configuration-space obstacles, which the
            workspace occupancy objective leaves to the planning net.
        cspace_hidden: widths of its head's MLP.
        cspace_points: labelled configurations per environment.
        cspace_batch: of those, configurations per environment in a training step.
        mode_weight: MNP with ``cspace_weight``: weight of the planning net's mode objective, the mixture
            weight on components whose edge from c_t the configuration-space head predicts colliding
            (:meth:`~mnp_drake.networks.MNPModel.colliding_mode_weight`, the head held fixed in it); 0 for
            none. The NLL alone leaves 58 % of the shipped point2d mixture's weight on such modes in unseen
            scenes (``mnp-drake multimodality``).
        mode_edge_points: configurations of each edge c_t → μ_k at which the mode objective asks the head.
        mode_cross_entropy: score each mode by -log P(its edge is free) under the head rather than by P(it
            collides): the gradient then moves modes that lie deep inside an obstacle, not only their weight.
        mode_means_only: the mode objective moves the modes alone, not their weights (``means_only`` of
            :meth:`~mnp_drake.networks.MNPModel.colliding_mode_weight`): a colliding mode is pushed off the
            obstacle rather than its weight handed to the free one, which empties one side of a block.
        mode_keep_sides: for a planar configuration space, the mode objective may move weight between the
            modes on one side of the line c_t → goal but gives no gradient across it (``goal`` of
            :meth:`~mnp_drake.networks.MNPModel.colliding_mode_weight`): a mode clipping a block is pushed out
            rather than its side emptied; the NLL still moves weight as it will.
        mode_sigma_points: the mode objective scores each mode by its edges to μ_k and to μ_k ± σ_k along each
            axis (``sigmas`` of :meth:`~mnp_drake.networks.MNPModel.colliding_mode_weight`), which follows the
            collisions of the mixture's samples, not of its means alone, and narrows a spread that reaches
            into an obstacle; the head runs at 2d + 1 times the points.
        wta_weight: MNP: weight of the relaxed winner-takes-all loss of the mixture's means
            (:func:`~mnp_drake.networks.relaxed_winner_takes_all`, squared normalized units), which pulls the
            mean nearest each target toward it; 0 for none.
        mode_batch: tuples of each training step the mode objective is taken over (the head runs at K x
            ``mode_edge_points`` configurations of each: at every tuple it would cost several times the rest
            of the step).
        init_from: start from the weights of this model (a checkpoint path or a shipped model's name) instead
            of random ones: a fine-tuning stage, such as the mode objective once the NLL has converged. It
            must be of the same kind, robot and network sizes; trained on the same dataset, it must have had
            the same split (``validation_fraction`` and split seed), so that no held-out environment is
            trained on. The learning rate schedule and the optimizer start afresh. None: random initial
            weights.
        keep_epochs: also keep each epoch's weights as ``epoch_NNN.pt``, for a choice of epoch by a measure
            the loop does not take (``training.select``: the multimodality study on the held-out
            environments).
        seed: seeds the batches and the initial weights, and the split unless ``split_seed`` is set.
        split_seed: seeds the split into training and held-out environments instead of ``seed``, so that a
            fine-tuning stage can be repeated with another ``seed`` on its base's split. None: ``seed``.
        threads: torch CPU threads.
    """

    kind: str = "mnp"
    preset: str = "small"
    num_components: int | None = None
    epochs: int = 50
    envs_per_batch: int = 4
    tuples_per_env: int = 128
    learning_rate: float = 3e-4
    weight_decay: float = 0.0
    validation_fraction: float = 0.1
    patience: int = 10
    max_step: float | None = None
    blocked_only: bool = False
    point_frequencies: int | None = None
    latent_norm: bool | None = None
    occupancy_weight: float = 0.0
    occupancy_hidden: tuple[int, ...] = (128, 128)
    occupancy_points: int = 2048
    occupancy_batch: int = 256
    probe_weight: float = 0.0
    probe_hidden: tuple[int, ...] = (128,)
    probe_per_tuple: int = 4
    cspace_weight: float = 0.0
    cspace_hidden: tuple[int, ...] = (256, 256, 128)
    cspace_points: int = 4096
    cspace_batch: int = 256
    mode_weight: float = 0.0
    mode_edge_points: int = 4
    mode_batch: int = 64
    mode_cross_entropy: bool = False
    mode_means_only: bool = False
    mode_keep_sides: bool = False
    mode_sigma_points: bool = False
    wta_weight: float = 0.0
    init_from: str | None = None
    keep_epochs: bool = False
    seed: int = 0
    split_seed: int | None = None
    threads: int = 2

    @property
    def held_out_seed(self) -> int:
        """The seed of the split into training and held-out environments."""
        return self.seed if self.split_seed is None else self.split_seed

    def __post_init__(self) -> None:
        if self.kind not in ("mnp", "mpnet"):
            raise ValueError(f"kind: expected 'mnp' or 'mpnet', got {self.kind!r}")
        for name in ("epochs", "envs_per_batch", "tuples_per_env", "patience", "threads"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name}: expected a positive integer, got {getattr(self, name)}")
        for name in ("occupancy_weight", "probe_weight", "cspace_weight"):
            weight = getattr(self, name)
            if weight < 0 or (weight > 0 and self.kind != "mnp"):
                raise ValueError(
                    f"{name}: expected a weight >= 0, and 0 for mpnet; got {weight} for {self.kind}"
                )
        if self.mode_weight < 0 or (self.mode_weight > 0 and self.cspace_weight == 0):
            raise ValueError(
                "mode_weight: expected a weight >= 0, and 0 without cspace_weight (the objective asks its "
                f"head); got {self.mode_weight}"
            )
        for name in (
            "probe_per_tuple",
            "cspace_points",
            "cspace_batch",
            "occupancy_points",
            "occupancy_batch",
            "mode_edge_points",
            "mode_batch",
        ):
            if getattr(self, name) < 1:
                raise ValueError(f"{name}: expected a positive integer, got {getattr(self, name)}")
        if self.mode_keep_sides and self.mode_weight == 0:
            raise ValueError(
                "mode_keep_sides: expected a mode objective to keep the sides of (mode_weight > 0)"
            )
        if self.mode_sigma_points and self.mode_weight == 0:
            raise ValueError(
                "mode_sigma_points: expected a mode objective to score the sigma points in (mode_weight > 0)"
            )
        if self.wta_weight < 0 or (self.wta_weight > 0 and self.kind != "mnp"):
            raise ValueError(
                f"wta_weight: expected a weight >= 0, and 0 for mpnet; got {self.wta_weight} for {self.kind}"
            )
        if not 0 <= self.validation_fraction < 1:
            raise ValueError(
                f"validation_fraction: expected a fraction in [0, 1), got {self.validation_fraction}"
            )


def split_seed(config: dict) -> int:
    """The split seed of a training config as a checkpoint records it (``train_config``): ``split_seed``, or
    ``seed`` where that is unset or the config predates it."""
    chosen = config.get("split_seed")
    return int(config["seed"] if chosen is None else chosen)


def build_model(config: TrainConfig, robot: RobotSpec, num_points: int) -> torch.nn.Module:
    """An untrained network for ``robot``: clouds divided by its ``workspace_extent`` (m)."""
    scale, dim, workspace_dim = robot.workspace_extent, robot.dim, robot.workspace_dim
    if config.kind == "mnp":
        extra = {} if config.num_components is None else {"num_components": config.num_components}
        if config.occupancy_weight > 0:
            extra["occupancy_hidden"] = tuple(config.occupancy_hidden)
        if config.probe_weight > 0:
            extra["probe_hidden"] = tuple(config.probe_hidden)
        if config.cspace_weight > 0:
            extra["cspace_hidden"] = tuple(config.cspace_hidden)
        if config.point_frequencies is not None:
            extra["point_frequencies"] = config.point_frequencies
        if config.latent_norm is not None:
            extra["latent_norm"] = config.latent_norm
        return MNPModel(
            mnp_config(config.preset, dim=dim, workspace_dim=workspace_dim, cloud_scale=scale, **extra)
        )
    return MPNetModel(
        mpnet_config(
            config.preset, dim=dim, workspace_dim=workspace_dim, num_points=num_points, cloud_scale=scale
        )
    )


def _initial_weights(
    config: TrainConfig, model: torch.nn.Module, robot: RobotSpec, dataset: ExpertDataset
) -> dict:
    """Load ``config.init_from`` into ``model``; returns what the checkpoint records of where it came from."""
    check_model_robot(config.init_from, robot, "init_from")
    try:
        start = load_pretrained(config.init_from, config.kind)
    except ValueError as exc:
        raise ValueError(f"init_from: {exc}") from None
    expected, found = model.config.to_dict(), start.model.config.to_dict()
    differ = sorted(k for k in expected.keys() | found.keys() if expected.get(k) != found.get(k))
    if differ:
        raise ValueError(
            f"init_from: {config.init_from} has other network sizes than this config builds "
            f"({', '.join(differ)})"
        )
    trained = start.data.get("train_config", {})
    same_data = start.dataset_digest == dataset.digest
    if same_data and (trained.get("validation_fraction"), split_seed(trained)) != (
        config.validation_fraction,
        config.held_out_seed,
    ):
        raise ValueError(
            f"init_from: {config.init_from} was trained on this dataset with another split "
            "(validation_fraction "
            f"{trained.get('validation_fraction')}, split seed {split_seed(trained)}); its training "
            "environments "
            f"would be held out here (set split_seed: {split_seed(trained)} to repeat it with another seed)"
        )
    model.load_state_dict(start.model.state_dict())
    return {
        "source": str(config.init_from),
        "dataset_digest": start.dataset_digest,
        "epoch": start.data.get("epoch"),
        "validation_loss": start.data.get("validation_loss"),
    }


def _batch(
    envs: list[EnvironmentTuples],
    chosen: np.ndarray,
    per_env: int,
    rng: np.random.Generator,
    probes: bool = False,
) -> tuple[tuple[torch.Tensor, ...], dict[str, torch.Tensor]]:
    """((clouds, env_index, current, goal, target), and with ``probes`` {probe_offsets, probe_labels} of the
    same tuples) for the chosen environments."""
    clouds, idx, cur, goal, tgt, offsets, labels = [], [], [], [], [], [], []
    for slot, e in enumerate(chosen):
        t = envs[e]
        pick = rng.integers(0, len(t.current), size=per_env)
        clouds.append(t.cloud)
        idx.append(np.full(per_env, slot))
        cur.append(t.current[pick])
        goal.append(t.goal[pick])
        tgt.append(t.target[pick])
        if probes:
            offsets.append(t.probe_offsets[pick])
            labels.append(t.probe_labels[pick])
    tensors = (
        np.stack(clouds),
        np.concatenate(idx),
        np.concatenate(cur),
        np.concatenate(goal),
        np.concatenate(tgt),
    )
    extra = (
        {
            "probe_offsets": torch.from_numpy(np.concatenate(offsets)),
            "probe_labels": torch.from_numpy(np.concatenate(labels)),
        }
        if probes
        else {}
    )
    return tuple(torch.from_numpy(a) for a in tensors), extra


_SCENE_LABEL_INPUTS = {"occupancy": "occupancy_points", "cspace": "cspace_configs"}
"""Per-environment labels (``EnvironmentTuples.<kind>_labels``) by the name of the head (``MNPModel.<kind>``)
that reads Z and their inputs (the attribute named here)."""


def _scene_labels(t: EnvironmentTuples, kind: str) -> tuple[np.ndarray, np.ndarray]:
    """(inputs (M, ·), labels (M,)) of one environment's ``kind`` labels (see ``_SCENE_LABEL_INPUTS``)."""
    return getattr(t, _SCENE_LABEL_INPUTS[kind]), getattr(t, f"{kind}_labels")


def _labelled_batch(
    envs: list[EnvironmentTuples], chosen: np.ndarray, per_env: int, rng: np.random.Generator, kind: str
) -> tuple[torch.Tensor, torch.Tensor]:
    """(inputs (E, M, ·), labels (E, M)) of per-environment labels for the chosen environments: ``kind``
    ``occupancy`` (workspace points) or ``cspace`` (configurations)."""
    pairs = [_scene_labels(envs[e], kind) for e in chosen]
    picks = [rng.integers(0, len(labels), size=per_env) for _, labels in pairs]
    inputs = np.stack([x[p] for (x, _), p in zip(pairs, picks)])
    labels = np.stack([y[p] for (_, y), p in zip(pairs, picks)])
    return torch.from_numpy(inputs), torch.from_numpy(labels)


@torch.no_grad()
def evaluate(model: torch.nn.Module, envs: list[EnvironmentTuples], chunk: int = 4096) -> float:
    """Mean loss per tuple over every tuple of ``envs`` (NLL for MNP, squared error for MPNet; eval mode)."""
    model.eval()
    total, count = 0.0, 0
    for t in envs:
        cloud = torch.from_numpy(t.cloud[None])
        for s in range(0, len(t.current), chunk):
            cur, goal, tgt = (torch.from_numpy(a[s : s + chunk]) for a in (t.current, t.goal, t.target))
            loss = model.loss(cloud, torch.zeros(len(cur), dtype=torch.long), cur, goal, tgt)
            total += float(loss) * len(cur)
            count += len(cur)
    return total / max(count, 1)


@dataclass(frozen=True)
class CloudSwapNLL:
    """Held-out NLL per tuple (nats; normalized configuration units) of an MNP model with each environment's
    own cloud and with another environment's: the gap is how much the planning net uses the scene.

    Attributes:
        environments, tuples: held-out environments and tuples measured (blocked states only).
        own, swapped: mean NLL with the tuple's cloud and with the next environment's (of the whole dataset).
        cspace_own, cspace_swapped: for a model with a configuration-space head, its mean binary cross-entropy
            (nats) on 4096 configurations per environment, uniform in the joint limits, labelled by the
            collision checker, with the own and the swapped cloud; None without the head.
        cspace_base_rate: the share of those configurations in collision (a constant guess scores its
        entropy).
    """

    environments: int
    tuples: int
    own: float
    swapped: float
    cspace_own: float | None = None
    cspace_swapped: float | None = None
    cspace_base_rate: float | None = None

    @property
    def gap(self) -> float:
        return self.swapped - self.own


@torch.no_grad()
def cloud_swap_nll(checkpoint: str | Path, dataset: ExpertDataset, *, max_envs: int = 80) -> CloudSwapNLL:
    """The NLL with own and swapped clouds on the held-out environments of ``dataset`` (the split it was
    trained with) of a checkpoint or a shipped model's name, over the tuples of blocked states (the states the
    planner asks about, whatever tuples the model was trained on)."""
    ckpt = load_pretrained(checkpoint, "mnp")
    model, config = ckpt.model.eval(), ckpt.data["train_config"]
    if ckpt.dataset_digest != dataset.digest:
        raise ValueError(
            f"dataset: {checkpoint} was trained on another dataset (digest "
            f"{ckpt.data['dataset']['digest'][:12]})"
        )
    robot = get_robot(dataset.robot)
    _, held_out = dataset.split(config["validation_fraction"], split_seed(config))
    envs = make_tuples(
        held_out, robot.lower_array, robot.upper_array, max_step=config.get("max_step"), blocked_only=True
    )[:max_envs]
    order = [e.env for e in dataset.environments]
    if not envs or len(order) < 2:
        raise ValueError(
            "dataset: needs a held-out environment with blocked states and another environment, has "
            f"{len(envs)} of {len(order)}"
        )

    def encode(cloud):
        return model.enet(torch.from_numpy(np.asarray(cloud, dtype=np.float32)[None]))[0]

    if model.cspace is not None:
        label_environments(envs, dataset.robot, dataset.family, seed=config["seed"] + 1, cspace_points=4096)
    own, swapped, count, cspace_own, cspace_swapped = 0.0, 0.0, 0, 0.0, 0.0
    bce = torch.nn.functional.binary_cross_entropy_with_logits
    for t in envs:
        other = dataset.environments[
            (order.index(t.env) + 1) % len(order)
        ]  # the next environment of the dataset
        cur, goal, tgt = (torch.from_numpy(a) for a in (t.current, t.goal, t.target))

        def nll(latent, cur=cur, goal=goal, tgt=tgt):
            return (
                -mixture_log_likelihood(*model.pnet(latent[None].expand(len(cur), -1), cur, goal), tgt)
                .sum()
                .item()
            )

        own += nll(encode(t.cloud))
        swapped += nll(encode(other.cloud))
        count += len(cur)
        if model.cspace is not None:
            configs, labels = (
                torch.from_numpy(t.cspace_configs[None]),
                torch.from_numpy(t.cspace_labels[None]),
            )
            cspace_own += float(bce(model.cspace(encode(t.cloud)[None], configs), labels))
            cspace_swapped += float(bce(model.cspace(encode(other.cloud)[None], configs), labels))
    if model.cspace is None:
        return CloudSwapNLL(len(envs), count, own / count, swapped / count)
    base = float(np.mean([t.cspace_labels.mean() for t in envs]))
    return CloudSwapNLL(
        len(envs),
        count,
        own / count,
        swapped / count,
        cspace_own / len(envs),
        cspace_swapped / len(envs),
        base,
    )


@torch.no_grad()
def evaluate_scene_head(model: MNPModel, envs: list[EnvironmentTuples], kind: str) -> float:
    """Mean BCE of the head on Z named ``kind`` (``occupancy``: workspace points; ``cspace``: configurations)
    over every labelled input of ``envs`` (eval mode)."""
    model.eval()
    head, total = getattr(model, kind), 0.0
    for t in envs:
        inputs, labels = _scene_labels(t, kind)
        logits = head(model.enet(torch.from_numpy(t.cloud[None])), torch.from_numpy(inputs[None]))
        total += float(
            torch.nn.functional.binary_cross_entropy_with_logits(logits, torch.from_numpy(labels[None]))
        )
    return total / max(len(envs), 1)


@torch.no_grad()
def evaluate_modes(
    model: MNPModel,
    envs: list[EnvironmentTuples],
    edge_points: int,
    cross_entropy: bool,
    per_env: int = 32,
    sigma_points: bool = False,
) -> float:
    """Mean mode objective (:meth:`~mnp_drake.networks.MNPModel.colliding_mode_weight`) over ``per_env``
    tuples of each of ``envs``, evenly spaced through its tuples (the same ones every call; eval mode);
    ``sigma_points`` scores each mode's sigma points too, as ``TrainConfig.mode_sigma_points``."""
    model.eval()
    total, count = 0.0, 0
    for t in envs:
        pick = np.unique(np.linspace(0, len(t.current) - 1, per_env).round().astype(int))
        cur, goal = torch.from_numpy(t.current[pick]), torch.from_numpy(t.goal[pick])
        z = model.enet(torch.from_numpy(t.cloud[None])).expand(len(pick), -1)
        log_w, means, sigmas = model.pnet.mixture(model.pnet.features(z, cur, goal))
        total += float(
            model.colliding_mode_weight(
                z,
                cur,
                log_w,
                means,
                edge_points,
                cross_entropy=cross_entropy,
                sigmas=sigmas if sigma_points else None,
            ).sum()
        )
        count += len(pick)
    return total / max(count, 1)


@torch.no_grad()
def evaluate_probes(model: MNPModel, envs: list[EnvironmentTuples]) -> float:
    """Mean collision-probe BCE over every labelled probe of ``envs`` (eval mode)."""
    model.eval()
    total = 0.0
    for t in envs:
        z = model.enet(torch.from_numpy(t.cloud[None])).expand(len(t.current), -1)
        h = model.pnet.features(z, torch.from_numpy(t.current), torch.from_numpy(t.goal))
        logits = model.probe(h, torch.from_numpy(t.probe_offsets))
        total += float(
            torch.nn.functional.binary_cross_entropy_with_logits(logits, torch.from_numpy(t.probe_labels))
        )
    return total / max(len(envs), 1)


LOSS_PLOT_INTERVAL = 30.0
"""Seconds between redraws of a run's loss.png while it trains (drawing it takes ~0.2 s); it is drawn again at
the end."""


def plot_losses(history: list[dict], path: Path, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    epochs = [h["epoch"] for h in history]
    ax.plot(epochs, [h["train"] for h in history], label="train")
    if any(h["validation"] is not None for h in history):
        ax.plot(epochs, [h["validation"] for h in history], label="validation (held-out environments)")
    ax.set_xlabel("epoch")
    ax.set_ylabel("loss (NLL per tuple)" if "mnp" in title else "loss (squared error per tuple)")
    ax.set_title(title)
    ax.legend()
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def epoch_path(out_dir: str | Path, epoch: int) -> Path:
    """Where a run with ``keep_epochs`` keeps the weights of ``epoch`` (0-based)."""
    return Path(out_dir) / f"epoch_{epoch:03d}.pt"


def kept_epoch_paths(out_dir: str | Path) -> list[Path]:
    """The files :func:`epoch_path` has written into ``out_dir``, in epoch order."""
    return sorted(Path(out_dir).glob("epoch_[0-9][0-9][0-9].pt"))


class _Losses(torch.nn.Module):
    """The model's training losses as its forward, so that DistributedDataParallel synchronises their
    gradients."""

    def __init__(self, model: torch.nn.Module) -> None:
        super().__init__()
        self.model = model

    def forward(self, *args: torch.Tensor, **kwargs: object):
        return self.model.losses(*args, **kwargs) if kwargs else self.model.loss(*args)


@dataclass(frozen=True)
class _Processes:
    """This process's place among the training processes (one process: rank 0 of 1)."""

    rank: int = 0
    world: int = 1
    started: bool = False

    @classmethod
    def join(cls) -> _Processes:
        """Join the process group ``torchrun`` describes (``WORLD_SIZE`` > 1: gloo on CPU, NCCL with a GPU);
        one process otherwise."""
        world = int(os.environ.get("WORLD_SIZE", "1"))
        if world == 1:
            return cls()
        if not dist.is_initialized():
            dist.init_process_group("nccl" if torch.cuda.is_available() else "gloo")
            return cls(dist.get_rank(), dist.get_world_size(), True)
        return cls(dist.get_rank(), dist.get_world_size())

    def mean(self, value: float) -> float:
        """``value`` averaged over the processes."""
        if self.world == 1:
            return value
        t = torch.tensor([value], dtype=torch.float64)
        dist.all_reduce(t)
        return float(t.item()) / self.world

    def wait_for_all(self) -> None:
        """Return once every process has come this far (a rank that left while rank 0 still wrote the run
        folder could abort the others' connections)."""
        if self.world > 1:
            dist.barrier()

    def leave(self) -> None:
        if self.started:
            dist.destroy_process_group()


def _shard(
    batch: tuple[torch.Tensor, ...],
    probes: dict[str, torch.Tensor],
    labelled: list[tuple[torch.Tensor | None, torch.Tensor | None]],
    processes: _Processes,
):
    """This process's share of a global batch: its environments (every ``world``-th, from its rank) with their
    tuples, probes and labels."""
    if processes.world == 1:
        return batch, probes, labelled
    clouds, env_index, *rest = batch
    slots = torch.arange(processes.rank, clouds.shape[0], processes.world)
    keep = torch.isin(env_index, slots)
    remap = torch.full((clouds.shape[0],), -1, dtype=env_index.dtype)
    remap[slots] = torch.arange(len(slots), dtype=env_index.dtype)
    batch = (clouds[slots], remap[env_index[keep]], *(x[keep] for x in rest))
    probes = {k: v[keep] for k, v in probes.items()}
    labelled = [(x if x is None else x[slots], y if y is None else y[slots]) for x, y in labelled]
    return batch, probes, labelled


def train(config: TrainConfig, dataset: ExpertDataset, out_dir: str | Path, *, progress: bool = True) -> Path:
    """Train (or resume) into ``out_dir``; returns the path of ``best.pt``.

    Under ``torchrun --nproc-per-node N`` the processes train data-parallel (DistributedDataParallel): each
    draws the same global batch of ``envs_per_batch`` environments and trains on every N-th of them, so the
    loss curve is the one process's for the same seed (``envs_per_batch`` should be a multiple of N); rank 0
    alone writes the run folder.
    """
    processes = _Processes.join()
    try:
        best = _train(config, dataset, Path(out_dir), progress and processes.rank == 0, processes)
        processes.wait_for_all()
        return best
    finally:
        processes.leave()


def _train(
    config: TrainConfig, dataset: ExpertDataset, out_dir: Path, progress: bool, processes: _Processes
) -> Path:
    writer = processes.rank == 0
    if writer:
        out_dir.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(config.threads)
    robot = get_robot(dataset.robot)
    train_set, val_set = dataset.split(config.validation_fraction, config.held_out_seed)
    lower, upper = robot.lower_array, robot.upper_array
    train_envs = make_tuples(
        train_set, lower, upper, max_step=config.max_step, blocked_only=config.blocked_only
    )
    val_envs = make_tuples(val_set, lower, upper, max_step=config.max_step, blocked_only=config.blocked_only)
    if not train_envs:
        raise ValueError("dataset: no training tuples (is the dataset empty?)")
    occupancy = config.kind == "mnp" and config.occupancy_weight > 0
    probes = config.kind == "mnp" and config.probe_weight > 0
    cspace = config.kind == "mnp" and config.cspace_weight > 0
    modes = cspace and config.mode_weight > 0
    wta = config.wta_weight > 0
    label_environments(
        train_envs + val_envs,
        robot.name,
        dataset.family,
        seed=config.seed,
        occupancy_points=config.occupancy_points if occupancy else 0,
        probes_per_tuple=config.probe_per_tuple if probes else 0,
        cspace_points=config.cspace_points if cspace else 0,
    )
    uninformed = UninformedSampler.fit(
        *(np.concatenate([getattr(t, k) for t in train_envs]) for k in ("current", "goal", "target"))
    )
    num_points = train_envs[0].cloud.shape[0]
    torch.manual_seed(config.seed)
    model = build_model(config, robot, num_points)
    initial = _initial_weights(config, model, robot, dataset) if config.init_from is not None else None
    optimizer = torch.optim.Adam(
        model.parameters(), lr=config.learning_rate, weight_decay=config.weight_decay
    )
    losses = _Losses(model)
    if processes.world > 1:
        losses = DistributedDataParallel(losses, find_unused_parameters=True)
    n_tuples = sum(len(t.current) for t in train_envs)
    batch = config.envs_per_batch * config.tuples_per_env
    steps_per_epoch = max(1, math.ceil(n_tuples / batch))
    total_steps = steps_per_epoch * config.epochs

    def schedule(step):
        return 0.05 + 0.95 * 0.5 * (1 + math.cos(math.pi * min(step, total_steps) / total_steps))

    scheduler = torch.optim.lr_scheduler.LambdaLR(optimizer, schedule)
    history: list[dict] = []
    start_epoch, best, since_best = 0, math.inf, 0
    last_path, best_path = out_dir / "last.pt", out_dir / "best.pt"
    meta = {
        "dataset": {"digest": dataset.digest, "summary": dataset_summary(dataset)},
        "seed": config.seed,
        "train_config": to_dict(config),
        "versions": versions(),
        "uninformed": {"step": uninformed.step, "sigma": uninformed.sigma},
        **({"init_from": initial} if initial is not None else {}),
    }
    if last_path.exists():
        previous = load_checkpoint(last_path, robot=robot, kind=config.kind)
        recorded = {
            **to_dict(TrainConfig()),
            **previous.data["train_config"],
        }  # a field added since: its default then
        if previous.dataset_digest != dataset.digest or recorded != to_dict(config):
            raise ValueError(f"{last_path}: made from another dataset or config; use a new output folder")
        model.load_state_dict(previous.model.state_dict())
        optimizer.load_state_dict(previous.data["optimizer"])
        scheduler.load_state_dict(previous.data["scheduler"])
        history = previous.data["history"]
        start_epoch = previous.data["epoch"] + 1
        best, since_best = previous.data["best"], previous.data["since_best"]
        logger.info("resuming %s at epoch %d", out_dir, start_epoch)
    if writer:
        atomic_write_text(out_dir / "train.yaml", dump_yaml(config))
    rng = np.random.default_rng([config.seed, start_epoch])
    bar = tqdm(
        range(start_epoch, config.epochs), desc=f"train {config.kind} {robot.name}", disable=not progress
    )
    loss_plot, plot_title, last_plot = (
        out_dir / "loss.png",
        f"{config.kind} {robot.name} ({dataset.family})",
        time.perf_counter(),
    )

    def per_step(total: float) -> float:
        """An epoch's running total a step, averaged over the processes' shards (a collective call)."""
        return processes.mean(total / steps_per_epoch)

    for epoch in bar:
        if since_best >= config.patience:
            break
        model.train()
        t0, running, running_occ, running_probe, running_cspace, running_modes, running_wta = (
            time.perf_counter(),
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        )
        for _ in range(steps_per_epoch):
            chosen = rng.choice(
                len(train_envs), size=min(config.envs_per_batch, len(train_envs)), replace=False
            )
            batch_tensors, probe_tensors = _batch(train_envs, chosen, config.tuples_per_env, rng, probes)
            occ_tensors = (
                _labelled_batch(train_envs, chosen, config.occupancy_batch, rng, "occupancy")
                if occupancy
                else (None, None)
            )
            cspace_tensors = (
                _labelled_batch(train_envs, chosen, config.cspace_batch, rng, "cspace")
                if cspace
                else (None, None)
            )
            batch_tensors, probe_tensors, (occ_tensors, cspace_tensors) = _shard(
                batch_tensors, probe_tensors, [occ_tensors, cspace_tensors], processes
            )
            if occupancy or probes or cspace or wta:
                parts = losses(
                    *batch_tensors,
                    *occ_tensors,
                    **probe_tensors,
                    cspace_configs=cspace_tensors[0],
                    cspace_labels=cspace_tensors[1],
                    mode_edge_points=config.mode_edge_points if modes else 0,
                    mode_batch=config.mode_batch,
                    mode_cross_entropy=config.mode_cross_entropy,
                    mode_means_only=config.mode_means_only,
                    mode_keep_sides=config.mode_keep_sides,
                    mode_sigma_points=config.mode_sigma_points,
                    wta=wta,
                )
                loss, total = parts.nll, parts.nll
                if occupancy:
                    total = total + config.occupancy_weight * parts.occupancy
                    running_occ += parts.occupancy.item()
                if probes:
                    total = total + config.probe_weight * parts.probe
                    running_probe += parts.probe.item()
                if cspace:
                    total = total + config.cspace_weight * parts.cspace
                    running_cspace += parts.cspace.item()
                if modes:
                    total = total + config.mode_weight * parts.modes
                    running_modes += parts.modes.item()
                if wta:
                    total = total + config.wta_weight * parts.wta
                    running_wta += parts.wta.item()
            else:
                loss = total = losses(*batch_tensors)
            optimizer.zero_grad()
            total.backward()
            optimizer.step()
            scheduler.step()
            running += loss.item()

        train_loss = per_step(running)
        val_loss = evaluate(model, val_envs) if val_envs else None
        val_modes = (
            evaluate_modes(
                model,
                val_envs,
                config.mode_edge_points,
                config.mode_cross_entropy,
                sigma_points=config.mode_sigma_points,
            )
            if modes and val_envs
            else None
        )
        seconds = time.perf_counter() - t0
        history.append(
            {
                "epoch": epoch,
                "train": train_loss,
                "validation": val_loss,
                "seconds": seconds,
                "samples_per_second": steps_per_epoch * batch / seconds,
                "processes": processes.world,
                "occupancy_bce": per_step(running_occ) if occupancy else None,
                "validation_occupancy_bce": evaluate_scene_head(model, val_envs, "occupancy")
                if occupancy and val_envs
                else None,
                "probe_bce": per_step(running_probe) if probes else None,
                "validation_probe_bce": evaluate_probes(model, val_envs) if probes and val_envs else None,
                "cspace_bce": per_step(running_cspace) if cspace else None,
                "validation_cspace_bce": evaluate_scene_head(model, val_envs, "cspace")
                if cspace and val_envs
                else None,
                "colliding_mode_weight": per_step(running_modes) if modes else None,
                "validation_colliding_mode_weight": val_modes,
                "wta": per_step(running_wta) if wta else None,
            }
        )
        # the planning net's objective on held-out environments picks best.pt (and counts patience)
        score = (val_loss if val_loss is not None else train_loss) + (
            config.mode_weight * val_modes if val_modes is not None else 0.0
        )
        improved = score < best
        best, since_best = (score, 0) if improved else (best, since_best + 1)
        state = {
            **meta,
            "history": history,
            "epoch": epoch,
            "best": best,
            "since_best": since_best,
            "optimizer": optimizer.state_dict(),
            "scheduler": scheduler.state_dict(),
        }
        snapshot = {**meta, "history": history, "epoch": epoch, "validation_loss": val_loss}
        if not writer:
            continue
        if improved:
            save_checkpoint(best_path, model, robot, **snapshot)
        if config.keep_epochs:
            save_checkpoint(epoch_path(out_dir, epoch), model, robot, **snapshot)
        save_checkpoint(last_path, model, robot, **state)
        if time.perf_counter() - last_plot >= LOSS_PLOT_INTERVAL:
            plot_losses(history, loss_plot, plot_title)
            last_plot = time.perf_counter()
        bar.set_postfix(train=f"{train_loss:.3f}", val="-" if val_loss is None else f"{val_loss:.3f}")
    bar.close()
    if history and writer:
        plot_losses(history, loss_plot, plot_title)
    return best_path


def export_program(checkpoint_path: str | Path, out_path: str | Path) -> Path:
    """Export the checkpoint's model (eval mode) with ``torch.export`` to a ``.pt2`` file
    (``torch.export.load(path).module()`` runs it, with no mnp_drake needed). It takes the model's ``forward``
    arguments: clouds (E, N, wd), env_index (B,), current (B, d), goal (B, d), for any number of clouds E and
    queries B, and (MNP) any cloud size N."""
    model = load_checkpoint(checkpoint_path).model.eval()
    cfg = model.config
    n = getattr(cfg, "num_points", 64)
    example = (
        torch.zeros(2, n, cfg.workspace_dim),
        torch.zeros(3, dtype=torch.long),
        torch.zeros(3, cfg.dim),
        torch.zeros(3, cfg.dim),
    )
    envs, queries = (
        torch.export.Dim("clouds", min=1, max=1 << 16),
        torch.export.Dim("queries", min=1, max=1 << 24),
    )
    cloud_dims = (
        {0: envs}
        if hasattr(cfg, "num_points")
        else {0: envs, 1: torch.export.Dim("points", min=2, max=1 << 24)}
    )
    with torch.no_grad():
        program = torch.export.export(
            model, example, dynamic_shapes=(cloud_dims, {0: queries}, {0: queries}, {0: queries})
        )
    atomic_write(out_path, lambda f: torch.export.save(program, f))
    return Path(out_path)
