"""The learned planners: MNP (the paper's Algorithms 1 to 3) and the MPNet baseline, in Drake.

Both share one online planner:

1. **Bidirectional planning** (Algorithm 1): path τa grows from the start and τb from the goal; in turn, the end
   of one is extended toward the end of the other by sampling next configurations from the network (up to
   N_col candidates, checked lazily in small batches, the first with a free edge kept), then the two ends are
   tried for a direct connection.
2. **PathSimplify** (lazy vertex contraction, :func:`mnp_drake.paths.simplify`).
3. **IsFeasible**, then **Replan** (Algorithm 3): each colliding segment is reconnected (MNP(RRT): by OMPL's
   RRT; MPNet(NR): by the network again; MPNet(HR): the network, then RRT) and the path simplified again.

The next-configuration sampler is what differs: MNP samples its Gaussian mixture (one network call gives all
N_col candidates); MPNet runs its MLP with dropout on, once per candidate, in one batched call.
"""

from __future__ import annotations

import enum
import hashlib
import logging
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import torch

from mnp_drake.checkpoint import Checkpoint
from mnp_drake.collision import CollisionWorld, as_world
from mnp_drake.models import (
    load_pretrained,
    pretrained_models,
    recommended_options,
    recommended_planner_options,
    shipped_model_name,
)
from mnp_drake.networks import MNPModel, mixture_log_likelihood, sample_mixture, temper_weights
from mnp_drake.ompl_planners import BKPIECE, LBKPIECE, RRT, OmplOptions, OmplPlanner, RRTConnect, shortcut
from mnp_drake.paths import is_feasible, remove_duplicates, segment_feasibility, simplify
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
from mnp_drake.robot import RobotSpec, get_robot

logger = logging.getLogger(__name__)


class Replanner(str, enum.Enum):
    """How infeasible segments are repaired after PathSimplify."""

    NONE = "none"
    """No repair: an infeasible path is reported as ``INFEASIBLE_PATH`` (MNP(Origin), MPNet without replanning)."""
    RRT = "rrt"
    """OMPL's RRT for each colliding segment (MNP(RRT); complete)."""
    RRT_CONNECT = "rrtconnect"
    """OMPL's RRT-Connect for each colliding segment (complete; faster than RRT in narrow passages)."""
    NEURAL = "neural"
    """The network's bidirectional planner again, between the segment's ends (MPNet(NR))."""
    HYBRID = "hybrid"
    """Neural replanning first, then RRT for what is left (MPNet(HR))."""
    BKPIECE = "bkpiece"
    """OMPL's bidirectional KPIECE for each colliding segment (complete)."""
    LBKPIECE = "lbkpiece"
    """OMPL's lazy bidirectional KPIECE for each colliding segment (complete; on MotionBenchMaker's hardest
    problems it finds in half a second on average the paths RRT-Connect misses in 5 s: the Panda's repair)."""

    @property
    def label(self) -> str:
        """The repair's name in a planner's label, as in MNP(RRT): Origin for none, NR and HR for the neural ones."""
        return {"none": "Origin", "rrtconnect": "RRTConnect", "neural": "NR", "hybrid": "HR"}.get(
            self.value, self.value.upper()
        )

    @property
    def ompl_planner(self) -> type[OmplPlanner]:
        """The OMPL planner that repairs colliding segments (RRT for the ones that repair with none or a network)."""
        return {
            Replanner.RRT_CONNECT: RRTConnect,
            Replanner.BKPIECE: BKPIECE,
            Replanner.LBKPIECE: LBKPIECE,
        }.get(self, RRT)


