"""The paper's multimodality study on the 2-D point: next-configuration collision rates of MNP and MPNet, how
many of MNP's mixture components go round a block on either side, and the figure of their samples in front of
a block."""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from mnp_drake.benchmark import family_environment
from mnp_drake.collision import make_world
from mnp_drake.planners import make_planner
from mnp_drake.planning import PlanningProblem
from mnp_drake.pointcloud import sample_surface_points
from mnp_drake.queries import blocked_state, sample_queries
from mnp_drake.robot import get_robot
from mnp_drake.scenes import get_family

if TYPE_CHECKING:
    from mnp_drake.collision import CollisionWorld
    from mnp_drake.learned_planners import MnpPlanner, MPNetPlanner
    from mnp_drake.planning import Planner
    from mnp_drake.scenes import Obstacle


@dataclass(frozen=True)
class CollisionRates:
    """Next-configuration collisions of MNP and MPNet on the same states, counted per environment.

    Attributes:
        mnp_hits: colliding next configurations of MNP in each environment (E,): one sample of its mixture,
            the paper's measure.
        mpnet_hits: the same for MPNet (E,).
        states: states sampled in each environment (E,).
        colliding_mode_weight: MNP's mixture weight on components whose mean's edge from c_t collides, summed
            over each environment's states (E,): where the collisions come from, the modes or their spread.
        screened_hits: where MNP has a configuration-space screen, the colliding first tries of its planner in
            each environment (E,): of N_col samples, the first in the screen's order (what the planner
            edge-checks first; MPNet's planner tries its samples as drawn, so its first try is one sample).
            None without one.
        configuration_hits: the same samples as ``mnp_hits`` and ``mpnet_hits`` counted where the next
            configuration itself collides, not its edge from c_t (E, 2): MNP's, MPNet's. The paper's words
            ("next-configuration collision") fit either; the edge is the stricter and the headline.
    """

    mnp_hits: np.ndarray
    mpnet_hits: np.ndarray
    states: np.ndarray
    colliding_mode_weight: np.ndarray
    screened_hits: np.ndarray | None = None
    configuration_hits: np.ndarray | None = None

    @property
    def configuration_ratio(self) -> float | None:
        """MNP's rate of colliding next configurations (the configuration alone) over MPNet's (None if not
        counted)."""
        if self.configuration_hits is None:
            return None
        mnp, mpnet = self.configuration_hits.sum(axis=0)
        return float(mnp / mpnet) if mpnet > 0 else float("nan")

    @property
    def colliding_modes(self) -> float:
        """The mean share of MNP's mixture weight on modes whose edge from c_t collides."""
        return float(self.colliding_mode_weight.sum() / self.states.sum())

    @property
    def screened(self) -> float | None:
        """The collision rate of MNP's screened first tries over all states (None without a screen)."""
        return None if self.screened_hits is None else float(self.screened_hits.sum() / self.states.sum())

    @property
    def mnp(self) -> float:
        """MNP's collision rate over all states."""
        return float(self.mnp_hits.sum() / self.states.sum())

    @property
    def mpnet(self) -> float:
        """MPNet's collision rate over all states."""
        return float(self.mpnet_hits.sum() / self.states.sum())

    @property
    def ratio(self) -> float:
        """MNP's rate over MPNet's (the paper: 20 % / 42 % = 0.48)."""
        return self.mnp / self.mpnet if self.mpnet > 0 else float("nan")

    def ratio_interval(
        self, level: float = 0.95, resamples: int = 2000, seed: int = 0
    ) -> tuple[float, float]:
        """A bootstrap interval of :attr:`ratio` that resamples whole environments (states of one environment
        are not independent)."""
        rng = np.random.default_rng(seed)
        idx = rng.integers(len(self.states), size=(resamples, len(self.states)))
        ratios = self.mnp_hits[idx].sum(axis=1) / np.maximum(self.mpnet_hits[idx].sum(axis=1), 1)
        lo, hi = np.quantile(ratios, [(1 - level) / 2, (1 + level) / 2])
        return float(lo), float(hi)


def study_worlds(robot: str, envs: list[int], seed: int = 0) -> tuple[list[CollisionWorld], list[np.ndarray]]:
    """The worlds of environments ``envs`` of the robot's scene family, and a cloud of each (seeded by
    ``seed``): what the collision rates and the blocked-state modes are measured in."""

    spec = get_robot(robot)
    family = get_family(spec.default_family)
    worlds = [make_world(spec, family.make(env)) for env in envs]
    return worlds, [sample_surface_points(world, seed=seed) for world in worlds]


