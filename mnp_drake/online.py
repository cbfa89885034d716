"""The online planner that MNP, MPNet and the network-free ablation share, made of parts.

1. **Bidirectional planning** (the paper's Algorithm 1): path τa grows from the start and τb from the goal; in
   turn the end of one is extended toward the end of the other by one step (Algorithm 2): the sampler proposes
   N_col candidates, the screen (where there is one) orders them, and the first with a free edge is kept; then
   the two ends are tried for a direct connection.
2. **PathSimplify** (lazy vertex contraction, :func:`mnp_drake.paths.simplify`).
3. **IsFeasible**, then **Replan** (Algorithm 3, :mod:`mnp_drake.repair`).

What differs between the planners is the :class:`Sampler`: MNP's mixture, MPNet's dropout regression or the
ablation's Gaussian (:mod:`mnp_drake.samplers`).
"""

from __future__ import annotations

import time
from typing import Any, NamedTuple, Protocol

import numpy as np

from mnp_drake.collision import CollisionWorld, as_world
from mnp_drake.options import NeuralPlannerOptions, StepOptions
from mnp_drake.paths import is_feasible, remove_duplicates, simplify
from mnp_drake.planning import (
    Planner,
    PlanningProblem,
    PlanResult,
    PlanStats,
    PlanStatus,
    as_problem,
    validate_time_limit,
)
from mnp_drake.pointcloud import sample_surface_points
from mnp_drake.repair import Repair
from mnp_drake.robot import RobotSpec


class CandidateScreen(Protocol):
    """A step's verdict on its candidates, asked a slice at a time: ``tiers(lo, hi)`` (hi - lo,) is 0 where
    the edge and the connection onward are predicted free, 1 where only the edge is, 2 for the rest."""

    def tiers(self, lo: int, hi: int) -> np.ndarray: ...


class Proposal(NamedTuple):
    """A step's candidates (n, d) in joint units within the joint limits, in the order to try them, and their
    screen (None without one)."""

    candidates: np.ndarray
    screen: CandidateScreen | None


class Sampler(Protocol):
    """Where a step's candidates come from.

    Attributes:
        uses_network: whether the sampler reads the obstacle cloud through a network (its calls and time are
            counted as network calls; the planner samples a cloud when the caller gives none).
        can_rank: whether :meth:`propose` can order its candidates most likely first.
    """

    uses_network: bool
    can_rank: bool

    def encode(self, cloud: np.ndarray) -> Any:
        """The latent of an obstacle cloud (N, wd), cached while the same cloud comes again."""

    def propose(self, latent: Any, current: np.ndarray, target: np.ndarray, n: int, ranked: bool) -> Proposal:
        """``n`` candidates from ``current`` toward ``target`` (d,), joint units; ``ranked``: most likely
        first."""


SCREEN_CHUNK = 4
"""Candidates a step's screen judges in one call: a step whose first predicted-free candidates are free asks
the screen only about the chunks up to them. The order of the candidates does not depend on it."""


class Budget:
    """The wall-clock budget of one query (s)."""

    def __init__(self, limit: float) -> None:
        self.t0, self.limit = time.perf_counter(), limit

    def elapsed(self) -> float:
        return time.perf_counter() - self.t0

    def left(self) -> float:
        return self.limit - self.elapsed()