@dataclass(frozen=True)
class NeuralPlannerOptions:
    """Options of the online planner.

    Attributes:
        time_limit: default budget of a query (s).
        max_iterations: N_iter, bidirectional steps (each extends one side); the authors used 20.
        max_samples: N_col, candidates per step; the authors used 40.
        check_batch: candidates edge-checked per Drake call (the rest only if these all collide). A batch pays
            where the checker runs it on several threads or an edge costs microseconds; on one thread with the
            Panda's millisecond edges it checks candidates after the first free one for nothing, so the Panda's
            shipped models recommend 1 (``robots/models.yaml``: MotionBenchMaker's median query 17 % faster).
        replanner: how colliding segments are repaired.
        neural_replan_attempts: rounds of neural replanning (NEURAL and HYBRID).
        sigma_scale: MNP: multiplies every mixture component's sigma when sampling candidates (1 samples the
            learned mixture as it is; larger values explore more widely around its modes, which a model trained on
            little data needs: its sigmas come out too small). Shipped models carry a value tuned on seen
            environments (robots/models.yaml).
        weight_temperature: MNP: candidates pick their component with probability proportional to
            ``w_k ** (1 / weight_temperature)`` (the temperature of an MDN's weights, as sketch-rnn samples them):
            1 samples the learned weights, larger values give the minor modes more of the N_col candidates,
            ``math.inf`` gives every component the same share. The sigmas are left to ``sigma_scale``.
        rank_candidates: MNP with sigma_scale > 1: the first bidirectional pass tries each step's N_col candidates
            in order of the learned mixture's density (sigma_scale 1), most likely first, which gives shorter
            paths; if that pass gives no free path, a second pass tries them in sampled order (the paper's rule),
            which explores more widely. False: the paper's rule only, which needs fewer edge checks (the shipped
            models carry the order ``publish`` tuned, robots/models.yaml).
        sampled_passes: bidirectional passes in sampled order (each with fresh trees, of ``max_iterations`` steps)
            until one gives a free path after PathSimplify (trees that connect through a step whose candidates all
            collided do not count), while the budget lasts: after the ranked pass where the candidates are ranked,
            else from the start. The number of passes is ``stats.extra["passes"]``. 1 is the paper's single pass; a
            ranked sampling then gets two passes in all, a sampled one one, so a shipped model in sampled order may
            recommend more (``robots/models.yaml``: point2d, link2 and rigid2d 3, chosen on their seen splits, and
            panda_mbm 10, which lets MNP(Origin) spend its budget on the Panda, where a pass is often blocked).
        screen_candidates: MNP with a configuration-space head (a model trained with ``cspace_weight``): each
            step edge-checks first the candidates whose edge from the current end and whose straight connection to
            the other tree's end the head predicts collision-free, then those with only the edge predicted free,
            then the rest, each group in its own order (:func:`screen_tiers`), so the scene decides which
            candidates Drake checks first; those of the first group one per call, since each is likely free.
            Drake still checks every edge the planner keeps. False ignores the head (the paper's MNP).
        shortest_of: each step edge-checks the candidates the screen predicts connect (edge and connection free,
            the first group above) this many per Drake call, and wherever a call finds several candidates free it
            keeps the one with the shortest current -> candidate -> the other tree's end (joint units) instead of
            the first: where the mixture puts candidates on both sides of a block, the step takes the shorter way
            round that it sees, at the price of the checks after the first free one. 1 keeps the first free
            candidate (the paper's rule).
        clipped_last: each step tries the candidates it sampled outside the joint limits (clipped onto them) after
            those inside, each group in its own order. A wide sampling clips many candidates onto the limits,
            where they pile up free of obstacles and make long steps to the edge of the space; a clipped candidate
            is not a sample of the mixture. False: in sampled order (the first version).
        screen_edge_points: configurations evenly spaced along each segment at which the screen asks the head (on
            the edge its far end, the candidate, is one of them; on the connection the other tree's end is not); a
            segment is predicted free when all are. 0 asks only about the candidate configurations themselves (the
            first version of the screen). A shipped model's entry in ``robots/models.yaml`` may set it (rigid2d: 4).
        repair_roots: RRT and RRT-Connect repairs of a path with a single colliding segment grow their trees from up
            to this many free configurations of the path on each side of it (its waypoints and points one planner
            range apart along its free segments: :meth:`OmplPlanner.connect
            <mnp_drake.ompl_planners.OmplPlanner.connect>`), so a tree tip that ended somewhere awkward does not
            decide the repair; 1 grows them from the segment's two ends only (the paper's Replan). Paths with more
            colliding segments are repaired segment by segment. On MotionBenchMaker's hardest problems 32 solved no
            more than 1 (docs/results/motionbenchmaker_hard/summary.md).
        shortcut_steps: after a path is found (PathSimplify, and the repair where there was one), up to this many
            attempts of OMPL's shortcutting (:func:`~mnp_drake.ompl_planners.shortcut`: two points anywhere on
            the path joined by a free straight segment, one edge check each), the shortened path kept only if
            Drake re-checks it free. 0: the paper's PathSimplify alone (it only drops waypoints, so it leaves the
            corners a wide sampling makes). The small robots' shipped models recommend 50 (``robots/models.yaml``):
            paths 9-13 % shorter for 3-46 ms a query.
        num_points: cloud size sampled from the obstacles when the caller gives none (None: the robot's default).
        seed: seeds the network's sampling and the cloud.
        torch_threads: torch CPU threads while planning (one is fastest at these sizes).
    """

    time_limit: float = 1.0
    max_iterations: int = 20
    max_samples: int = 40
    check_batch: int = 4
    replanner: Replanner = Replanner.RRT
    neural_replan_attempts: int = 10
    sigma_scale: float = 1.0
    weight_temperature: float = 1.0
    rank_candidates: bool = True
    sampled_passes: int = 1
    screen_candidates: bool = True
    shortest_of: int = 1
    clipped_last: bool = False
    screen_edge_points: int = 8
    repair_roots: int = 1
    shortcut_steps: int = 0
    num_points: int | None = None
    seed: int = 0
    torch_threads: int = 1

    def __post_init__(self) -> None:
        object.__setattr__(self, "replanner", Replanner(self.replanner))
        for name in (
            "max_iterations",
            "max_samples",
            "check_batch",
            "torch_threads",
            "repair_roots",
            "sampled_passes",
            "shortest_of",
        ):
            if getattr(self, name) < 1:
                raise ValueError(f"{name}: expected a positive integer, got {getattr(self, name)}")
        for name in ("screen_edge_points", "shortcut_steps"):
            if getattr(self, name) < 0:
                raise ValueError(f"{name}: expected a non-negative integer, got {getattr(self, name)}")
        for name in ("sigma_scale", "weight_temperature"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name}: expected a positive number, got {getattr(self, name)}")


def pretrained_options(name: str | Path, **changes: object) -> NeuralPlannerOptions:
    """The options :meth:`MnpPlanner.from_pretrained` plans with for a shipped model or a published checkpoint
    (its tuned ``sigma_scale`` and ``weight_temperature``, and the planner options ``robots/models.yaml``
    recommends: :data:`~mnp_drake.models.PLANNER_FIELDS`), with ``changes`` (fields of :class:`NeuralPlannerOptions`, e.g. ``time_limit=5.0``) on top."""
    base = NeuralPlannerOptions(**recommended_planner_options(name))
    return replace(recommended_options(name, base), **changes)


class _Budget:
    def __init__(self, limit: float) -> None:
        self.t0, self.limit = time.perf_counter(), limit

    def elapsed(self) -> float:
        return time.perf_counter() - self.t0

    def left(self) -> float:
        return self.limit - self.elapsed()


