"""The networks (inference side): MNP's PointNet encoder (Enet) and mixture-density planning network (Pnet),
and the MPNet baseline (a fully connected encoder of the flattened cloud and a dropout MLP trained by MSE).

Shapes: B tuples, E environments, N cloud points, wd = 2 or 3 (workspace dimension), d = configuration
dimension, K = mixture components, Z = latent size. Configurations enter and leave the networks normalized to
[-1, 1] by the robot's joint limits; clouds in metres, scaled inside by ``cloud_scale``.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import NamedTuple

import torch
from torch import nn


@dataclass(frozen=True)
class MNPConfig:
    """Sizes of an MNP model (Enet + Pnet).

    Attributes:
        dim: configuration dimension d.
        workspace_dim: cloud point dimension (2 or 3).
        enet_channels: widths of the shared per-point MLP (Conv1d layers), e.g. (64, 128, 1024).
        enet_hidden: widths of the MLP after max-pooling, e.g. (128,).
        latent_dim: size of the environment latent Z.
        pnet_hidden: widths of the planning MLP (PReLU layers).
        num_components: K, Gaussians in the mixture (the authors: 20).
        sigma_eps: added to ELU + 1 so that every sigma is at least this (normalized units).
        cloud_scale: clouds are divided by this (m) before the encoder.
        point_frequencies: F, Fourier features of each point coordinate fed to the point MLP beside the
            coordinates (sin and cos at 2^0 … 2^(F-1) times π·x, x scaled by ``cloud_scale``); 0 feeds the
            coordinates only. Without them the point MLP starts as a near-monotone function of the
            coordinates, whose max over a cloud sits at the cloud's extreme points, which most environments
            share, so the pooled feature (and Z) barely changes between scenes and the NLL's gradient cannot
            change that.
        latent_norm: layer-normalize Z (zero mean, unit variance over its entries, no affine part), so that
            the planning MLP sees the scene on the same scale as the configurations whatever the encoder's
            gain.
        occupancy_hidden: widths of the encoder's auxiliary occupancy head (an MLP from [Z, workspace point]
            to the logit that the point lies inside an obstacle); empty for none. Training only: planning
            never calls it. It makes Z carry the obstacles, which the NLL alone does not (see training.train).
        probe_hidden: widths of the planning net's auxiliary collision-probe head (an MLP from [the planning
            MLP's last hidden layer for (Z, c_t, c_goal), an offset δ (d, normalized)] to the logit that c_t +
            δ is in collision); empty for none. Training only, like the occupancy head. It asks the planning
            net's own features to say where the configuration-space obstacles around c_t are; on link3 it did
            not make the mixture follow the scene (docs/learning.md).
        cspace_hidden: widths of the configuration-space occupancy head (an MLP from [Z, a configuration (d,
            normalized)] to the logit that the robot collides there); empty for none. Trained beside the NLL,
            it makes Z describe the configuration-space obstacles (the workspace occupancy head makes it
            describe the workspace ones); unlike the other auxiliary heads the planner uses it, to check first
            the candidates it predicts free (``NeuralPlannerOptions.screen_candidates``).
    """

    dim: int
    workspace_dim: int
    enet_channels: tuple[int, ...] = (64, 128, 1024)
    enet_hidden: tuple[int, ...] = (128,)
    latent_dim: int = 28
    pnet_hidden: tuple[int, ...] = (1024, 1024, 1024, 512, 256, 32)
    num_components: int = 20
    sigma_eps: float = 1e-3
    cloud_scale: float = 1.0
    point_frequencies: int = 0
    latent_norm: bool = False
    occupancy_hidden: tuple[int, ...] = ()
    probe_hidden: tuple[int, ...] = ()
    cspace_hidden: tuple[int, ...] = ()

    def to_dict(self) -> dict:
        return asdict(self)


MNP_PRESETS: dict[str, dict] = {
    # The authors' code: Conv1d d->64->128->1024, max-pool, 1024->128->28; Pnet PReLU
    # 1024-1024-1024-512-256-32, K = 20.
    "paper": dict(
        enet_channels=(64, 128, 1024),
        enet_hidden=(128,),
        latent_dim=28,
        pnet_hidden=(1024, 1024, 1024, 512, 256, 32),
        num_components=20,
    ),
    # Trains on a laptop CPU in minutes and plans in well under a millisecond a call.
    "small": dict(
        enet_channels=(64, 128, 256),
        enet_hidden=(128,),
        latent_dim=28,
        pnet_hidden=(256, 256, 128, 64),
        num_components=20,
    ),
    # For tests.
    "tiny": dict(
        enet_channels=(16, 32), enet_hidden=(32,), latent_dim=8, pnet_hidden=(32, 32), num_components=4
    ),
}


def mnp_config(
    preset: str, *, dim: int, workspace_dim: int, cloud_scale: float, **overrides: object
) -> MNPConfig:
    """An MNPConfig from a named preset (``paper``, ``small``, ``tiny``) with keyword overrides."""
    if preset not in MNP_PRESETS:
        raise ValueError(f"preset: expected one of {', '.join(MNP_PRESETS)}, got {preset!r}")
    return MNPConfig(
        dim=dim, workspace_dim=workspace_dim, cloud_scale=cloud_scale, **{**MNP_PRESETS[preset], **overrides}
    )


def _mlp(sizes: list[int], *, final_activation: bool, dropout: float = 0.0) -> nn.Sequential:
    layers: list[nn.Module] = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i < len(sizes) - 2 or final_activation:
            layers.append(nn.PReLU())
            if dropout > 0:
                layers.append(nn.Dropout(dropout))
    return nn.Sequential(*layers)


def _prelu_layers(mlp: nn.Sequential) -> tuple[tuple[torch.Tensor, torch.Tensor, torch.Tensor], ...]:
    """The (weight, bias, PReLU weight) of each layer of an MLP of :func:`_mlp` with an activation after
    every layer and no dropout: the parameters themselves, so they follow training and ``load_state_dict``."""
    layers = list(mlp)
    if len(layers) % 2 or not all(
        isinstance(a, nn.Linear) and isinstance(b, nn.PReLU) for a, b in zip(layers[::2], layers[1::2])
    ):
        raise ValueError("mlp: expected Linear and PReLU layers, alternating")
    return tuple((a.weight, a.bias, b.weight) for a, b in zip(layers[::2], layers[1::2]))


class Enet(nn.Module):
    """PointNet-style encoder: a shared per-point MLP, max-pool over points, an MLP to the latent.

    ``forward(clouds)``: clouds (E, N, wd) in metres → Z (E, latent_dim). Works for any N ≥ 1.
    """

    def __init__(self, config: MNPConfig) -> None:
        super().__init__()
        convs: list[nn.Module] = []
        self.frequencies = int(config.point_frequencies)
        width = config.workspace_dim * (1 + 2 * self.frequencies)
        for c in config.enet_channels:
            convs += [nn.Conv1d(width, c, 1), nn.PReLU()]
            width = c
        self.point_mlp = nn.Sequential(*convs)
        self.head = _mlp([width, *config.enet_hidden, config.latent_dim], final_activation=False)
        self.norm = (
            nn.LayerNorm(config.latent_dim, elementwise_affine=False) if config.latent_norm else nn.Identity()
        )
        self.cloud_scale = float(config.cloud_scale)

    def point_features(self, clouds: torch.Tensor) -> torch.Tensor:
        """The point MLP's input: clouds (E, N, wd) in metres → (E, wd·(1 + 2F), N)."""
        x = (clouds / self.cloud_scale).transpose(1, 2)
        if not self.frequencies:
            return x
        scales = (math.pi * 2.0 ** torch.arange(self.frequencies, dtype=x.dtype)).repeat(
            x.shape[1]
        )  # (wd·F,)
        angles = x.repeat_interleave(self.frequencies, dim=1) * scales[None, :, None]
        return torch.cat([x, torch.sin(angles), torch.cos(angles)], dim=1)

    def forward(self, clouds: torch.Tensor) -> torch.Tensor:
        features = self.point_mlp(self.point_features(clouds))  # (E, C, N)
        return self.norm(self.head(features.max(dim=2).values))