class OnlinePlanner(Planner):
    """The online planner over a :class:`Sampler`.

    ``world`` is a :class:`~mnp_drake.collision.CollisionWorld` or a caller's Drake
    ``SceneGraphCollisionChecker`` whose plant holds this robot and the obstacles.
    """

    def __init__(
        self,
        robot: RobotSpec,
        sampler: Sampler,
        options: NeuralPlannerOptions,
        name: str,
        *,
        world: CollisionWorld | object | None = None,
    ) -> None:
        self.robot, self.sampler, self.options, self.name = robot, sampler, options, name
        self.world = as_world(world, robot)
        if self.world is not None:
            self._check_world(self.world)
        self.repair = Repair(options.repair, options.seed)
        self.checks = CountedChecks()
        self.steps = BidirectionalSteps(sampler, options.steps, self.checks)
        self._cloud_cache: tuple[CollisionWorld, np.ndarray] | None = None

    def _check_world(self, world: CollisionWorld) -> None:
        if world.robot.name != self.robot.name or world.robot.dim != self.robot.dim:
            made = "the model was trained" if self.sampler.uses_network else "the planner was made"
            raise ValueError(
                f"world: {made} for robot {self.robot.name!r}, the world holds {world.robot.name!r}"
            )

    def encode(self, cloud: np.ndarray) -> Any:
        """The sampler's latent for an obstacle cloud (N, wd) (cached while the same cloud comes again)."""
        return self.sampler.encode(cloud)

    def sample_next(self, cloud: np.ndarray, current: np.ndarray, goal: np.ndarray, n: int) -> np.ndarray:
        """``n`` next configurations (n, d) from ``current`` toward ``goal`` (d,) as a step samples them, for
        the cloud (N, wd), in the order the screen puts them; joint units, within the joint limits."""
        current, goal = np.asarray(current, dtype=float), np.asarray(goal, dtype=float)
        x, screen = self.sampler.propose(self.encode(cloud), current, goal, n, False)
        return x if screen is None else x[np.argsort(screen.tiers(0, n), kind="stable")]

    def obstacle_cloud(self, world: CollisionWorld) -> np.ndarray:
        """A cloud sampled from the world's obstacle geometry (kept while the planner plans in the same
        world)."""
        if self._cloud_cache is None or self._cloud_cache[0] is not world:
            cloud = sample_surface_points(world, self.options.num_points, seed=self.options.seed)
            self._cloud_cache = (world, cloud)
        return self._cloud_cache[1]

    def plan(
        self,
        problem: PlanningProblem | np.ndarray,
        goal: np.ndarray | None = None,
        *,
        time_limit: float | None = None,
        point_cloud: np.ndarray | None = None,
    ) -> PlanResult:
        """Plan a query: a PlanningProblem, or ``start, goal`` on the planner's world.

        The cloud is the problem's, else ``point_cloud``, else sampled from the world's obstacles. The planner
        stops at its first solution, so the time to it is the planning time.
        """
        budget = Budget(validate_time_limit(time_limit, self.options.time_limit))
        problem = as_problem(self.world, problem, goal, point_cloud)
        checked, by_drake = problem.world.configurations_checked, problem.world.drake_configurations
        result = self._plan(problem, budget)
        result.stats.configurations = problem.world.configurations_checked - checked
        result.stats.drake_configurations = problem.world.drake_configurations - by_drake
        if result:
            result.stats.time_to_first_solution = result.planning_time
        return result

    def _cloud(self, problem: PlanningProblem) -> np.ndarray:
        if problem.point_cloud is not None:
            cloud = problem.point_cloud
        elif self.sampler.uses_network:
            cloud = self.obstacle_cloud(problem.world)
        else:
            cloud = np.zeros((0, self.robot.workspace_dim))
        if self.sampler.uses_network and len(cloud) == 0:
            raise ValueError(
                "point_cloud: empty, but the straight line collides (the robot with itself, or obstacles the "
                "cloud misses); the encoder needs at least one obstacle point"
            )
        return cloud

    def _plan(self, problem: PlanningProblem, budget: Budget) -> PlanResult:
        self._check_world(problem.world)
        stats, world = PlanStats(), problem.world

        def result(status: PlanStatus, path: np.ndarray | None, raw: np.ndarray | None) -> PlanResult:
            return PlanResult(
                status, path, budget.elapsed(), self.name, raw_path=raw, stats=stats, world=world
            )

        failure = problem.endpoint_failure(self.name, stats, budget.elapsed())
        if failure is not None:
            return failure
        straight = self.checks.edges_free(world, problem.start[None], problem.goal[None], stats)[0]
        if straight:  # Algorithm 1's first check
            path = np.stack([problem.start, problem.goal])
            return result(PlanStatus.SOLVED, path, path)
        t = time.perf_counter()
        latent = self.sampler.encode(self._cloud(problem))
        if self.sampler.uses_network:
            stats.network_time += time.perf_counter() - t
            stats.network_calls += 1
            stats.encoder_time = stats.network_time
        ranked = self.sampler.can_rank and self.options.sampling.rank_candidates
        ranked = ranked and self.options.sampling.sigma_scale != 1.0
        # where the likeliest steps led nowhere, explore as sampled; fresh trees for each further sampled
        # pass, until a pass's simplified path is free
        while stats.passes < self.options.steps.sampled_passes + int(ranked) and (
            stats.passes == 0 or budget.left() > 0
        ):
            raw, stats.connected = self.steps.bidirectional(
                world, latent, problem.start, problem.goal, stats, budget, ranked=ranked and stats.passes == 0
            )
            stats.passes += 1
            path = self.checks.simplify(world, raw, stats, budget)
            if self.checks.feasible(world, path, stats):
                return result(PlanStatus.SOLVED, self.shortcut(world, path, stats, budget), raw)
        if not self.repair.repairs:
            return result(PlanStatus.INFEASIBLE_PATH, path, raw)
        if budget.left() <= 0:
            return result(PlanStatus.TIMEOUT, path, raw)
        t_replan = time.perf_counter()
        path = self.repair.replan(self.steps, world, latent, path, stats, budget)
        stats.replan_time += time.perf_counter() - t_replan
        if path is not None and self.checks.feasible(world, path, stats):
            return result(PlanStatus.SOLVED, self.shortcut(world, path, stats, budget), raw)
        return result(PlanStatus.TIMEOUT if budget.left() <= 0 else PlanStatus.FAILED, path, raw)

    def shortcut(
        self, world: CollisionWorld, path: np.ndarray, stats: PlanStats, budget: Budget
    ) -> np.ndarray:
        """A feasible ``path`` shortened by the repair's shortcutting where the budget allows."""
        before = stats.edge_checks
        shorter = self.repair.shortcut(world, path, stats, budget)
        if not np.array_equal(shorter, path) and not self.checks.feasible(world, shorter, stats):
            shorter = path
        stats.shortcut_edge_checks += stats.edge_checks - before
        return shorter