class NeuralPlanner(Planner):
    """The shared online planner; subclasses provide the encoder and the next-configuration sampler.

    ``world`` is a :class:`~mnp_drake.collision.CollisionWorld` or a caller's Drake ``SceneGraphCollisionChecker``
    whose plant holds this robot (added with :meth:`RobotSpec.add_to_plant`) and the obstacles.
    """

    name = "Neural"

    def __init__(
        self,
        robot: RobotSpec,
        options: NeuralPlannerOptions = NeuralPlannerOptions(),
        *,
        world: CollisionWorld | object | None = None,
    ) -> None:
        self.robot = robot
        self.options = options
        self.world = as_world(world, robot)
        if self.world is not None:
            self._check_world(self.world)
        self._generator = torch.Generator().manual_seed(options.seed)
        self._rng = np.random.default_rng(options.seed)
        self._encoding_cache: tuple[str, torch.Tensor] | None = None
        self._cloud_cache: tuple[CollisionWorld, np.ndarray] | None = None
        self._repair_planner = options.replanner.ompl_planner(
            OmplOptions(seed=options.seed, simplify_time=0.0)
        )

    def _check_world(self, world: CollisionWorld) -> None:
        if world.robot.name != self.robot.name or world.robot.dim != self.robot.dim:
            made = "the model was trained" if self.uses_network else "the planner was made"
            raise ValueError(
                f"world: {made} for robot {self.robot.name!r}, the world holds {world.robot.name!r}"
            )

    # --- what subclasses provide -------------------------------------------------------------------------------
    def _encode(self, cloud: torch.Tensor) -> torch.Tensor:
        raise NotImplementedError

    def _sample(
        self, z: torch.Tensor, current: np.ndarray, goal: np.ndarray, n: int, ranked: bool = False
    ) -> tuple[np.ndarray, CandidateScreen | None]:
        """``n`` candidate next configurations (n, d) in joint units, clipped to the joint limits; ``ranked``:
        in the order a ranked step tries them (see :meth:`_ranks_candidates`), else as sampled. And the screen
        of those candidates (None without one), which the step asks a chunk at a time."""
        raise NotImplementedError

    can_rank = False
    """Whether :meth:`_sample` can order its candidates most likely first (``ranked``); a sampler that can is
    asked to wherever ``options.rank_candidates`` is set and ``options.sigma_scale`` widens it."""

    def _ranks_candidates(self) -> bool:
        """Whether the first bidirectional pass asks :meth:`_sample` for ranked candidates."""
        return self.can_rank and self.options.rank_candidates and self.options.sigma_scale != 1.0

    uses_network = True
    """Whether the sampler is a network that reads the obstacle cloud (when the caller gives no cloud, one is
    sampled from the obstacles); its calls are counted as network calls."""

    # --- the planner -------------------------------------------------------------------------------------------
    def with_options(self, **changes: object) -> NeuralPlanner:
        raise NotImplementedError

    def encode(self, cloud: np.ndarray) -> torch.Tensor:
        """The encoder's latent for ``cloud`` (N, wd); cached while the same cloud is passed again."""
        cloud = np.ascontiguousarray(cloud, dtype=np.float32)
        key = hashlib.sha1(cloud.tobytes()).hexdigest()
        if self._encoding_cache is None or self._encoding_cache[0] != key:
            with torch.inference_mode():
                self._encoding_cache = (key, self._encode(torch.from_numpy(cloud)[None]))
        return self._encoding_cache[1]

    def sample_next(self, cloud: np.ndarray, current: np.ndarray, goal: np.ndarray, n: int) -> np.ndarray:
        """``n`` next configurations (n, d) from ``current`` toward ``goal`` (d,), as the planner samples them
        (same sigma_scale or dropout), for the cloud (N, wd); joint units, within the joint limits."""
        with torch.inference_mode():
            x, screen = self._sample(
                self.encode(cloud), np.asarray(current, dtype=float), np.asarray(goal, dtype=float), n
            )
            return x if screen is None else x[np.argsort(screen.tiers(0, n), kind="stable")]

    def obstacle_cloud(self, world: CollisionWorld) -> np.ndarray:
        """A cloud sampled from the world's obstacle geometry (kept while the planner plans in the same world)."""
        if self._cloud_cache is None or self._cloud_cache[0] is not world:
            self._cloud_cache = (
                world,
                sample_surface_points(world, self.options.num_points, seed=self.options.seed),
            )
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

        The cloud is the problem's, else ``point_cloud``, else sampled from the world's obstacles. The result's
        stats hold network calls and time, edge and configuration checks (and the configurations Drake checked
        along the edges) and their time, replanned segments and time; the time to the first solution is the
        planning time (the planner stops at its first solution).
        """
        budget = _Budget(validate_time_limit(time_limit, self.options.time_limit))
        problem = as_problem(self.world, problem, goal, point_cloud)
        checked, by_drake = problem.world.configurations_checked, problem.world.drake_configurations
        result = self._plan(problem, budget)
        result.stats.configurations = problem.world.configurations_checked - checked
        result.stats.drake_configurations = problem.world.drake_configurations - by_drake
        if result:
            result.stats.time_to_first_solution = result.planning_time
        return result

    def _plan(self, problem: PlanningProblem, budget: _Budget) -> PlanResult:
        self._check_world(problem.world)
        stats = PlanStats(extra={"shortcut_edge_checks": 0})
        world = problem.world
        torch.set_num_threads(self.options.torch_threads)
        failure = problem.endpoint_failure(self.name, stats, budget.elapsed())
        if failure is not None:
            return failure
        if self._edges_free(world, problem.start[None], problem.goal[None], stats)[
            0
        ]:  # Algorithm 1's first check
            path = np.stack([problem.start, problem.goal])
            return PlanResult(
                PlanStatus.SOLVED, path, budget.elapsed(), self.name, raw_path=path, stats=stats
            )
        if problem.point_cloud is not None:
            cloud = problem.point_cloud
        elif self.uses_network:
            cloud = self.obstacle_cloud(world)
        else:
            cloud = np.zeros((0, self.robot.workspace_dim))
        if cloud.ndim != 2 or cloud.shape[1] != self.robot.workspace_dim:
            raise ValueError(
                f"point_cloud: expected shape (N, {self.robot.workspace_dim}) for {self.robot.name}, got {cloud.shape}"
            )
        if self.uses_network and len(cloud) == 0:
            raise ValueError(
                "point_cloud: empty, but the straight line collides (the robot with itself, or obstacles the "
                "cloud misses); the encoder needs at least one obstacle point"
            )
        t = time.perf_counter()
        z = self.encode(cloud)
        if self.uses_network:
            stats.network_time += time.perf_counter() - t
            stats.network_calls += 1
            stats.extra["encoder_time"] = stats.network_time

        ranked = self._ranks_candidates()
        # where the likeliest steps led nowhere, explore as sampled; fresh trees for each further sampled pass, until
        # a pass's simplified path is free (trees that connected through a step whose candidates all collided are not)
        passes = 0
        while passes < self.options.sampled_passes + int(ranked) and (passes == 0 or budget.left() > 0):
            raw, connected = self._bidirectional(
                world, z, problem.start, problem.goal, stats, budget, ranked=ranked and passes == 0
            )
            passes += 1
            path = self._simplify(world, raw, stats, budget)
            if self._feasible(world, path, stats):
                stats.extra.update(connected=True, passes=passes)
                return PlanResult(
                    PlanStatus.SOLVED,
                    self._shortcut(world, path, stats, budget),
                    budget.elapsed(),
                    self.name,
                    raw_path=raw,
                    stats=stats,
                )
        stats.extra.update(connected=connected, passes=passes)
        if self.options.replanner is Replanner.NONE:
            return PlanResult(
                PlanStatus.INFEASIBLE_PATH, path, budget.elapsed(), self.name, raw_path=raw, stats=stats
            )
        if budget.left() <= 0:
            return PlanResult(
                PlanStatus.TIMEOUT, path, budget.elapsed(), self.name, raw_path=raw, stats=stats
            )
        t_replan = time.perf_counter()
        path = self._replan(world, z, path, stats, budget)
        stats.replan_time += time.perf_counter() - t_replan
        if path is not None and self._feasible(world, path, stats):
            return PlanResult(
                PlanStatus.SOLVED,
                self._shortcut(world, path, stats, budget),
                budget.elapsed(),
                self.name,
                raw_path=raw,
                stats=stats,
            )
        status = PlanStatus.TIMEOUT if budget.left() <= 0 else PlanStatus.FAILED
        return PlanResult(status, path, budget.elapsed(), self.name, raw_path=raw, stats=stats)

    def _edges_free(
        self, world: CollisionWorld, starts: np.ndarray, ends: np.ndarray, stats: PlanStats
    ) -> np.ndarray:
        t = time.perf_counter()
        out = world.edges_are_free(starts, ends)
        stats.collision_time += time.perf_counter() - t
        stats.edge_checks += len(starts)
        return out

    def _feasible(self, world: CollisionWorld, path: np.ndarray, stats: PlanStats) -> bool:
        t = time.perf_counter()
        ok = is_feasible(world, path)
        stats.collision_time += time.perf_counter() - t
        stats.edge_checks += max(len(path) - 1, 1)
        return ok

    def _simplify(
        self, world: CollisionWorld, path: np.ndarray, stats: PlanStats, budget: _Budget
    ) -> np.ndarray:
        """PathSimplify within the query's budget (the waypoints it has not reached when the budget runs out stay)."""
        t = time.perf_counter()
        out = simplify(
            world,
            remove_duplicates(path),
            count_edges=lambda n: setattr(stats, "edge_checks", stats.edge_checks + n),
            out_of_time=lambda: budget.left() <= 0,
        )
        stats.collision_time += time.perf_counter() - t
        return out

    def _shortcut(
        self, world: CollisionWorld, path: np.ndarray, stats: PlanStats, budget: _Budget
    ) -> np.ndarray:
        """A feasible ``path`` shortened by ``options.shortcut_steps`` of OMPL's shortcutting where the budget
        allows and Drake re-checks the result free; else ``path``. The edge checks it spends, the re-check
        included, are ``stats.extra["shortcut_edge_checks"]``."""
        if self.options.shortcut_steps < 1 or budget.left() <= 0:
            return path
        before = stats.edge_checks
        shorter = shortcut(
            world, path, self.options.shortcut_steps, stats
        )  # its Drake checks count their own time
        if not np.array_equal(shorter, path) and not self._feasible(world, shorter, stats):
            shorter = path
        stats.extra["shortcut_edge_checks"] = stats.edge_checks - before
        return shorter

    def _steer(
        self,
        world: CollisionWorld,
        z: torch.Tensor,
        current: np.ndarray,
        target: np.ndarray,
        stats: PlanStats,
        ranked: bool = False,
    ) -> np.ndarray:
        """One step of Algorithm 2: the first of up to N_col sampled candidates whose edge from ``current`` is
        free; if all collide, the first candidate (Replan repairs that edge later). With a screen, the candidates
        it predicts free (edge and connection) are checked first, ``shortest_of`` per Drake call, in the order of
        :func:`screen_tiers`; the rest ``check_batch`` per call. Where a call finds several free, the step keeps the
        one with the shortest current -> candidate -> ``target`` (with ``shortest_of`` 1, the first). The screen
        is asked ``SCREEN_CHUNK`` candidates at a time, so a step whose first predicted-free candidates are free
        asks the head only about the chunks up to those. Counts the steps in ``stats.extra["steps"]`` and those
        whose candidates all collided in ``stats.extra["blocked_steps"]``."""
        stats.extra["steps"] = stats.extra.get("steps", 0) + 1
        t = time.perf_counter()
        with torch.inference_mode():
            candidates, screen = self._sample(z, current, target, self.options.max_samples, ranked)
        self._count_sampler_time(stats, t)
        n, k = len(candidates), self.options.shortest_of
        if (
            screen is None
        ):  # nothing is predicted free: every candidate goes in check_batch chunks, in sampled order
            tier = np.full(n, 2, dtype=np.uint8)
        else:
            tiers, pending = [], np.zeros(0, dtype=int)  # predicted to connect, not yet checked
            for lo in range(0, n, SCREEN_CHUNK):
                t = time.perf_counter()
                with torch.inference_mode():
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
        for s in range(0, len(rest), self.options.check_batch):
            found = self._free_candidate(
                world, current, candidates[rest[s : s + self.options.check_batch]], target, stats
            )
            if found is not None:
                return found
        stats.extra["blocked_steps"] = stats.extra.get("blocked_steps", 0) + 1
        return candidates[order[0]]

    def _free_candidate(
        self,
        world: CollisionWorld,
        current: np.ndarray,
        chunk: np.ndarray,
        target: np.ndarray,
        stats: PlanStats,
    ) -> np.ndarray | None:
        """Edge-check ``chunk`` (S, d) from ``current`` in one Drake call: of the free candidates the first, or with
        ``shortest_of`` > 1 the one with the shortest current -> candidate -> ``target``; None if all collide."""
        hits = np.flatnonzero(
            self._edges_free(world, np.repeat(current[None], len(chunk), axis=0), chunk, stats)
        )
        if not hits.size:
            return None
        if self.options.shortest_of == 1:
            return chunk[hits[0]]
        return chunk[hits[np.argmin(_via_length(current, chunk[hits], target))]]

    def _count_sampler_time(self, stats: PlanStats, since: float, call: bool = True) -> None:
        """Add the time since ``since`` to the network's (a network call, where ``call``) or, for a network-free
        sampler, to ``stats.extra["sampler_time"]``."""
        if self.uses_network:
            stats.network_time += time.perf_counter() - since
            stats.network_calls += int(call)
        else:
            stats.extra["sampler_time"] = stats.extra.get("sampler_time", 0.0) + time.perf_counter() - since

    def _bidirectional(
        self,
        world: CollisionWorld,
        z: torch.Tensor,
        start: np.ndarray,
        goal: np.ndarray,
        stats: PlanStats,
        budget: _Budget,
        iterations: int | None = None,
        ranked: bool = False,
    ) -> tuple[np.ndarray, bool]:
        """Algorithm 1 for a start and goal whose straight segment collides (every caller has checked it: ``plan``
        before encoding, Replan by IsFeasible): start…goal waypoints, and whether the two paths connected (if
        not, the waypoints are the two paths joined end to end, and Replan repairs the link)."""
        tau_a, tau_b = [start], [goal]
        forward = True  # tau_a grows from the start
        for _ in range(iterations or self.options.max_iterations):
            if budget.left() <= 0:
                break
            new = self._steer(world, z, tau_a[-1], tau_b[-1], stats, ranked)
            tau_a.append(new)
            if self._edges_free(world, tau_a[-1][None], tau_b[-1][None], stats)[0]:
                tau_a, tau_b = (tau_a, tau_b) if forward else (tau_b, tau_a)
                return np.stack(tau_a + tau_b[::-1]), True
            tau_a, tau_b = tau_b, tau_a
            forward = not forward
        tau_a, tau_b = (tau_a, tau_b) if forward else (tau_b, tau_a)
        return np.stack(tau_a + tau_b[::-1]), False

    def _replan(
        self, world: CollisionWorld, z: torch.Tensor, path: np.ndarray, stats: PlanStats, budget: _Budget
    ) -> np.ndarray | None:
        """Algorithm 3: drop colliding waypoints, reconnect every colliding segment, simplify again."""
        free = world.are_free(path)
        stats.config_checks += len(path)
        free[0] = free[-1] = True
        path = path[free]
        mode = self.options.replanner
        if mode in (Replanner.NEURAL, Replanner.HYBRID):
            for _ in range(self.options.neural_replan_attempts):
                if budget.left() <= 0:
                    break
                ok = segment_feasibility(world, path)
                if ok.all():
                    return path
                pieces = [path[:1]]
                for i in range(len(path) - 1):
                    if ok[i]:
                        pieces.append(path[i + 1 : i + 2])
                        continue
                    stats.replanned_segments += 1
                    sub, _ = self._bidirectional(world, z, path[i], path[i + 1], stats, budget)
                    keep = world.are_free(sub)
                    stats.config_checks += len(sub)
                    keep[0] = keep[-1] = True
                    pieces.append(sub[keep][1:])
                path = self._simplify(world, np.concatenate(pieces), stats, budget)
            if mode is Replanner.NEURAL:
                return path
        ok = segment_feasibility(world, path)
        if self.options.repair_roots > 1 and np.count_nonzero(~ok) == 1:
            return self._repair_gap(world, path, int(np.flatnonzero(~ok)[0]), stats, budget)
        pieces = [path[:1]]
        for i in range(len(path) - 1):
            if ok[i]:
                pieces.append(path[i + 1 : i + 2])
                continue
            if budget.left() <= 0:
                return None
            stats.replanned_segments += 1
            result = self._repair_planner.plan(
                PlanningProblem(world, path[i], path[i + 1]), time_limit=max(budget.left(), 1e-3)
            )
            stats.edge_checks += result.stats.edge_checks
            stats.config_checks += result.stats.config_checks
            if not result:
                return None
            pieces.append(result.path[1:])
        return self._simplify(world, np.concatenate(pieces), stats, budget)

    def _repair_gap(
        self, world: CollisionWorld, path: np.ndarray, i: int, stats: PlanStats, budget: _Budget
    ) -> np.ndarray | None:
        """Repair the one colliding segment ``i`` of ``path`` (waypoints free) by the repair planner grown from the
        free path on both sides of it (``options.repair_roots``)."""
        if budget.left() <= 0:
            return None
        stats.replanned_segments += 1
        # OMPL's own default range, where neither sets one: a fifth of the joint-limit box's diagonal
        spacing = self._repair_planner.extension_range(self.robot) or 0.2 * float(
            np.linalg.norm(self.robot.upper_array - self.robot.lower_array)
        )
        starts, before = roots_along(path[: i + 1], spacing, self.options.repair_roots)
        goals, after = roots_along(path[i + 1 :][::-1], spacing, self.options.repair_roots)
        result = self._repair_planner.connect(world, starts, goals, time_limit=max(budget.left(), 1e-3))
        stats.edge_checks += result.stats.edge_checks
        stats.config_checks += result.stats.config_checks
        if not result:
            return None
        j = int(np.flatnonzero((starts == result.path[0]).all(axis=1))[0])
        k = int(np.flatnonzero((goals == result.path[-1]).all(axis=1))[0])
        tail = path[i + 1 :][::-1][: after[k] + 1][::-1]
        joined = np.concatenate([path[: before[j] + 1], result.path, tail])
        return self._simplify(world, remove_duplicates(joined), stats, budget)


