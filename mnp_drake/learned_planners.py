"""The learned planners: MNP (the paper's Algorithms 1 to 3), the MPNet baseline and MNP's network-free
ablation.

Each is the online planner (:class:`mnp_drake.online.OnlinePlanner`) over one sampler
(:mod:`mnp_drake.samplers`), built from a checkpoint or a shipped model with the options of its profile.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from mnp_drake.checkpoint import Checkpoint
from mnp_drake.collision import CollisionWorld
from mnp_drake.models import UninformedSampler, load_pretrained, model_profile, uninformed_fit
from mnp_drake.networks import MNPModel
from mnp_drake.online import OnlinePlanner
from mnp_drake.options import NeuralPlannerOptions, Replanner
from mnp_drake.robot import RobotSpec, get_robot
from mnp_drake.samplers import DropoutSampler, GaussianSampler, MixtureSampler

__all__ = [
    "MnpPlanner",
    "MPNetPlanner",
    "NeuralPlannerOptions",
    "Replanner",
    "UninformedPlanner",
    "UninformedSampler",
    "pretrained_options",
]


def pretrained_options(name: str | Path, kind: str = "mnp", **changes: object) -> NeuralPlannerOptions:
    """The options a shipped model or a published checkpoint plans with for ``kind`` (``mnp``, ``uninformed``
    or ``mpnet``): its profile (:func:`mnp_drake.models.model_profile`), with ``changes`` (fields by their own
    names, e.g. ``time_limit=5.0``) on top."""
    return model_profile(name).options(kind).updated(**changes)


class _CheckpointPlanner(OnlinePlanner):
    """An online planner whose sampler is a trained network (``kind`` names the checkpoint kind it needs)."""

    kind = ""

    def __init__(
        self,
        checkpoint: Checkpoint,
        options: NeuralPlannerOptions | None = None,
        *,
        world: CollisionWorld | object | None = None,
    ) -> None:
        if checkpoint.kind != self.kind:
            raise ValueError(
                f"checkpoint: {type(self).__name__} needs an {self.kind} checkpoint, got {checkpoint.kind}"
            )
        options = options or self.default_options()
        self.checkpoint, self.model = checkpoint, checkpoint.model.eval()
        robot = get_robot(checkpoint.robot)
        super().__init__(robot, self._sampler(robot, options), options, self._name(options), world=world)

    @classmethod
    def default_options(cls) -> NeuralPlannerOptions:
        return NeuralPlannerOptions()

    def _sampler(self, robot: RobotSpec, options: NeuralPlannerOptions):
        raise NotImplementedError

    def _name(self, options: NeuralPlannerOptions) -> str:
        raise NotImplementedError

    def with_options(self, **changes: object) -> _CheckpointPlanner:
        return type(self)(self.checkpoint, self.options.updated(**changes), world=self.world)

    @classmethod
    def from_pretrained(
        cls, name: str | Path, checker: object | None = None, options: NeuralPlannerOptions | None = None
    ) -> _CheckpointPlanner:
        """A shipped model (a robot name such as ``panda``, or a model name such as ``panda_mbm``; see
        ``robots/models.yaml``) or a checkpoint path, planning on ``checker``: a
        :class:`~mnp_drake.collision.CollisionWorld` or a Drake ``SceneGraphCollisionChecker`` whose plant
        holds our robot model. Without ``options``, the model's profile."""
        return cls(
            load_pretrained(name, cls.kind), options or pretrained_options(name, cls.kind), world=checker
        )