class CountedChecks:
    """The world's checks as the online planner makes them, each counted (and timed) in the query's stats."""

    def edges_free(
        self, world: CollisionWorld, starts: np.ndarray, ends: np.ndarray, stats: PlanStats
    ) -> np.ndarray:
        """The world's edge check of ``starts[i] -> ends[i]`` (E, d), counted in ``stats``."""
        t = time.perf_counter()
        out = world.edges_are_free(starts, ends)
        stats.collision_time += time.perf_counter() - t
        stats.edge_checks += len(starts)
        return out

    def feasible(self, world: CollisionWorld, path: np.ndarray, stats: PlanStats) -> bool:
        """IsFeasible: every waypoint and edge of ``path`` free, counted in ``stats``."""
        t = time.perf_counter()
        ok = is_feasible(world, path)
        stats.collision_time += time.perf_counter() - t
        stats.edge_checks += max(len(path) - 1, 1)
        return ok

    def simplify(
        self, world: CollisionWorld, path: np.ndarray, stats: PlanStats, budget: Budget
    ) -> np.ndarray:
        """PathSimplify within the query's budget (the waypoints it has not reached when the budget runs out
        stay)."""
        t = time.perf_counter()
        out = simplify(
            world,
            remove_duplicates(path),
            count_edges=lambda n: setattr(stats, "edge_checks", stats.edge_checks + n),
            out_of_time=lambda: budget.left() <= 0,
        )
        stats.collision_time += time.perf_counter() - t
        return out