def roots_along(run: np.ndarray, spacing: float, limit: int) -> tuple[np.ndarray, np.ndarray]:
    """Configurations along the polyline ``run`` (W, d), from its first waypoint to its last: each segment's
    start and points at most ``spacing`` apart on it, and the last waypoint; at most ``limit`` of them (evenly
    thinned, the last waypoint always kept). Returns the configurations (R, d) and, for each, the index of the
    waypoint it follows (so ``run[: m + 1]`` then the configuration is the polyline up to it)."""
    points, follows = [], []
    for m in range(len(run) - 1):
        n = max(1, int(np.ceil(np.linalg.norm(run[m + 1] - run[m]) / spacing)))
        for t in np.arange(n) / n:
            points.append(run[m] + t * (run[m + 1] - run[m]))
            follows.append(m)
    points.append(run[-1])
    follows.append(len(run) - 1)
    keep = np.unique(np.round(np.linspace(len(points) - 1, 0, min(limit, len(points)))).astype(int))
    return np.stack(points)[keep], np.asarray(follows)[keep]


def _inside_first(x: np.ndarray) -> np.ndarray:
    """The order (S,) that puts candidates (S, d) in normalized units inside the joint limits ([-1, 1]) before
    those outside, each group in its given order."""
    return np.argsort((np.abs(x) > 1.0).any(axis=1), kind="stable")