def next_configuration_collision_rates(
    mnp: MnpPlanner,
    mpnet: MPNetPlanner,
    envs: list[int],
    worlds: list[CollisionWorld],
    clouds: list[np.ndarray],
    states_per_env: int = 50,
    seed: int = 0,
) -> CollisionRates:
    """The paper's next-configuration collision rate: from free states c_t toward goals of non-trivial queries
    in environments ``envs`` (their ``worlds`` and ``clouds``: :func:`study_worlds`), one sample of c_{t+1}
    from each planner's network; the share whose edge c_t → c_{t+1} collides.

    ``mnp`` and ``mpnet`` are an MnpPlanner and an MPNetPlanner (their sampling options as configured). Where
    MNP screens its candidates, its planner's first tries are counted too
    (:attr:`CollisionRates.screened_hits`)."""

    screening = (
        mnp.with_options() if mnp.screens_candidates else None
    )  # its own draws: the paper's measure stays as it was
    hits = np.zeros(
        (len(envs), 5), dtype=int
    )  # MNP's, MPNet's edges; MNP's screened first try; MNP's, MPNet's configurations
    states = np.zeros(len(envs), dtype=int)
    mode_weight = np.zeros(len(envs))
    for i, (env, world, cloud) in enumerate(zip(envs, worlds, clouds, strict=True)):
        for q in sample_queries(world, states_per_env, seed=np.random.default_rng([seed, env, 3])):
            states[i] += 1
            for j, planner in enumerate((mnp, mpnet)):
                nxt = planner.sample_next(cloud, q.start, q.goal, 1)[0]
                hits[i, j] += not world.edge_is_free(q.start, nxt)
                hits[i, 3 + j] += not world.is_free(nxt)
            w, mu, _ = mnp.mixture(cloud, q.start, q.goal)
            means = mnp.robot.denormalize(mu)
            mode_weight[i] += w[
                ~world.edges_are_free(np.repeat(q.start[None], len(means), axis=0), means)
            ].sum()
            if screening is not None:
                first = screening.sample_next(cloud, q.start, q.goal, mnp.options.steps.max_samples)[0]
                hits[i, 2] += not world.edge_is_free(q.start, first)
    return CollisionRates(
        hits[:, 0],
        hits[:, 1],
        states,
        mode_weight,
        hits[:, 2] if screening is not None else None,
        hits[:, 3:],
    )


def study_blocked_states(
    worlds: list[CollisionWorld], n_states: int, seed: int = 0
) -> Iterator[tuple[int, np.ndarray, np.ndarray]]:
    """The study's ``n_states`` blocked states of the 2-D point (c_t in front of a block, the goal behind it:
    :func:`~mnp_drake.queries.blocked_state`) in ``worlds``, each as (world index, c_t, goal), the same ones
    for the same ``seed``."""
    rng = np.random.default_rng(seed)
    candidates = list(range(len(worlds)))
    drawn = 0
    while drawn < n_states:
        if not candidates:
            raise ValueError("worlds: none has a block with free space in front of and behind it")
        k = candidates[int(rng.integers(len(candidates)))]
        state = blocked_state(worlds[k], rng)
        if state is None:  # blocked_state tried every face of every block there
            candidates.remove(k)
            continue
        drawn += 1
        yield k, state[0], state[1]


def _offsets(start: np.ndarray, goal: np.ndarray, points: np.ndarray) -> np.ndarray:
    """The signed distance (m; positive on the left) of each of ``points`` (N, 2) from the line start →
    goal."""
    d = (goal - start) / np.linalg.norm(goal - start)
    return d[0] * (points[:, 1] - start[1]) - d[1] * (points[:, 0] - start[0])


def blocked_state_modes(
    mnp: MnpPlanner, worlds: list[CollisionWorld], clouds: list[np.ndarray], n_states: int, seed: int = 0
) -> tuple[float, float]:
    """For the study's blocked states (:func:`study_blocked_states`) in ``worlds`` with their ``clouds``: the
    mean number of mixture components with weight > 0.1, and the share of states with two components of weight
    >= 0.1 whose means lie on different sides of the line c_t → goal."""
    heavy, two_sided = [], []
    for k, start, goal in study_blocked_states(worlds, n_states, seed):
        w, mu, _ = mnp.mixture(clouds[k], start, goal)
        side = np.sign(_offsets(start, goal, mnp.robot.denormalize(mu)))
        heavy.append(int((w > 0.1).sum()))
        strong = w >= 0.1
        two_sided.append(bool((side[strong] > 0).any() and (side[strong] < 0).any()))
    return float(np.mean(heavy)), float(np.mean(two_sided))


