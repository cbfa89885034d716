"""The samplers of the online planner (:class:`mnp_drake.online.Sampler`): where a step's candidates come
from.

- :class:`MixtureSampler`: MNP's Enet and Pnet; one network call gives all N_col candidates from the Gaussian
  mixture, and a model with a configuration-space head screens them (:class:`HeadScreen`).
- :class:`DropoutSampler`: MPNet's MLP with dropout on, once per candidate, in one batched call.
- :class:`GaussianSampler`: the network-free ablation, an isotropic Gaussian one fitted step toward the target
  (:class:`~mnp_drake.models.UninformedSampler` holds the fit), optionally screened by an MNP model's head.

Every sampler works in normalized units (each joint's limits mapped to [-1, 1]) and proposes in joint units.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from mnp_drake.models import UninformedSampler
from mnp_drake.networks import MNPModel, MPNetModel, temper_weights
from mnp_drake.online import Proposal
from mnp_drake.options import SamplingOptions
from mnp_drake.robot import RobotSpec


def normalized(robot: RobotSpec, q: np.ndarray) -> torch.Tensor:
    """A configuration (d,) in joint units as a float32 tensor (d,) in normalized units."""
    return torch.from_numpy(robot.normalize(np.asarray(q, dtype=float)).astype(np.float32))


def in_joints(robot: RobotSpec, x: np.ndarray) -> np.ndarray:
    """Normalized configurations (..., d) in joint units, within the joint limits."""
    return np.clip(robot.denormalize(np.clip(x, -1.0, 1.0)), robot.lower_array, robot.upper_array)


def inside_first(x: np.ndarray) -> np.ndarray:
    """The order (S,) that puts normalized candidates (S, d) inside the joint limits before those outside,
    each group in its given order."""
    return np.argsort((np.abs(x) > 1.0).any(axis=1), kind="stable")


def sample_one_mixture(
    log_w: torch.Tensor, means: np.ndarray, sigmas: np.ndarray, n: int, generator: torch.Generator
) -> np.ndarray:
    """:func:`~mnp_drake.networks.sample_mixture` for one mixture (log weights (K,) as a tensor, means (K, d)
    and sigmas (K,) float32): the same draws from ``generator`` and the same float32 samples (n, d), with the
    arithmetic in numpy, whose operations cost less than torch's on a step's few samples."""
    comp = torch.multinomial(log_w.exp()[None], n, replacement=True, generator=generator)[0].numpy()
    noise = torch.randn(1, n, means.shape[1], generator=generator, dtype=torch.float32)[0].numpy()
    return means[comp] + sigmas[comp][:, None] * noise


def likeliest_first(log_w: np.ndarray, means: np.ndarray, sigmas: np.ndarray, x: np.ndarray) -> np.ndarray:
    """The order (S,) of samples x (S, d) by their log-likelihood under one mixture (log weights (K,), means
    (K, d), sigmas (K,)), most likely first (equal ones in their given order): the order of
    :func:`~mnp_drake.networks.mixture_log_likelihood`, computed in numpy."""
    sq = ((x[:, None, :] - means[None]) ** 2).sum(axis=2)  # (S, K)
    terms = log_w - x.shape[1] * np.log(sigmas) - 0.5 * sq / sigmas**2
    top = terms.max(axis=1, keepdims=True)
    ll = top[:, 0] + np.log(np.exp(terms - top).sum(axis=1))
    return np.argsort(-ll, kind="stable")


def screen_tiers(
    model: MNPModel,
    z: torch.Tensor,
    current: torch.Tensor,
    candidates: torch.Tensor,
    target: torch.Tensor,
    edge_points: int,
) -> np.ndarray:
    """The screen's verdict (S,) on a step's candidates (S, d) going from ``current`` toward ``target`` (d,)
    (all normalized), by the model's configuration-space head for the latent z (1, Z): 0 where it predicts
    free the edge from ``current`` and the straight connection to ``target`` (logit <= 0 at ``edge_points``
    evenly spaced configurations of the edge, the candidate among them, and at the ``edge_points - 1`` between
    the candidate and ``target``), 1 where it predicts only the edge free, 2 for the rest. ``edge_points`` 0:
    0 for the candidates predicted free, 2 for the rest."""
    if edge_points == 0:
        blocked = model.cspace(z, candidates[None])[0] > 0
        return blocked.numpy().astype(np.uint8) * 2
    s = torch.arange(1, edge_points + 1, dtype=candidates.dtype) / edge_points
    edges = current + s[None, :, None] * (candidates - current)[:, None, :]  # (S, P, d), from current
    links = (
        candidates[:, None, :] + s[None, :-1, None] * (target - candidates)[:, None, :]
    )  # its end left out
    points = torch.cat([edges, links], dim=1)
    blocked = model.cspace(z, points.reshape(1, -1, points.shape[-1]))[0].reshape(points.shape[:2]) > 0
    edge_blocked = blocked[:, :edge_points].any(dim=1)
    link_blocked = ~edge_blocked & blocked[:, edge_points:].any(dim=1)
    return (edge_blocked.to(torch.uint8) * 2 + link_blocked.to(torch.uint8)).numpy()


@dataclass(frozen=True)
class HeadScreen:
    """A step's candidates (S, d) judged by an MNP model's configuration-space head (:func:`screen_tiers`),
    a slice at a time."""

    model: MNPModel
    z: torch.Tensor
    current: torch.Tensor
    candidates: torch.Tensor
    target: torch.Tensor
    edge_points: int

    def tiers(self, lo: int, hi: int) -> np.ndarray:
        with torch.inference_mode():
            return screen_tiers(
                self.model, self.z, self.current, self.candidates[lo:hi], self.target, self.edge_points
            )


class _TorchSampler:
    """What the network samplers share: the seeded generator, the cached encoding and the screen."""

    uses_network = True
    can_rank = False

    def __init__(self, robot: RobotSpec, sampling: SamplingOptions, seed: int, threads: int) -> None:
        self.robot, self.sampling, self.threads = robot, sampling, threads
        self.generator = torch.Generator().manual_seed(seed)
        self.rng = np.random.default_rng(seed)
        self._cache: tuple[str, Any] | None = None

    def _encode(self, cloud: torch.Tensor) -> Any:
        raise NotImplementedError

    def encode(self, cloud: np.ndarray) -> Any:
        """The latent of ``cloud`` (N, wd); cached while the same cloud is passed again."""
        torch.set_num_threads(self.threads)
        cloud = np.ascontiguousarray(cloud, dtype=np.float32)
        key = hashlib.sha1(cloud.tobytes()).hexdigest()
        if self._cache is None or self._cache[0] != key:
            with torch.inference_mode():
                self._cache = (key, self._encode(torch.from_numpy(cloud)[None]))
        return self._cache[1]

    def _screen(
        self, model: MNPModel | None, z: Any, current: np.ndarray, x: torch.Tensor, target: np.ndarray
    ) -> HeadScreen | None:
        if model is None:
            return None
        return HeadScreen(
            model,
            z,
            normalized(self.robot, current),
            x,
            normalized(self.robot, target),
            self.sampling.screen_edge_points,
        )


class MixtureSampler(_TorchSampler):
    """MNP's sampler: N_col candidates from the Gaussian mixture Pnet predicts for (z, current, target)."""

    can_rank = True

    def __init__(
        self, model: MNPModel, robot: RobotSpec, sampling: SamplingOptions, seed: int, threads: int = 1
    ):
        super().__init__(robot, sampling, seed, threads)
        self.model = model.eval()

    @property
    def screens(self) -> bool:
        """Whether the candidates are screened by the model's configuration-space head."""
        return self.sampling.screen_candidates and self.model.cspace is not None

    def _encode(self, cloud: torch.Tensor) -> torch.Tensor:
        return self.model.enet(cloud)

    def mixture(self, z: torch.Tensor, current: np.ndarray, target: np.ndarray):
        """Log weights (1, K), means (1, K, d) and sigmas (1, K) of the next configuration (normalized
        units)."""
        return self.model.pnet(z, normalized(self.robot, current)[None], normalized(self.robot, target)[None])

    def propose(self, latent: Any, current: np.ndarray, target: np.ndarray, n: int, ranked: bool) -> Proposal:
        s = self.sampling
        with torch.inference_mode():
            log_w, means, sigmas = (t[0] for t in self.mixture(latent, current, target))
            weights = temper_weights(log_w, s.weight_temperature)
        log_w, means, sigmas = log_w.numpy(), means.numpy(), sigmas.numpy()
        x = sample_one_mixture(weights, means, sigmas * s.sigma_scale, n, self.generator)
        if ranked:  # most likely first under the learned (unwidened) mixture
            x = x[likeliest_first(log_w, means, sigmas, np.clip(x, -1.0, 1.0))]
        if s.clipped_last:
            x = x[inside_first(x)]
        x = np.clip(x, -1.0, 1.0)
        screen = self._screen(
            self.model if self.screens else None, latent, current, torch.from_numpy(x), target
        )
        return Proposal(in_joints(self.robot, x), screen)