def _via_length(current: np.ndarray, candidates: np.ndarray, target: np.ndarray) -> np.ndarray:
    """The lengths (S,) of current -> each candidate (S, d) -> target (joint units)."""
    return np.linalg.norm(candidates - current, axis=1) + np.linalg.norm(target - candidates, axis=1)


def _normalized(robot: RobotSpec, q: np.ndarray) -> torch.Tensor:
    """A configuration (d,) in joint units as a float32 tensor (d,) in normalized units."""
    return torch.from_numpy(robot.normalize(np.asarray(q, dtype=float)).astype(np.float32))


def _in_joints(robot: RobotSpec, x: np.ndarray) -> np.ndarray:
    """Network outputs (..., d) in normalized units as configurations in joint units, within the joint limits."""
    return np.clip(robot.denormalize(np.clip(x, -1.0, 1.0)), robot.lower_array, robot.upper_array)


SCREEN_CHUNK = 4
"""Candidates a step's screen asks the configuration-space head about in one call (:meth:`NeuralPlanner._steer`):
the order of the candidates does not depend on it, only how much of the head's work a step whose first
predicted-free candidate is free skips."""


def screen_tiers(
    model: MNPModel,
    z: torch.Tensor,
    current: torch.Tensor,
    candidates: torch.Tensor,
    target: torch.Tensor,
    edge_points: int,
) -> np.ndarray:
    """The screen's verdict (S,) on a step's candidates (S, d), going from ``current`` toward ``target`` (d,) (all
    normalized), by the model's configuration-space head for the latent z (1, Z): 0 where it predicts free the
    edge from ``current`` and the straight connection to ``target`` (logit <= 0 at ``edge_points`` evenly spaced
    configurations of the edge, the candidate among them, and at the ``edge_points - 1`` between the candidate
    and ``target``), 1 where it predicts only the edge free, 2 for the rest. A step checks its candidates tier by
    tier, each tier in its given order. ``edge_points`` 0: 0 for the candidates predicted free, 2 for the rest."""
    if edge_points == 0:
        blocked = model.cspace(z, candidates[None])[0] > 0
        return blocked.numpy().astype(np.uint8) * 2
    s = torch.arange(1, edge_points + 1, dtype=candidates.dtype) / edge_points
    edges = current + s[None, :, None] * (candidates - current)[:, None, :]  # (S, P, d), from current
    links = (
        candidates[:, None, :] + s[None, :-1, None] * (target - candidates)[:, None, :]
    )  # to target, its end left out
    points = torch.cat([edges, links], dim=1)
    blocked = model.cspace(z, points.reshape(1, -1, points.shape[-1]))[0].reshape(points.shape[:2]) > 0
    edge_blocked = blocked[:, :edge_points].any(dim=1)
    tier = edge_blocked.to(torch.uint8) * 2 + (~edge_blocked & blocked[:, edge_points:].any(dim=1)).to(
        torch.uint8
    )
    return tier.numpy()