def expert_sides(
    planner: Planner, worlds: list[CollisionWorld], n_states: int, runs: int, seed: int = 0
) -> np.ndarray:
    """How the expert goes round the study's blocked states (:func:`study_blocked_states`): ``planner`` (an
    expert of the data, seeded by the caller) plans each state ``runs`` times; per state, the share of its
    solved runs that go round the side fewer of them took (n_states,), 0 where every run took one side (NaN
    where none solved). A run's side is that of its waypoint furthest from the line c_t → goal. The share of
    states where it is at least 1 / ``runs`` is how often the expert itself is two-sided there."""
    shares = []
    for k, start, goal in study_blocked_states(worlds, n_states, seed):
        sides = []
        for _ in range(runs):
            result = planner.plan(PlanningProblem(worlds[k], start, goal))
            if result and len(result.path) > 2:
                offset = _offsets(start, goal, result.path[1:-1])
                sides.append(np.sign(offset[np.argmax(np.abs(offset))]))
        sides_arr = np.array(sides)
        shares.append(min(np.mean(sides_arr > 0), np.mean(sides_arr < 0)) if len(sides_arr) else np.nan)
    return np.array(shares)


@dataclass(frozen=True)
class StudyFigure:
    """What :func:`multimodality_figure` drew for its one blocked state.

    Attributes:
        colliding: the share of each network's samples whose step from c_t collides, by panel title.
        start, goal: c_t and the goal behind the block (2,), metres.
        mnp_means: the means of MNP's components of weight >= 0.01 (K', 2), metres, drawn sized by weight.
        mnp_weights: their weights (K',).
        mpnet_mean: MPNet's deterministic prediction (dropout off) (2,), metres.
    """

    colliding: dict[str, float]
    start: np.ndarray
    goal: np.ndarray
    mnp_means: np.ndarray
    mnp_weights: np.ndarray
    mpnet_mean: np.ndarray