class MnpPlanner(_CheckpointPlanner):
    """The Multimodal Neural Planner: a PointNet encoder and a mixture density network.

    ``MnpPlanner.from_pretrained("panda", checker).plan(q_start, q_goal)`` plans among the obstacles of a
    caller's own Drake diagram; ``replanner="none"`` gives MNP(Origin), the default ``rrt`` MNP(RRT).
    """

    kind = "mnp"

    def _sampler(self, robot: RobotSpec, options: NeuralPlannerOptions) -> MixtureSampler:
        return MixtureSampler(self.model, robot, options.sampling, options.seed, options.torch_threads)

    def _name(self, options: NeuralPlannerOptions) -> str:
        return f"MNP({options.repair.replanner.label})"

    @property
    def screens_candidates(self) -> bool:
        """Whether each step checks first the candidates its configuration-space head predicts free."""
        return self.sampler.screens

    def mixture(
        self, cloud: np.ndarray, current: np.ndarray, goal: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The predicted mixture for the next configuration, in normalized units: weights (K,), means (K, d),
        sigmas (K,)."""
        with torch.inference_mode():
            log_w, means, sigmas = self.sampler.mixture(self.encode(cloud), current, goal)
        return log_w.exp()[0].numpy(), means[0].numpy(), sigmas[0].numpy()


class MPNetPlanner(_CheckpointPlanner):
    """MPNet (Qureshi et al.), re-implemented: the same online planner with MPNet's deterministic network made
    stochastic by dropout at planning time. ``replanner="neural"`` is MPNet(NR), ``"hybrid"`` MPNet(HR)."""

    kind = "mpnet"

    @classmethod
    def default_options(cls) -> NeuralPlannerOptions:
        return NeuralPlannerOptions.from_fields(replanner=Replanner.HYBRID)

    def _sampler(self, robot: RobotSpec, options: NeuralPlannerOptions) -> DropoutSampler:
        return DropoutSampler(self.model, robot, options.sampling, options.seed, options.torch_threads)

    def _name(self, options: NeuralPlannerOptions) -> str:
        replanner = options.repair.replanner
        return "MPNet" if replanner is Replanner.NONE else f"MPNet({replanner.label})"

    def prediction(self, cloud: np.ndarray, current: np.ndarray, goal: np.ndarray) -> np.ndarray:
        """The network's deterministic next configuration (dropout off: the mean its MSE training learns) from
        ``current`` toward ``goal`` (d,) for the cloud (N, wd); joint units, within the joint limits."""
        return self.sampler.prediction(self.encode(cloud), current, goal)


class UninformedPlanner(OnlinePlanner):
    """The ablation: the same online planner with a sampler that ignores the scene and has no network
    (:class:`~mnp_drake.samplers.UninformedSampler`'s Gaussian). A learned planner that does not beat it has
    learned nothing from the scene.

    With ``screen`` (an MNP model with a configuration-space head) its candidates are screened as
    :class:`MnpPlanner` screens its own: the Gaussian with the learned collision head and without the mixture.
    It is then no longer network-free, and its name says so."""

    kind = "uninformed"

    def __init__(
        self,
        robot: RobotSpec,
        fit: UninformedSampler,
        options: NeuralPlannerOptions = NeuralPlannerOptions(),
        *,
        world: CollisionWorld | object | None = None,
        screen: MNPModel | None = None,
    ) -> None:
        self.fit, self.screen = fit, screen
        sampler = GaussianSampler(fit, robot, options.sampling, options.seed, options.torch_threads, screen)
        name = f"Uninformed({options.repair.replanner.label})" + (", screened" if screen is not None else "")
        super().__init__(robot, sampler, options, name, world=world)

    def with_options(self, **changes: object) -> UninformedPlanner:
        return type(self)(
            self.robot, self.fit, self.options.updated(**changes), world=self.world, screen=self.screen
        )

    @classmethod
    def from_pretrained(
        cls, name: str | Path, checker: object | None = None, options: NeuralPlannerOptions | None = None
    ) -> UninformedPlanner:
        """The ablation of a shipped model (name as for :meth:`MnpPlanner.from_pretrained`) or of a checkpoint
        path: its Gaussian fitted to the model's training data, planning at the model's ablation profile."""
        robot, fit = uninformed_fit(name)
        return cls(robot, fit, options or pretrained_options(name, "uninformed"), world=checker)