@dataclass(frozen=True)
class CandidateScreen:
    """A step's candidates (S, d) and what the screen needs to judge them (:func:`screen_tiers`), asked a slice
    at a time: ``tiers(lo, hi)`` is the verdict on candidates lo..hi-1 (hi - lo,)."""

    model: MNPModel
    z: torch.Tensor
    current: torch.Tensor
    candidates: torch.Tensor
    target: torch.Tensor
    edge_points: int

    def tiers(self, lo: int, hi: int) -> np.ndarray:
        return screen_tiers(
            self.model, self.z, self.current, self.candidates[lo:hi], self.target, self.edge_points
        )


class _CheckpointPlanner(NeuralPlanner):
    """An online planner whose sampler is a trained network (``kind`` names the checkpoint kind it needs)."""

    kind = ""

    def __init__(
        self,
        checkpoint: Checkpoint,
        options: NeuralPlannerOptions = NeuralPlannerOptions(),
        *,
        world: CollisionWorld | object | None = None,
    ) -> None:
        if checkpoint.kind != self.kind:
            raise ValueError(
                f"checkpoint: {type(self).__name__} needs an {self.kind} checkpoint, got {checkpoint.kind}"
            )
        self.checkpoint = checkpoint
        self.model = checkpoint.model.eval()
        super().__init__(get_robot(checkpoint.robot), options, world=world)

    def with_options(self, **changes: object) -> _CheckpointPlanner:
        return type(self)(self.checkpoint, replace(self.options, **changes), world=self.world)