def multimodality_figure(
    mnp: MnpPlanner,
    mpnet: MPNetPlanner,
    path: str | Path,
    *,
    env: int | None = None,
    samples: int = 300,
    seed: int = 0,
) -> StudyFigure:
    """Scatter of next-configuration samples of MNP and MPNet (dropout on) for the 2-D point just in front of
    a block of an unseen simple2d environment (``env``, default: the first unseen one), with its goal behind
    the block, so that the two ways around it are about equally short, and the networks' means: MNP's mixture
    components (sized by weight) and MPNet's dropout-free prediction."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.patches as mpatches
    import matplotlib.pyplot as plt

    family = get_family("simple2d")
    env = family.indices("unseen")[0] if env is None else env
    world = make_world("point2d", family.make(env))
    cloud = sample_surface_points(world, 1400, seed=seed)
    state = blocked_state(world, np.random.default_rng(seed))
    if state is None:
        raise ValueError(
            f"env: simple2d environment {env} has no block with free space in front of and behind it"
        )
    start, goal = state
    w, mu, _ = mnp.mixture(cloud, start, goal)
    keep = w >= 0.01
    mnp_means, mnp_weights = mnp.robot.denormalize(mu[keep]), w[keep]
    mpnet_mean = mpnet.prediction(cloud, start, goal)
    fig, axes = plt.subplots(1, 2, figsize=(10, 5), sharey=True)
    inside = {}
    for ax, (label, planner) in zip(axes, (("MNP (mixture density)", mnp), ("MPNet (MSE, dropout)", mpnet))):
        pts = planner.sample_next(cloud, start, goal, samples)
        blocked = ~world.are_free(pts) | ~world.edges_are_free(np.repeat(start[None], len(pts), axis=0), pts)
        inside[label] = float(blocked.mean())
        for o in world.scene.obstacles:
            ax.add_patch(
                mpatches.Rectangle(
                    (o.position[0] - o.size[0] / 2, o.position[1] - o.size[1] / 2),
                    o.size[0],
                    o.size[1],
                    color="0.6",
                )
            )
        ax.scatter(pts[~blocked, 0], pts[~blocked, 1], s=6, c="tab:blue", label="free step")
        ax.scatter(pts[blocked, 0], pts[blocked, 1], s=6, c="tab:red", label="colliding step")
        ax.plot(*start, "go", ms=9, label="c_t")
        ax.plot(*goal, "k*", ms=12, label="goal")
        if planner is mnp:
            ax.scatter(
                mnp_means[:, 0],
                mnp_means[:, 1],
                s=30 + 400 * mnp_weights,
                marker="D",
                facecolors="gold",
                edgecolors="k",
                zorder=5,
                label="mixture means (size: weight)",
            )
        else:
            ax.scatter(
                *mpnet_mean,
                s=120,
                marker="D",
                facecolors="gold",
                edgecolors="k",
                zorder=5,
                label="mean (dropout off)",
            )
        ax.set_title(f"{label}: {100 * inside[label]:.0f}% of steps collide")
        half = min(
            0.5 * np.abs(goal - start).max() + 6.0, 20.0
        )  # a square round the block and both ways past it
        centre = np.clip((start + goal) / 2, -20.0 + half, 20.0 - half)
        ax.set_xlim(centre[0] - half, centre[0] + half)
        ax.set_ylim(centre[1] - half, centre[1] + half)
        ax.set_aspect("equal")
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.06), ncol=3)
    fig.suptitle(f"Next-configuration samples from c_t toward the goal behind a block ({world.scene.name})")
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return StudyFigure(inside, start, goal, mnp_means, mnp_weights, mpnet_mean)


def obstacles_between(path_a: np.ndarray, path_b: np.ndarray, obstacles: Sequence[Obstacle]) -> list[str]:
    """The obstacles that two 2-D paths with the same ends go round on different sides.

    Args:
        path_a: (N, >= 2) configurations of one path, its first two coordinates x, y (m).
        path_b: (M, >= 2) another path from the same start to the same goal.
        obstacles: the scene's obstacles; their centres' x, y are tested.

    Returns:
        The names of the obstacles whose centre the closed loop ``path_a`` + reversed ``path_b`` winds round.
        For collision-free paths every obstacle lies wholly inside or outside that loop, so for a convex
        obstacle the centre decides it.
    """
    a, b = np.asarray(path_a, dtype=float), np.asarray(path_b, dtype=float)
    if a.ndim != 2 or b.ndim != 2 or a.shape[1] < 2 or b.shape[1] < 2 or len(a) < 2 or len(b) < 2:
        raise ValueError(
            f"path_a, path_b: expected (N, >= 2) arrays of at least two configurations, got {a.shape} and "
            f"{b.shape}"
        )
    loop = np.concatenate([a[:, :2], b[::-1, :2]])
    between = []
    for obstacle in obstacles:
        v = loop - np.asarray(obstacle.position[:2])
        angles = np.arctan2(v[:, 1], v[:, 0])
        turns = (np.diff(np.append(angles, angles[0])) + np.pi) % (2 * np.pi) - np.pi
        if round(turns.sum() / (2 * np.pi)) != 0:
            between.append(obstacle.name)
    return between


@dataclass(frozen=True)
class PathSides:
    """One query solved by MNP(RRT) and by its network-free ablation, Uninformed(RRT), in the same world.

    Attributes:
        env: the unseen environment's index.
        query: the query's index in it.
        length_ratio: MNP's path length over the ablation's.
        obstacles_between: the obstacles the two paths go round on different sides
        (:func:`obstacles_between`).
    """

    env: int
    query: int
    length_ratio: float
    obstacles_between: tuple[str, ...]


def path_sides(
    model: str, envs: list[int], queries_per_env: int, *, seed: int = 0, time_limit: float = 1.0
) -> list[PathSides]:
    """Plan the benchmark's queries of ``envs`` (its seeds and clouds, ``seed`` as the benchmark's) with
    MNP(RRT) of ``model`` (a shipped name or a checkpoint path) and with Uninformed(RRT), at their tuned
    sampling and a ``time_limit`` (s) each, and say where the two go round a block on different sides: does
    MNP's path take another way round than the network-free sampler's, and what does that cost in length?
    Queries either planner fails are left out."""

    rows = []
    for env in envs:
        planners = {
            name: make_planner(name, seed=seed + env, time_limit=time_limit, model=model)
            for name in ("mnp", "uninformed")
        }
        robot = planners["mnp"].robot
        if robot.dim != 2 or robot.workspace_dim != 2:
            raise ValueError(
                f"model: the sides of a block are measured for the 2-D point; {model!r} is for {robot.name}"
            )
        world, cloud, queries = family_environment(
            robot, robot.default_family, env, queries_per_env, seed=seed
        )
        for planner in planners.values():
            planner.encode(cloud)
        for qi, q in enumerate(queries):
            problem = PlanningProblem(world, q.start, q.goal, cloud)
            mnp, uninformed = planners["mnp"].plan(problem), planners["uninformed"].plan(problem)
            if mnp and uninformed:
                rows.append(
                    PathSides(
                        env,
                        qi,
                        mnp.length / uninformed.length,
                        tuple(obstacles_between(mnp.path, uninformed.path, world.scene.obstacles)),
                    )
                )
    return rows