class DropoutSampler(_TorchSampler):
    """MPNet's sampler: its MLP with dropout on, once per candidate, in one batched call."""

    def __init__(
        self, model: MPNetModel, robot: RobotSpec, sampling: SamplingOptions, seed: int, threads: int = 1
    ):
        super().__init__(robot, sampling, seed, threads)
        self.model = model.eval()

    def _encode(self, cloud: torch.Tensor) -> torch.Tensor:
        n = self.model.config.num_points
        if cloud.shape[1] != n:
            idx = self.rng.choice(cloud.shape[1], size=n, replace=cloud.shape[1] < n)
            cloud = cloud[:, torch.from_numpy(np.sort(idx))]
        return self.model.encode(cloud)

    def propose(self, latent: Any, current: np.ndarray, target: np.ndarray, n: int, ranked: bool) -> Proposal:
        cur = normalized(self.robot, current).expand(n, -1)
        tgt = normalized(self.robot, target).expand(n, -1)
        with torch.inference_mode():
            self.model.pnet.train()  # dropout on: MPNet's stochastic sampling
            torch.manual_seed(int(self.rng.integers(2**31)))
            x = self.model.pnet(torch.cat([latent.expand(n, -1), cur, tgt], dim=1)).numpy()
            self.model.pnet.eval()
        return Proposal(in_joints(self.robot, x), None)

    def prediction(self, latent: torch.Tensor, current: np.ndarray, target: np.ndarray) -> np.ndarray:
        """The deterministic next configuration (dropout off), joint units within the limits."""
        cur, tgt = normalized(self.robot, current)[None], normalized(self.robot, target)[None]
        with torch.inference_mode():
            self.model.pnet.eval()
            return in_joints(self.robot, self.model.pnet(torch.cat([latent, cur, tgt], dim=1))[0].numpy())