class MnpPlanner(_CheckpointPlanner):
    """The Multimodal Neural Planner: a PointNet encoder and a mixture density network.

    ``MnpPlanner.from_pretrained("panda", checker).plan(q_start, q_goal)`` plans among the obstacles of a
    caller's own Drake diagram; ``replanner=Replanner.NONE`` gives MNP(Origin), the default ``RRT`` MNP(RRT).
    """

    name = "MNP(RRT)"
    kind = "mnp"
    can_rank = True

    def __init__(
        self,
        checkpoint: Checkpoint,
        options: NeuralPlannerOptions = NeuralPlannerOptions(),
        *,
        world: CollisionWorld | object | None = None,
    ) -> None:
        super().__init__(checkpoint, options, world=world)
        self.name = f"MNP({options.replanner.label})"

    def _encode(self, cloud: torch.Tensor) -> torch.Tensor:
        return self.model.enet(cloud)

    def _pnet(
        self, z: torch.Tensor, current: np.ndarray, goal: np.ndarray
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """The mixture for the next configuration (normalized units): log weights (1, K), means (1, K, d),
        sigmas (1, K)."""
        return self.model.pnet(z, _normalized(self.robot, current)[None], _normalized(self.robot, goal)[None])

    def _sample(
        self, z: torch.Tensor, current: np.ndarray, goal: np.ndarray, n: int, ranked: bool = False
    ) -> tuple[np.ndarray, CandidateScreen | None]:
        log_w, means, sigmas = self._pnet(z, current, goal)
        x = sample_mixture(
            temper_weights(log_w, self.options.weight_temperature),
            means,
            sigmas * self.options.sigma_scale,
            n,
            generator=self._generator,
        )[0]
        if ranked:  # most likely first under the learned (unwidened) mixture
            x_in = x.clamp(-1.0, 1.0)
            ll = mixture_log_likelihood(
                log_w.expand(n, -1), means.expand(n, -1, -1), sigmas.expand(n, -1), x_in
            )
            x = x[torch.argsort(ll, descending=True)]
        if self.options.clipped_last:
            x = x[torch.from_numpy(_inside_first(x.numpy()))]
        x = x.clamp(-1.0, 1.0)
        screen = None
        if self.screens_candidates:
            screen = CandidateScreen(
                self.model,
                z,
                _normalized(self.robot, current),
                x,
                _normalized(self.robot, goal),
                self.options.screen_edge_points,
            )
        return _in_joints(self.robot, x.numpy()), screen

    @property
    def screens_candidates(self) -> bool:
        """Whether each step checks the candidates its configuration-space head predicts free first."""
        return self.options.screen_candidates and self.model.cspace is not None

    def mixture(
        self, cloud: np.ndarray, current: np.ndarray, goal: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The predicted mixture for the next configuration, in normalized units: weights (K,), means (K, d),
        sigmas (K,)."""
        with torch.inference_mode():
            log_w, means, sigmas = self._pnet(self.encode(cloud), current, goal)
        return log_w.exp()[0].numpy(), means[0].numpy(), sigmas[0].numpy()

    @classmethod
    def from_pretrained(
        cls, name: str | Path, checker: object | None = None, options: NeuralPlannerOptions | None = None
    ) -> MnpPlanner:
        """A shipped model (a robot name such as ``panda`` or ``point2d``, or a model name such as
        ``panda_mbm``; see ``robots/models.yaml``) or a checkpoint path, planning on ``checker``: a
        :class:`~mnp_drake.collision.CollisionWorld` or a Drake ``SceneGraphCollisionChecker`` whose plant holds
        our robot model. Without ``options``, a shipped model's recommended sampling (``sigma_scale``,
        ``weight_temperature``) and planner options (:data:`~mnp_drake.models.PLANNER_FIELDS`: the repair and
        the rest, where ``robots/models.yaml`` names them) are used."""
        return cls(load_pretrained(name, cls.kind), options or pretrained_options(name), world=checker)


class MPNetPlanner(_CheckpointPlanner):
    """MPNet (Qureshi et al.), re-implemented: the same online planner with MPNet's deterministic network made
    stochastic by dropout at planning time. ``replanner=Replanner.NEURAL`` is MPNet(NR), ``HYBRID`` MPNet(HR)."""

    name = "MPNet(HR)"
    kind = "mpnet"

    def __init__(
        self,
        checkpoint: Checkpoint,
        options: NeuralPlannerOptions = NeuralPlannerOptions(replanner=Replanner.HYBRID),
        *,
        world: CollisionWorld | object | None = None,
    ) -> None:
        super().__init__(checkpoint, options, world=world)
        self.name = "MPNet" if options.replanner is Replanner.NONE else f"MPNet({options.replanner.label})"

    def _resampled(self, cloud: torch.Tensor) -> torch.Tensor:
        n = self.model.config.num_points
        if cloud.shape[1] == n:
            return cloud
        idx = self._rng.choice(cloud.shape[1], size=n, replace=cloud.shape[1] < n)
        return cloud[:, torch.from_numpy(np.sort(idx))]

    def _encode(self, cloud: torch.Tensor) -> torch.Tensor:
        return self.model.encode(self._resampled(cloud))

    def _sample(
        self, z: torch.Tensor, current: np.ndarray, goal: np.ndarray, n: int, ranked: bool = False
    ) -> tuple[np.ndarray, CandidateScreen | None]:
        cur, gl = _normalized(self.robot, current).expand(n, -1), _normalized(self.robot, goal).expand(n, -1)
        self.model.pnet.train()  # dropout on: MPNet's stochastic sampling
        torch.manual_seed(int(self._rng.integers(2**31)))
        x = self.model.pnet(torch.cat([z.expand(n, -1), cur, gl], dim=1)).numpy()
        self.model.pnet.eval()
        return _in_joints(self.robot, x), None

    def prediction(self, cloud: np.ndarray, current: np.ndarray, goal: np.ndarray) -> np.ndarray:
        """The network's deterministic next configuration (dropout off: the mean its MSE training learns) from
        ``current`` toward ``goal`` (d,) for the cloud (N, wd); joint units, within the joint limits."""
        cur, gl = _normalized(self.robot, current)[None], _normalized(self.robot, goal)[None]
        with torch.inference_mode():
            self.model.pnet.eval()
            x = self.model.pnet(torch.cat([self.encode(cloud), cur, gl], dim=1))[0].numpy()
        return _in_joints(self.robot, x)

    @classmethod
    def from_pretrained(
        cls, name: str | Path, checker: object | None = None, options: NeuralPlannerOptions | None = None
    ) -> MPNetPlanner:
        """As :meth:`MnpPlanner.from_pretrained`, for the shipped MPNet models (default: MPNet(HR))."""
        return cls(
            load_pretrained(name, cls.kind),
            options or NeuralPlannerOptions(replanner=Replanner.HYBRID),
            world=checker,
        )


@dataclass(frozen=True)
class UninformedSampler:
    """The network-free ablation's next-configuration sampler: an isotropic Gaussian centred one fixed step from
    the current configuration toward the target (the other tree's end; the target itself when it is nearer).

    Fitted by :meth:`fit` to the same expert tuples a model is trained on, it is the best scene-blind,
    one-component sampler of that data: what the network must beat.

    Attributes:
        step: step length, in normalized configuration units (each joint's limits mapped to [-1, 1]).
        sigma: standard deviation per coordinate at ``sigma_scale`` 1, in normalized units.
    """

    step: float
    sigma: float

    def __post_init__(self) -> None:
        for name in ("step", "sigma"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"{name}: expected a positive number (normalized units), got {v!r}")

    @staticmethod
    def centres(current: np.ndarray, target: np.ndarray, step: float) -> np.ndarray:
        """Points ``step`` from ``current`` toward ``target`` (or ``target`` when nearer); (B, d) each."""
        delta = target - current
        dist = np.linalg.norm(delta, axis=-1, keepdims=True)
        return current + delta * np.minimum(1.0, step / np.maximum(dist, 1e-12))

    @classmethod
    def fit(cls, current: np.ndarray, goal: np.ndarray, target: np.ndarray) -> UninformedSampler:
        """Maximum-likelihood spread for training tuples (T, d) each, normalized: c_t, c_goal, c_{t+1}. The step
        is the median expert step length."""
        current, goal, target = (np.asarray(a, dtype=float) for a in (current, goal, target))
        if (
            current.ndim != 2
            or len(current) == 0
            or current.shape != goal.shape
            or current.shape != target.shape
        ):
            raise ValueError(
                f"current, goal, target: expected three (T, d) arrays with T >= 1, got {current.shape}, {goal.shape}, {target.shape}"
            )
        step = float(np.median(np.linalg.norm(target - current, axis=1)))
        residual = target - cls.centres(current, goal, step)
        sigma = float(np.sqrt(np.mean(np.sum(residual**2, axis=1)) / current.shape[1]))
        return cls(step=max(step, 1e-6), sigma=max(sigma, 1e-6))


class UninformedPlanner(NeuralPlanner):
    """The ablation: the same online planner (bidirectional steps, PathSimplify, replanning) with a sampler that
    ignores the scene and has no network (:class:`UninformedSampler`). A learned planner that does not beat it
    has learned nothing from the scene.

    With ``screen`` (an MNP model with a configuration-space head) its candidates are screened as
    :class:`MnpPlanner` screens its own: the Gaussian with the learned collision head and without the mixture,
    which tells what the mixture adds to the head. It is then no longer network-free, and its name says so."""

    name = "Uninformed(RRT)"
    can_rank = True

    def __init__(
        self,
        robot: RobotSpec,
        sampler: UninformedSampler,
        options: NeuralPlannerOptions = NeuralPlannerOptions(),
        *,
        world: CollisionWorld | object | None = None,
        screen: MNPModel | None = None,
    ) -> None:
        super().__init__(robot, options, world=world)
        if screen is not None and (screen.cspace is None or screen.config.dim != robot.dim):
            raise ValueError(
                f"screen: expected an MNP model of a {robot.dim}-joint robot with a configuration-space head (trained with cspace_weight)"
            )
        self.sampler = sampler
        self.screen = screen.eval() if screen is not None else None
        self.uses_network = screen is not None
        self.name = f"Uninformed({options.replanner.label})" + (", screened" if screen is not None else "")

    def with_options(self, **changes: object) -> UninformedPlanner:
        return type(self)(
            self.robot, self.sampler, replace(self.options, **changes), world=self.world, screen=self.screen
        )

    uses_network = False

    def _encode(self, cloud: torch.Tensor) -> torch.Tensor:
        return self.screen.enet(cloud) if self.screen is not None else torch.zeros(1, 0)

    def _sample(
        self, z: torch.Tensor, current: np.ndarray, goal: np.ndarray, n: int, ranked: bool = False
    ) -> tuple[np.ndarray, CandidateScreen | None]:
        d = self.robot.dim
        centre = self.sampler.centres(
            self.robot.normalize(current)[None], self.robot.normalize(goal)[None], self.sampler.step
        )
        noise = torch.randn(n, d, generator=self._generator, dtype=torch.float64).numpy()
        if ranked:  # most likely first under the calibrated spread: nearest the centre
            noise = noise[np.argsort(np.linalg.norm(noise, axis=1))]
        x = centre + self.sampler.sigma * self.options.sigma_scale * noise
        if self.options.clipped_last:
            x = x[_inside_first(x)]
        x = np.clip(x, -1.0, 1.0)
        screen = None
        if self.screen is not None:
            screen = CandidateScreen(
                self.screen,
                z,
                _normalized(self.robot, current),
                torch.from_numpy(x.astype(np.float32)),
                _normalized(self.robot, goal),
                self.options.screen_edge_points,
            )
        return np.clip(self.robot.denormalize(x), self.robot.lower_array, self.robot.upper_array), screen

    @classmethod
    def from_pretrained(
        cls, name: str | Path, checker: object | None = None, options: NeuralPlannerOptions | None = None
    ) -> UninformedPlanner:
        """The ablation of a shipped model (name as for :meth:`MnpPlanner.from_pretrained`) or of a checkpoint
        path: its sampler fitted to the model's training data, and (shipped models) its tuned ``sigma_scale``."""
        model = shipped_model_name(name)
        if model is not None:
            entry = pretrained_models()[model]
            if "uninformed" not in entry:
                raise ValueError(
                    f"name: the shipped model {model!r} has no uninformed calibration in robots/models.yaml"
                )
            calib = entry["uninformed"]
            robot = get_robot(entry["robot"])
            base = options or NeuralPlannerOptions(
                sigma_scale=float(calib.get("sigma_scale", 1.0)), **recommended_planner_options(model)
            )
        else:
            ckpt = load_pretrained(name, "mnp")
            if "uninformed" not in ckpt.data:
                raise ValueError(
                    f"name: checkpoint {name} records no uninformed calibration (train it with this version)"
                )
            calib, robot, base = (
                ckpt.data["uninformed"],
                get_robot(ckpt.robot),
                options or NeuralPlannerOptions(),
            )
        sampler = UninformedSampler(step=float(calib["step"]), sigma=float(calib["sigma"]))
        return cls(robot, sampler, base, world=checker)