class Pnet(nn.Module):
    """Mixture density planning network.

    ``forward(z, current, goal)``: z (B, Z), current and goal (B, d) normalized → (log_weights (B, K),
    means (B, K, d), sigmas (B, K)): log-softmax weights, linear means, one isotropic sigma per component by
    ELU + 1 + eps.
    """

    def __init__(self, config: MNPConfig) -> None:
        super().__init__()
        self.dim, self.k, self.eps = config.dim, config.num_components, float(config.sigma_eps)
        self.body = _mlp([config.latent_dim + 2 * config.dim, *config.pnet_hidden], final_activation=True)
        self._layers = _prelu_layers(self.body)
        last = config.pnet_hidden[-1]
        self.logits = nn.Linear(last, self.k)
        self.means = nn.Linear(last, self.k * self.dim)
        self.sigmas = nn.Linear(last, self.k)

    def features(self, z: torch.Tensor, current: torch.Tensor, goal: torch.Tensor) -> torch.Tensor:
        """The planning MLP's last hidden layer (B, pnet_hidden[-1]), which the mixture's heads read."""
        # the layers applied as functions: nn.Module's per-call machinery cost as much as the arithmetic at
        # a planning step's batch of one
        x = torch.cat([z, current, goal], dim=1)
        for weight, bias, slope in self._layers:
            x = nn.functional.prelu(nn.functional.linear(x, weight, bias), slope)
        return x

    def forward(
        self, z: torch.Tensor, current: torch.Tensor, goal: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        return self.mixture(self.features(z, current, goal))

    def mixture(self, h: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """The mixture (log_weights, means, sigmas) from the planning MLP's features h (B,
        pnet_hidden[-1])."""
        linear = nn.functional.linear
        log_w = torch.log_softmax(linear(h, self.logits.weight, self.logits.bias), dim=1)
        means = linear(h, self.means.weight, self.means.bias).view(-1, self.k, self.dim)
        sigmas = nn.functional.elu(linear(h, self.sigmas.weight, self.sigmas.bias)) + 1.0 + self.eps
        return log_w, means, sigmas


def mixture_log_likelihood(
    log_w: torch.Tensor, means: torch.Tensor, sigmas: torch.Tensor, x: torch.Tensor
) -> torch.Tensor:
    """log Σ_k α_k N(x; μ_k, σ_k² I), shape (B,), by logsumexp. x (B, d)."""
    d = x.shape[1]
    sq = ((x[:, None, :] - means) ** 2).sum(dim=2)
    log_n = -0.5 * d * math.log(2 * math.pi) - d * torch.log(sigmas) - 0.5 * sq / sigmas**2
    return torch.logsumexp(log_w + log_n, dim=1)


def temper_weights(log_w: torch.Tensor, temperature: float) -> torch.Tensor:
    """Log weights (B, K) of the mixture whose weights are ``w ** (1 / temperature)``, renormalized: 1 leaves
    them, ``math.inf`` makes them equal."""
    if temperature == 1.0:
        return log_w
    return (
        torch.log_softmax(log_w / temperature, dim=-1)
        if math.isfinite(temperature)
        else torch.full_like(log_w, -math.log(log_w.shape[-1]))
    )


def sample_mixture(
    log_w: torch.Tensor,
    means: torch.Tensor,
    sigmas: torch.Tensor,
    num_samples: int,
    generator: torch.Generator | None = None,
) -> torch.Tensor:
    """Draw ``num_samples`` from each of B mixtures: (B, S, d)."""
    b, k, d = means.shape
    comp = torch.multinomial(log_w.exp(), num_samples, replacement=True, generator=generator)  # (B, S)
    mu = torch.gather(means, 1, comp[..., None].expand(b, num_samples, d))
    sd = torch.gather(sigmas, 1, comp)[..., None]
    noise = torch.randn(b, num_samples, d, generator=generator, dtype=means.dtype)
    return mu + sd * noise


def relaxed_winner_takes_all(
    means: torch.Tensor, target: torch.Tensor, epsilon: float = 0.05
) -> torch.Tensor:
    """The relaxed winner-takes-all loss of multiple-hypothesis prediction (Rupprecht et al., ICCV 2017): the
    mean over B tuples of (1 - ε) ||μ_k* - y||² for the mean nearest the target plus ε/(K - 1) Σ ||μ_k - y||²
    for the others, means (B, K, d) and target (B, d) normalized. It moves each mode toward the targets it is
    nearest to, so that modes spread over the targets' modes rather than nest around their average, as
    NLL-trained mixtures can (Makansi et al., CVPR 2019)."""
    k = means.shape[1]
    sq = ((means - target[:, None, :]) ** 2).sum(dim=-1)  # (B, K)
    if k == 1:
        return sq.mean()
    nearest = nn.functional.one_hot(sq.argmin(dim=1), k).to(sq.dtype)
    weights = (1.0 - epsilon) * nearest + epsilon / (k - 1) * (1.0 - nearest)
    return (weights * sq).sum(dim=1).mean()


class OccupancyHead(nn.Module):
    """``forward(z, points)``: z (E, Z), points (E, M, wd) in metres → logits (E, M) that each point lies
    inside an obstacle."""

    def __init__(self, config: MNPConfig) -> None:
        super().__init__()
        self.mlp = _mlp(
            [config.latent_dim + config.workspace_dim, *config.occupancy_hidden, 1], final_activation=False
        )
        self.cloud_scale = float(config.cloud_scale)

    def forward(self, z: torch.Tensor, points: torch.Tensor) -> torch.Tensor:
        zz = z[:, None, :].expand(-1, points.shape[1], -1)
        return self.mlp(torch.cat([zz, points / self.cloud_scale], dim=2))[..., 0]


class ProbeHead(nn.Module):
    """``forward(h, offsets)``: the planning MLP's features h (B, H), offsets δ (B, P, d) normalized → logits
    (B, P) that c_t + δ is in collision."""

    def __init__(self, config: MNPConfig) -> None:
        super().__init__()
        self.mlp = _mlp(
            [config.pnet_hidden[-1] + config.dim, *config.probe_hidden, 1], final_activation=False
        )

    def forward(self, h: torch.Tensor, offsets: torch.Tensor) -> torch.Tensor:
        hh = h[:, None, :].expand(-1, offsets.shape[1], -1)
        return self.mlp(torch.cat([hh, offsets], dim=2))[..., 0]


class ConfigurationOccupancyHead(nn.Module):
    """``forward(z, configs)``: z (E, Z), configs (E, M, d) normalized → logits (E, M) that the robot collides
    at each configuration."""

    def __init__(self, config: MNPConfig) -> None:
        super().__init__()
        self.mlp = _mlp([config.latent_dim + config.dim, *config.cspace_hidden, 1], final_activation=False)

    def forward(self, z: torch.Tensor, configs: torch.Tensor) -> torch.Tensor:
        zz = z[:, None, :].expand(-1, configs.shape[1], -1)
        return self.mlp(torch.cat([zz, configs], dim=2))[..., 0]


class MNPLosses(NamedTuple):
    """The training objectives of one batch: the mean NLL, and the auxiliary heads' mean binary
    cross-entropies (None where the head or its labels are absent)."""

    nll: torch.Tensor
    occupancy: torch.Tensor | None = None
    probe: torch.Tensor | None = None
    cspace: torch.Tensor | None = None
    modes: torch.Tensor | None = None
    wta: torch.Tensor | None = None


class MNPModel(nn.Module):
    """Enet + Pnet (+ the optional training-only occupancy and collision-probe heads, and the
    configuration-space head that the planner may use to screen candidates). ``forward(clouds, env_index,
    current, goal)`` encodes each of E clouds once and returns the mixture for each of B tuples (``env_index``
    (B,) picks its cloud)."""

    def __init__(self, config: MNPConfig) -> None:
        super().__init__()
        self.config = config
        self.enet = Enet(config)
        self.pnet = Pnet(config)
        self.occupancy = OccupancyHead(config) if config.occupancy_hidden else None
        self.probe = ProbeHead(config) if config.probe_hidden else None
        self.cspace = ConfigurationOccupancyHead(config) if config.cspace_hidden else None

    def losses(
        self,
        clouds: torch.Tensor,
        env_index: torch.Tensor,
        current: torch.Tensor,
        goal: torch.Tensor,
        target: torch.Tensor,
        occupancy_points: torch.Tensor | None = None,
        occupancy_labels: torch.Tensor | None = None,
        probe_offsets: torch.Tensor | None = None,
        probe_labels: torch.Tensor | None = None,
        cspace_configs: torch.Tensor | None = None,
        cspace_labels: torch.Tensor | None = None,
        mode_edge_points: int = 0,
        mode_batch: int = 64,
        mode_cross_entropy: bool = False,
        mode_means_only: bool = False,
        mode_keep_sides: bool = False,
        mode_sigma_points: bool = False,
        wta: bool = False,
    ) -> MNPLosses:
        """The NLL of ``target`` (B, d) and the auxiliary BCEs, encoding each cloud once. occupancy_points
        (E, M, wd) in metres and occupancy_labels (E, M) in {0, 1} per cloud; probe_offsets (B, P, d)
        normalized and probe_labels (B, P) in {0, 1} (1: c_t + δ collides) per tuple; cspace_configs (E, C, d)
        normalized and cspace_labels (E, C) in {0, 1} (1: the robot collides there) per cloud.
        ``mode_edge_points`` > 0 (with the configuration-space head) adds :meth:`colliding_mode_weight` at
        that many points an edge, over ``mode_batch`` of the B tuples spread evenly through the batch (the
        head runs at K x points of each), ``mode_cross_entropy`` and ``mode_means_only`` as its
        ``cross_entropy`` and ``means_only``, and ``mode_keep_sides`` passes it each tuple's goal (each side's
        weight held) and ``mode_sigma_points`` each mode's sigma (its samples' spread scored too). ``wta``
        adds :func:`relaxed_winner_takes_all` of the means."""
        z_env = self.enet(clouds)
        h = self.pnet.features(z_env[env_index], current, goal)
        log_w, means, sigmas = self.pnet.mixture(h)
        nll = -mixture_log_likelihood(log_w, means, sigmas, target).mean()
        bce = nn.functional.binary_cross_entropy_with_logits
        occupancy = (
            None
            if occupancy_points is None or self.occupancy is None
            else bce(self.occupancy(z_env, occupancy_points), occupancy_labels)
        )
        probe = (
            None
            if probe_offsets is None or self.probe is None
            else bce(self.probe(h, probe_offsets), probe_labels)
        )
        cspace = (
            None
            if cspace_configs is None or self.cspace is None
            else bce(self.cspace(z_env, cspace_configs), cspace_labels)
        )
        modes = None
        if mode_edge_points > 0 and self.cspace is not None:
            pick = torch.arange(0, len(current), max(len(current) // mode_batch, 1))[:mode_batch]
            modes = self.colliding_mode_weight(
                z_env[env_index[pick]],
                current[pick],
                log_w[pick],
                means[pick],
                mode_edge_points,
                cross_entropy=mode_cross_entropy,
                means_only=mode_means_only,
                goal=goal[pick] if mode_keep_sides else None,
                sigmas=sigmas[pick] if mode_sigma_points else None,
            ).mean()
        return MNPLosses(
            nll, occupancy, probe, cspace, modes, relaxed_winner_takes_all(means, target) if wta else None
        )

    def colliding_mode_weight(
        self,
        z: torch.Tensor,
        current: torch.Tensor,
        log_w: torch.Tensor,
        means: torch.Tensor,
        edge_points: int,
        *,
        cross_entropy: bool = False,
        means_only: bool = False,
        goal: torch.Tensor | None = None,
        sigmas: torch.Tensor | None = None,
    ) -> torch.Tensor:
        """Σ_k α_k P(edge c_t → μ_k collides) (B,), an edge's probability the head's largest at
        ``edge_points`` evenly spaced configurations of it (μ_k among them), with the head's weights and z (B,
        Z) held fixed: its gradient moves the mixture's weight and modes off what the head predicts colliding
        and leaves the head and the encoder to their own objectives. current (B, d) and means (B, K, d)
        normalized, log_w (B, K). ``cross_entropy``: Σ_k α_k (-log P(edge free)) instead, whose gradient does
        not vanish deep inside an obstacle, so that it moves such modes out rather than only their weight off
        them. ``means_only``: the weights α_k held fixed too, so that the gradient moves each colliding mode
        out of the obstacle (toward the side the head's gradient points to) and leaves the weights to the NLL,
        which would otherwise gather them on the one mode that is free. ``goal`` (B, 2), for a planar
        configuration space: each side's total weight (the modes left and right of the line c_t → goal) enters
        detached, so the objective may move weight between the modes of one side but gives no gradient that
        moves it from one side to the other; a mode clipping a block is then pushed out of it (or its weight
        handed to its side's other modes) rather than its side emptied. ``sigmas`` (B, K): each mode is scored
        by the mean of its edges' scores to μ_k and to the 2d points μ_k ± σ_k e_i (the unscented transform's
        points at one sigma), so that the objective follows the collisions of the mixture's samples rather
        than of its means alone, and its gradient also narrows a spread that reaches into an obstacle."""
        dim = means.shape[-1]
        ends = means[:, :, None, :]  # (B, K, S, d): S = 1, or 2d + 1 with the sigma points
        if sigmas is not None:
            eye = torch.eye(dim, dtype=means.dtype)
            ends = (
                ends
                + sigmas[:, :, None, None]
                * torch.cat([torch.zeros(1, dim, dtype=means.dtype), eye, -eye])[None, None]
            )
        s = torch.arange(1, edge_points + 1, dtype=means.dtype) / edge_points
        points = (
            current[:, None, None, None, :]
            + s[:, None] * (ends - current[:, None, None, :])[:, :, :, None, :]
        )  # (B, K, S, P, d)
        frozen = {name: p.detach() for name, p in self.cspace.named_parameters()}
        logits = torch.func.functional_call(
            self.cspace, frozen, (z.detach(), points.reshape(len(z), -1, dim))
        )
        worst = logits.reshape(points.shape[:4]).amax(dim=3)  # (B, K, S)
        score = (nn.functional.softplus(worst) if cross_entropy else torch.sigmoid(worst)).mean(
            dim=2
        )  # (B, K)
        w = (log_w.detach() if means_only else log_w).exp()
        if goal is not None:
            if means.shape[-1] != 2:
                raise ValueError(
                    "goal: the sides of the line c_t -> goal need a planar configuration space, got "
                    f"dimension {means.shape[-1]}"
                )
            d, offset = goal - current, means - current[:, None, :]
            left = (d[:, None, 0] * offset[..., 1] - d[:, None, 1] * offset[..., 0]) >= 0  # (B, K)
            side_total = torch.where(
                left, (w * left).sum(dim=1, keepdim=True), (w * ~left).sum(dim=1, keepdim=True)
            )
            w = w / side_total * side_total.detach()
        return (w * score).sum(dim=1)

    def forward(
        self, clouds: torch.Tensor, env_index: torch.Tensor, current: torch.Tensor, goal: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        z = self.enet(clouds)[env_index]
        return self.pnet(z, current, goal)

    def loss(
        self,
        clouds: torch.Tensor,
        env_index: torch.Tensor,
        current: torch.Tensor,
        goal: torch.Tensor,
        target: torch.Tensor,
    ) -> torch.Tensor:
        """Mean negative log-likelihood of ``target`` (B, d)."""
        return self.losses(clouds, env_index, current, goal, target).nll


@dataclass(frozen=True)
class MPNetConfig:
    """Sizes of the MPNet baseline.

    Attributes:
        dim, workspace_dim: as for MNP.
        num_points: the encoder reads a fixed-size cloud flattened (num_points × workspace_dim inputs).
        encoder_hidden: MPNet's contractive encoder widths (512, 256, 128) before the latent.
        latent_dim: 28 in MPNet.
        pnet_hidden: MPNet's planning MLP widths.
        dropout: dropout after every hidden layer, kept on at planning time (MPNet's stochastic sampling).
        cloud_scale: clouds are divided by this (m).
    """

    dim: int
    workspace_dim: int
    num_points: int
    encoder_hidden: tuple[int, ...] = (512, 256, 128)
    latent_dim: int = 28
    pnet_hidden: tuple[int, ...] = (1280, 1024, 896, 768, 512, 384, 256, 256, 128, 64, 32)
    dropout: float = 0.5
    cloud_scale: float = 1.0

    def to_dict(self) -> dict:
        return asdict(self)


MPNET_PRESETS: dict[str, dict] = {
    "paper": dict(
        encoder_hidden=(512, 256, 128),
        latent_dim=28,
        pnet_hidden=(1280, 1024, 896, 768, 512, 384, 256, 256, 128, 64, 32),
    ),
    "small": dict(encoder_hidden=(256, 128), latent_dim=28, pnet_hidden=(256, 256, 128, 64)),
    "tiny": dict(encoder_hidden=(32,), latent_dim=8, pnet_hidden=(32, 32)),
}


def mpnet_config(
    preset: str, *, dim: int, workspace_dim: int, num_points: int, cloud_scale: float, **overrides: object
) -> MPNetConfig:
    """An MPNetConfig from a named preset with keyword overrides."""
    if preset not in MPNET_PRESETS:
        raise ValueError(f"preset: expected one of {', '.join(MPNET_PRESETS)}, got {preset!r}")
    return MPNetConfig(
        dim=dim,
        workspace_dim=workspace_dim,
        num_points=num_points,
        cloud_scale=cloud_scale,
        **{**MPNET_PRESETS[preset], **overrides},
    )


class MPNetModel(nn.Module):
    """MPNet: ``forward(clouds (E, N, wd), env_index (B,), current, goal) -> next (B, d)`` (normalized).

    The cloud is flattened, so N must equal ``config.num_points`` (callers resample).
    """

    def __init__(self, config: MPNetConfig) -> None:
        super().__init__()
        self.config = config
        self.encoder = _mlp(
            [config.num_points * config.workspace_dim, *config.encoder_hidden, config.latent_dim],
            final_activation=False,
        )
        self.pnet = nn.Sequential(
            _mlp(
                [config.latent_dim + 2 * config.dim, *config.pnet_hidden],
                final_activation=True,
                dropout=config.dropout,
            ),
            nn.Linear(config.pnet_hidden[-1], config.dim),
        )
        self.cloud_scale = float(config.cloud_scale)

    def encode(self, clouds: torch.Tensor) -> torch.Tensor:
        return self.encoder((clouds / self.cloud_scale).flatten(1))

    def forward(
        self, clouds: torch.Tensor, env_index: torch.Tensor, current: torch.Tensor, goal: torch.Tensor
    ) -> torch.Tensor:
        z = self.encode(clouds)[env_index]
        return self.pnet(torch.cat([z, current, goal], dim=1))

    def loss(
        self,
        clouds: torch.Tensor,
        env_index: torch.Tensor,
        current: torch.Tensor,
        goal: torch.Tensor,
        target: torch.Tensor,
    ) -> torch.Tensor:
        """Mean squared error of the prediction."""
        return ((self(clouds, env_index, current, goal) - target) ** 2).sum(dim=1).mean()