class GaussianSampler(_TorchSampler):
    """The ablation's sampler: :class:`UninformedSampler`'s Gaussian, scene-blind; with ``screen`` (an MNP
    model with a configuration-space head) its candidates are screened by that head, and it reads the
    cloud."""

    can_rank = True

    def __init__(
        self,
        fit: UninformedSampler,
        robot: RobotSpec,
        sampling: SamplingOptions,
        seed: int,
        threads: int = 1,
        screen: MNPModel | None = None,
    ) -> None:
        super().__init__(robot, sampling, seed, threads)
        if screen is not None and (screen.cspace is None or screen.config.dim != robot.dim):
            raise ValueError(
                f"screen: expected an MNP model of a {robot.dim}-joint robot with a configuration-space head "
                "(trained with cspace_weight)"
            )
        self.fit, self.screen = fit, (screen.eval() if screen is not None else None)
        self.uses_network = screen is not None

    def _encode(self, cloud: torch.Tensor) -> torch.Tensor:
        return self.screen.enet(cloud) if self.screen is not None else torch.zeros(1, 0)

    def propose(self, latent: Any, current: np.ndarray, target: np.ndarray, n: int, ranked: bool) -> Proposal:
        robot, s = self.robot, self.sampling
        centre = self.fit.centres(
            robot.normalize(current)[None], robot.normalize(target)[None], self.fit.step
        )
        noise = torch.randn(n, robot.dim, generator=self.generator, dtype=torch.float64).numpy()
        if ranked:  # most likely first under the calibrated spread: nearest the centre
            noise = noise[np.argsort(np.linalg.norm(noise, axis=1))]
        x = centre + self.fit.sigma * s.sigma_scale * noise
        if s.clipped_last:
            x = x[inside_first(x)]
        x = np.clip(x, -1.0, 1.0)
        screen = self._screen(self.screen, latent, current, torch.from_numpy(x.astype(np.float32)), target)
        return Proposal(in_joints(robot, x), screen)
