"""Choosing a run's epoch by the paper's multimodality study on its held-out environments.

A run trained with ``keep_epochs`` keeps every epoch's weights. The held-out NLL that picks ``best.pt`` does
not see what the multimodality target asks (modes on both sides of a block, few colliding next
configurations), and on the 2-D point that share moves by 10-15 points from one epoch to the next.
:func:`score_epochs` runs the study (:mod:`mnp_drake.multimodality`) on the run's validation environments,
which are of the seen split and never trained on, so that choosing an epoch by it leaves the unseen
environments for the report.

    python scripts/select_epoch.py runs/point2d_finetune_keep --data data/point2d
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

from tqdm import tqdm

from mnp_drake.checkpoint import load_checkpoint
from mnp_drake.learned_planners import MnpPlanner, MPNetPlanner, NeuralPlannerOptions, Replanner
from mnp_drake.multimodality import blocked_state_modes, next_configuration_collision_rates, study_worlds
from mnp_drake.training.dataset import ExpertDataset
from mnp_drake.training.train import kept_epoch_paths, split_seed

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class EpochScore:
    """The multimodality study of one kept epoch, on the run's held-out environments.

    Attributes:
        epoch: the epoch (0-based).
        path: its checkpoint.
        validation_nll: its held-out NLL (nats per tuple), as the training loop measured it.
        ratio: MNP's next-configuration collision rate over MPNet's (the target: at most 0.6).
        two_sided: the share of blocked states with two components of weight >= 0.1 on different sides of the
            block (the target: at least 0.5).
        heavy: the mean number of components with weight > 0.1 in those states.
    """

    epoch: int
    path: Path
    validation_nll: float | None
    ratio: float
    two_sided: float
    heavy: float


def kept_epochs(run_dir: str | Path) -> list[Path]:
    """The ``epoch_NNN.pt`` files of a run, in epoch order."""
    paths = kept_epoch_paths(run_dir)
    if not paths:
        raise ValueError(f"run_dir: {run_dir} has no epoch_NNN.pt files (train with keep_epochs: true)")
    return paths


def validation_envs(run_dir: str | Path, dataset: ExpertDataset) -> list[int]:
    """The family indices of the environments the run held out (its config's ``validation_fraction`` and
    split seed); raises ValueError when the run was trained on another dataset."""
    first = load_checkpoint(kept_epochs(run_dir)[0])
    if first.dataset_digest != dataset.digest:
        raise ValueError(
            f"dataset: {run_dir} was trained on another dataset (digest "
            f"{first.data.get('dataset', {}).get('digest')}, "
            f"this one {dataset.digest})"
        )
    config = first.data["train_config"]
    return [e.env for e in dataset.split(config["validation_fraction"], split_seed(config))[1].environments]


def score_epochs(
    run_dir: str | Path,
    dataset: ExpertDataset,
    mpnet_model: str | Path,
    *,
    states_per_env: int = 50,
    blocked_states: int = 200,
    seed: int = 0,
    progress: bool = True,
) -> list[EpochScore]:
    """The multimodality study (MNP at ``sigma_scale`` 1 against ``mpnet_model``) of every kept epoch of a 2-D
    point run, on its held-out environments, with the same states for every epoch."""

    if dataset.robot != "point2d":
        raise ValueError(
            f"dataset: the multimodality study is on the 2-D point; this dataset is for {dataset.robot}"
        )
    envs = validation_envs(run_dir, dataset)
    worlds, clouds = study_worlds("point2d", envs, seed)
    mpnet = MPNetPlanner.from_pretrained(
        mpnet_model, None, NeuralPlannerOptions.from_fields(seed=seed, replanner=Replanner.NEURAL)
    )
    if mpnet.checkpoint.dataset_digest != dataset.digest:
        logger.warning(
            "mpnet_model: trained on another dataset than this run's; the paper compares MNP with an MPNet "
            "trained on the same expert paths"
        )
    scores = []
    for path in tqdm(kept_epochs(run_dir), desc="score epochs", disable=not progress):
        mnp = MnpPlanner.from_pretrained(
            path, None, NeuralPlannerOptions.from_fields(seed=seed, sigma_scale=1.0)
        )
        rates = next_configuration_collision_rates(
            mnp, mpnet.with_options(), envs, worlds, clouds, states_per_env, seed
        )
        heavy, two_sided = blocked_state_modes(mnp, worlds, clouds, blocked_states, seed)
        data = mnp.checkpoint.data
        scores.append(
            EpochScore(int(data["epoch"]), path, data.get("validation_loss"), rates.ratio, two_sided, heavy)
        )
        logger.info("epoch %d: ratio %.2f, two-sided %.0f %%", scores[-1].epoch, rates.ratio, 100 * two_sided)
    return scores


def choose_epoch(scores: list[EpochScore], max_ratio: float = 0.6) -> EpochScore:
    """The epoch with the most two-sided blocked states among those whose collision ratio is at most
    ``max_ratio`` (the lowest ratio when none is); ties go to the earlier epoch."""
    if not scores:
        raise ValueError("scores: empty")
    within = [s for s in scores if s.ratio <= max_ratio]
    if not within:
        return min(scores, key=lambda s: (s.ratio, s.epoch))
    return max(within, key=lambda s: (s.two_sided, -s.epoch))