class BidirectionalSteps:
    """Algorithms 1 and 2 over a sampler: the two trees' alternating steps, each keeping the first candidate
    whose edge is free."""

    def __init__(self, sampler: Sampler, options: StepOptions, checks: CountedChecks) -> None:
        self.sampler, self.options, self.checks = sampler, options, checks

    def bidirectional(
        self,
        world: CollisionWorld,
        latent: Any,
        start: np.ndarray,
        goal: np.ndarray,
        stats: PlanStats,
        budget: Budget,
        iterations: int | None = None,
        ranked: bool = False,
    ) -> tuple[np.ndarray, bool]:
        """Algorithm 1 for a start and goal whose straight segment collides: start…goal waypoints, and whether
        the two paths connected (if not, the waypoints are the two paths joined end to end)."""
        tau_a, tau_b = [start], [goal]
        forward = True  # tau_a grows from the start
        for _ in range(iterations or self.options.max_iterations):
            if budget.left() <= 0:
                break
            tau_a.append(self.steer(world, latent, tau_a[-1], tau_b[-1], stats, ranked))
            if self.checks.edges_free(world, tau_a[-1][None], tau_b[-1][None], stats)[0]:
                tau_a, tau_b = (tau_a, tau_b) if forward else (tau_b, tau_a)
                return np.stack(tau_a + tau_b[::-1]), True
            tau_a, tau_b = tau_b, tau_a
            forward = not forward
        tau_a, tau_b = (tau_a, tau_b) if forward else (tau_b, tau_a)
        return np.stack(tau_a + tau_b[::-1]), False

    def steer(
        self,
        world: CollisionWorld,
        latent: Any,
        current: np.ndarray,
        target: np.ndarray,
        stats: PlanStats,
        ranked: bool = False,
    ) -> np.ndarray:
        """One step of Algorithm 2: the first of up to N_col candidates whose edge from ``current`` is free;
        if all collide, the first candidate (Replan repairs that edge later). With a screen, the candidates
        predicted to connect are checked first, ``shortest_of`` per call; the rest ``check_batch`` per call,
        tier by tier."""
        steps = self.options
        stats.steps += 1
        t = time.perf_counter()
        candidates, screen = self.sampler.propose(latent, current, target, steps.max_samples, ranked)
        self._count_sampler_time(stats, t)
        n, k = len(candidates), steps.shortest_of
        if screen is None:
            tier = np.full(n, 2, dtype=np.uint8)
        else:
            tiers, pending = [], np.zeros(0, dtype=int)  # predicted to connect, not yet checked
            for lo in range(0, n, SCREEN_CHUNK):
                t = time.perf_counter()
                tiers.append(screen.tiers(lo, min(lo + SCREEN_CHUNK, n)))
                self._count_sampler_time(stats, t, call=False)
                pending = np.concatenate([pending, lo + np.flatnonzero(tiers[-1] == 0)])
                while len(pending) >= k or (len(pending) and lo + SCREEN_CHUNK >= n):
                    found = self._free_candidate(world, current, candidates[pending[:k]], target, stats)
                    if found is not None:
                        return found
                    pending = pending[k:]
            tier = np.concatenate(tiers)
        order = np.argsort(tier, kind="stable")
        rest = order[int((tier == 0).sum()) :]  # those predicted to connect were checked above
        for s in range(0, len(rest), steps.check_batch):
            chunk = candidates[rest[s : s + steps.check_batch]]
            found = self._free_candidate(world, current, chunk, target, stats)
            if found is not None:
                return found
        stats.blocked_steps += 1
        return candidates[order[0]]

    def _free_candidate(
        self,
        world: CollisionWorld,
        current: np.ndarray,
        chunk: np.ndarray,
        target: np.ndarray,
        stats: PlanStats,
    ) -> np.ndarray | None:
        """Edge-check ``chunk`` (S, d) from ``current`` in one call: of the free candidates the first, or with
        ``shortest_of`` > 1 the one with the shortest current -> candidate -> ``target``; None if all
        collide."""
        hits = np.flatnonzero(
            self.checks.edges_free(world, np.repeat(current[None], len(chunk), axis=0), chunk, stats)
        )
        if not hits.size:
            return None
        if self.options.shortest_of == 1:
            return chunk[hits[0]]
        via = np.linalg.norm(chunk[hits] - current, axis=1) + np.linalg.norm(target - chunk[hits], axis=1)
        return chunk[hits[np.argmin(via)]]

    def _count_sampler_time(self, stats: PlanStats, since: float, call: bool = True) -> None:
        if self.sampler.uses_network:
            stats.network_time += time.perf_counter() - since
            stats.network_calls += int(call)
        else:
            stats.sampler_time += time.perf_counter() - since
