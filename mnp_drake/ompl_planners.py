"""OMPL's planners behind the shared ``plan(problem, time_limit=...) -> PlanResult`` call, on Drake's checker.

Each edge goes to ``SceneGraphCollisionChecker.CheckEdgeCollisionFree`` in one call through a Python
``ompl.base.MotionValidator``; states go to ``CheckConfigCollisionFree``. OMPL holds the GIL while it solves,
so parallel planning must use processes, not threads.

Seeding: OMPL seeds every random generator it creates from one process-wide seed, which can be set only before
the first generator exists (``ompl.util.RNG.setSeed``). :func:`seed_ompl` sets it once per process; a
planner's ``seed`` option is used for it when it is the first. Runs in one process after the first are
therefore reproducible as a sequence, not one by one; run each query in its own process for exact repeats.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, replace
from typing import ClassVar

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from mnp_drake.collision import CollisionWorld, as_world
from mnp_drake.paths import is_feasible, path_length, remove_duplicates, simplify
from mnp_drake.planning import (
    Planner,
    PlanningProblem,
    PlanResult,
    PlanStats,
    PlanStatus,
    as_problem,
    validate_time_limit,
)
from mnp_drake.robot import RobotSpec

logger = logging.getLogger(__name__)

_OMPL_SEED: int | None = None


def seed_ompl(seed: int) -> int:
    """Set OMPL's process-wide seed if it is not set yet; returns the seed in force."""
    global _OMPL_SEED
    if _OMPL_SEED is None:
        ou.setLogLevel(ou.LogLevel.LOG_WARN)
        ou.RNG.setSeed(int(seed) % (2**31 - 1) or 1)
        _OMPL_SEED = int(seed)
    return _OMPL_SEED


@dataclass(frozen=True)
class ConvergenceStop:
    """Stop an optimizing planner once its path has stopped improving.

    At a time t (s) after the first ``min_time`` seconds, the run has converged when its cost now is less than
    ``rel_improvement`` better than its cost at t·(1 − ``window``): e.g. less than 0.5 % better over the last
    half of its elapsed time. A run whose first solution came later than t·(1 − window) has not converged.

    Attributes:
        rel_improvement: relative cost decrease (a fraction) below which the run counts as converged.
        window: the share of the elapsed time the improvement is measured over, in (0, 1].
        min_time: seconds a run plans at least.
    """

    rel_improvement: float = 0.005
    window: float = 0.5
    min_time: float = 0.01

    def __post_init__(self) -> None:
        if not 0 <= self.rel_improvement < 1:
            raise ValueError(f"rel_improvement: expected a fraction in [0, 1), got {self.rel_improvement}")
        if not 0 < self.window <= 1:
            raise ValueError(f"window: expected a fraction in (0, 1], got {self.window}")
        if self.min_time < 0:
            raise ValueError(f"min_time: expected seconds >= 0, got {self.min_time}")

    def converged(self, history: list[tuple[float, float]], now: float) -> bool:
        """Whether the cost history [(seconds, cost)], recorded up to ``now`` (s), has converged."""
        if now < self.min_time or not history:
            return False
        then = now * (1.0 - self.window)
        earlier = [cost for t, cost in history if t <= then]
        if not earlier:
            return False
        before, current = earlier[-1], history[-1][1]
        return before - current < self.rel_improvement * before


@dataclass(frozen=True)
class OmplOptions:
    """Options of an OMPL planner.

    Attributes:
        time_limit: default planning time in seconds (``plan(time_limit=...)`` overrides it).
        seed: OMPL's process-wide seed, used if no planner has seeded OMPL yet in this process.
        range: maximum extension of the tree in one step (configuration units); 0: the robot's
            ``planner_range`` (see :class:`~mnp_drake.robot.RobotSpec`), or OMPL's default where that is 0
            too.
        cost_threshold: stop an optimizing planner once its path is at most this long (configuration units);
            None runs to the time limit.
        simplify_time: seconds given to OMPL's PathSimplifier after solving (0 disables it); the result keeps
            the raw path in ``raw_path``. OMPL makes at least one whole simplification pass (``atLeastOnce``),
            which can take far longer: for a raw RRT-Connect path of the Panda among shelves, several seconds,
            most of the planner's ``planning_time`` (``stats.time_to_first_solution`` is the search alone).
        convergence: stop an optimizing planner when its cost has stopped improving (see
            :class:`ConvergenceStop`); the time limit stays the maximum. None runs to the time limit (or
            threshold).
        contract_first: before OMPL's PathSimplifier, contract the raw path with the paper's PathSimplify
            (:func:`mnp_drake.paths.simplify`), so that OMPL's whole pass works on fewer, farther-apart
            vertices. For RRT-Connect's paths among panda_mbm's shelves this halved the simplification's time
            and left the paths as short (10 queries: median 0.999x, p90 1.006x the plain pass's length).
    """

    time_limit: float = 1.0
    seed: int = 0
    range: float = 0.0
    cost_threshold: float | None = None
    simplify_time: float = 0.1
    convergence: ConvergenceStop | None = None
    contract_first: bool = False


class _DrakeMotionValidator(ob.MotionValidator):
    """One OMPL motion = one Drake edge check (both ends included)."""

    def __init__(self, si: ob.SpaceInformation, world: CollisionWorld, dim: int, counter: PlanStats) -> None:
        super().__init__(si)
        self._world, self._dim, self._counter = world, dim, counter

    def checkMotion(self, s1: ob.State, s2: ob.State) -> bool:  # noqa: N802 (OMPL's name)
        t = time.perf_counter()
        free = self._world.edge_is_free(state_to_array(s1, self._dim), state_to_array(s2, self._dim))
        self._counter.edge_checks += 1
        self._counter.collision_time += time.perf_counter() - t
        return bool(free)


def state_to_array(state: ob.State, dim: int) -> np.ndarray:
    return np.array([state[i] for i in range(dim)])


def _fill_state(state: ob.State, q: np.ndarray) -> None:
    for i, v in enumerate(q):
        state[i] = float(v)


def _path_geometric(si: ob.SpaceInformation, path: np.ndarray) -> og.PathGeometric:
    """An OMPL path through the waypoints ``path`` (n, d)."""
    out = og.PathGeometric(si)
    for q in path:
        state = si.allocState()  # Python owns it (si.freeState on it crashes); append copies it
        _fill_state(state, q)
        out.append(state)
    return out


def _space_information(
    world: CollisionWorld, stats: PlanStats
) -> tuple[ob.SpaceInformation, _DrakeMotionValidator]:
    """OMPL's view of ``world``: the joint-limit box, states and motions checked by Drake and counted in
    ``stats``. The motion validator is returned so that the caller keeps it alive while it uses the space
    information."""
    spec = world.robot
    d = spec.dim
    space = ob.RealVectorStateSpace(d)
    bounds = ob.RealVectorBounds(d)
    for i in range(d):
        bounds.setLow(i, spec.lower[i])
        bounds.setHigh(i, spec.upper[i])
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)

    def state_free(state: ob.State) -> bool:
        stats.config_checks += 1
        t = time.perf_counter()
        free = bool(world.is_free(state_to_array(state, d)))
        stats.collision_time += time.perf_counter() - t
        return free

    si.setStateValidityChecker(state_free)
    validator = _DrakeMotionValidator(si, world, d, stats)
    si.setMotionValidator(validator)
    si.setup()
    return si, validator


def shortcut(world: CollisionWorld, path: np.ndarray, steps: int, stats: PlanStats) -> np.ndarray:
    """``path`` (K, d) shortened by OMPL's ``PathSimplifier.partialShortcutPath``: up to ``steps`` attempts
    (each one Drake edge check, counted in ``stats``) to join two points on the path, vertices or not, by a
    free straight segment, stopping after ``steps`` failures in a row. The ends stay. OMPL takes the pieces it
    keeps of the old segments as free; the caller re-checks the result (see
    :meth:`mnp_drake.online.OnlinePlanner.shortcut`)."""
    if steps < 1 or len(path) < 3:
        return path
    d = world.robot.dim
    si, _validator = _space_information(world, stats)  # the validator lives as long as si is used
    geometric = _path_geometric(si, path)
    og.PathSimplifier(si).partialShortcutPath(geometric, steps, steps, 0.33, 0.005)
    out = np.array([state_to_array(geometric.getState(i), d) for i in range(geometric.getStateCount())])
    return remove_duplicates(np.vstack([path[0], out[1:-1], path[-1]]))


class OmplPlanner(Planner):
    """An OMPL geometric planner on a :class:`~mnp_drake.collision.CollisionWorld`.

    ``world`` may also be a caller's own Drake ``SceneGraphCollisionChecker``: the robot (joints and limits)
    is then read from its plant. Subclasses name the OMPL class (``ompl_class``) and whether it optimizes path
    length.
    """

    name: ClassVar[str]
    ompl_class: ClassVar[type]
    optimizing: ClassVar[bool] = False

    def __init__(
        self, options: OmplOptions = OmplOptions(), *, world: CollisionWorld | object | None = None
    ) -> None:
        self.options = options
        self.world = as_world(world)

    def with_options(self, **changes: object) -> OmplPlanner:
        """A planner of the same kind with some options changed."""
        return type(self)(replace(self.options, **changes), world=self.world)

    def extension_range(self, robot: RobotSpec) -> float:
        """The longest step its tree planners extend by for ``robot`` (configuration units):
        ``options.range``, else the robot's ``planner_range``; 0 where both are 0 (OMPL then takes its own
        default)."""
        return self.options.range or robot.planner_range

    def plan(
        self,
        problem: PlanningProblem | np.ndarray,
        goal: np.ndarray | None = None,
        *,
        time_limit: float | None = None,
        point_cloud: np.ndarray | None = None,
    ) -> PlanResult:
        """Plan ``problem`` (or ``start``, ``goal`` on the planner's world) for at most ``time_limit``
        seconds.

        OMPL's planners check collisions through the world (its sphere model, Drake where that cannot decide)
        and read no ``point_cloud``. ``options.cost_threshold``
        (configuration units) stops an optimizing planner once its path is at most that long (set it per query
        with ``with_options(cost_threshold=...)``). The result's ``stats`` holds the time to the first
        solution and to the threshold, and the edge and configuration checks.
        """
        t0 = time.perf_counter()
        problem = as_problem(self.world, problem, goal, point_cloud)
        limit = validate_time_limit(time_limit, self.options.time_limit)
        checked, by_drake = problem.world.configurations_checked, problem.world.drake_configurations
        stats = PlanStats()
        result = problem.endpoint_failure(self.name, stats, time.perf_counter() - t0)
        if result is None:
            result = self._solve(problem.world, problem.start[None], problem.goal[None], limit, t0, stats)
        result.stats.configurations = problem.world.configurations_checked - checked
        result.stats.drake_configurations = problem.world.drake_configurations - by_drake
        return result

    def connect(
        self, world: CollisionWorld, starts: np.ndarray, goals: np.ndarray, *, time_limit: float | None = None
    ) -> PlanResult:
        """Plan from any of ``starts`` (S, d) to any of ``goals`` (G, d), all collision-free configurations:
        the tree planners grow from every start (one tree with S roots) and toward every goal. The path begins
        at one of ``starts`` and ends at one of ``goals``, exactly."""
        t0 = time.perf_counter()
        d = world.robot.dim
        starts, goals = (np.asarray(a, dtype=float) for a in (starts, goals))
        for name, a in (("starts", starts), ("goals", goals)):
            if a.ndim != 2 or a.shape[1] != d or len(a) == 0 or not np.all(np.isfinite(a)):
                raise ValueError(f"{name}: expected a finite array (n, {d}) with n >= 1, got shape {a.shape}")
        checked, by_drake = world.configurations_checked, world.drake_configurations
        result = self._solve(
            world, starts, goals, validate_time_limit(time_limit, self.options.time_limit), t0, PlanStats()
        )
        result.stats.configurations = world.configurations_checked - checked
        result.stats.drake_configurations = world.drake_configurations - by_drake
        return result

    def _solve(
        self,
        world: CollisionWorld,
        starts: np.ndarray,
        goals: np.ndarray,
        limit: float,
        t0: float,
        stats: PlanStats,
    ) -> PlanResult:
        threshold = self.options.cost_threshold
        seed_ompl(self.options.seed)
        spec = world.robot
        d = spec.dim
        si, _validator = _space_information(world, stats)
        pdef = ob.ProblemDefinition(si)
        states = []
        for q in (*starts, *goals):
            states.append(si.allocState())
            _fill_state(states[-1], q)
        if (
            len(starts) == len(goals) == 1
        ):  # a single goal state: what the informed samplers (BIT*, Informed-RRT*) need
            pdef.setStartAndGoalStates(states[0], states[1])
        else:
            goal_states = ob.GoalStates(si)
            for state in states[len(starts) :]:
                goal_states.addState(state)
            for state in states[: len(starts)]:
                pdef.addStartState(state)
            pdef.setGoal(goal_states)
        objective = ob.PathLengthOptimizationObjective(si)
        if threshold is not None:
            objective.setCostThreshold(ob.Cost(float(threshold)))
        pdef.setOptimizationObjective(objective)
        planner = self.ompl_class(si)
        step = self.extension_range(spec)
        if step > 0 and hasattr(planner, "setRange"):
            planner.setRange(step)
        planner.setProblemDefinition(pdef)
        planner.setup()

        # Solve in growing slices: OMPL keeps its tree between calls, and the solution's cost after each slice
        # gives the time to the first solution and to the threshold (to within the slice: a quarter of the
        # elapsed time, 2 ms to 100 ms), and the cost history [(seconds, raw path length)] in
        # stats.cost_history. (The intermediate-solution callback is not usable from these bindings.)
        history: list[tuple[float, float]] = []
        stats.cost_history = history
        while True:
            remaining = limit - (time.perf_counter() - t0)
            if remaining <= 0:
                break
            slice_s = min(0.1, max(0.002, 0.25 * (time.perf_counter() - t0)))
            planner.solve(min(slice_s, remaining))
            if not pdef.hasExactSolution():
                continue
            now = time.perf_counter() - t0
            cost = pdef.getSolutionPath().length()
            history.append((now, cost))
            if stats.time_to_first_solution is None:
                stats.time_to_first_solution = now
            if not self.optimizing:
                break
            if threshold is not None and cost <= threshold:
                stats.time_to_threshold = now
                break
            if self.options.convergence is not None and self.options.convergence.converged(history, now):
                stats.converged_at = now
                break
        if not pdef.hasExactSolution():
            return PlanResult(
                PlanStatus.TIMEOUT, None, time.perf_counter() - t0, self.name, stats=stats, world=world
            )
        solution = pdef.getSolutionPath()
        raw = np.array([state_to_array(solution.getState(i), d) for i in range(solution.getStateCount())])
        path = raw
        if self.options.contract_first:
            path = simplify(
                world, raw, count_edges=lambda n: setattr(stats, "edge_checks", stats.edge_checks + n)
            )
        if self.options.simplify_time > 0:
            if self.options.contract_first:
                solution = _path_geometric(si, path)
            simplifier = og.PathSimplifier(si)
            simplifier.simplify(solution, self.options.simplify_time)
            simplified = np.array(
                [state_to_array(solution.getState(i), d) for i in range(solution.getStateCount())]
            )
            # OMPL's simplifier may return a path it could not repair ("may slightly touch on an invalid
            # region"); the path before it is free edge by edge
            stats.edge_checks += len(simplified) - 1
            if is_feasible(world, simplified):
                path = simplified
            else:
                logger.info("%s: OMPL's simplified path collides; the path before it is kept", self.name)
        # OMPL keeps the exact start and goal states; make them exact to the last bit anyway.
        start = starts[np.argmin(np.linalg.norm(starts - raw[0], axis=1))]
        goal = goals[np.argmin(np.linalg.norm(goals - raw[-1], axis=1))]
        path = remove_duplicates(np.vstack([start, path[1:-1], goal]))
        raw = np.vstack([start, raw[1:-1], goal])
        if hasattr(planner, "numIterations"):
            stats.iterations = int(planner.numIterations())
        stats.raw_length = path_length(raw)
        return PlanResult(
            PlanStatus.SOLVED,
            path,
            time.perf_counter() - t0,
            self.name,
            raw_path=raw,
            stats=stats,
            world=world,
        )


class BITStar(OmplPlanner):
    """Batch Informed Trees (Gammell et al.), OMPL's ``BITstar``."""

    name = "BIT*"
    ompl_class = og.BITstar
    optimizing = True


class InformedRRTStar(OmplPlanner):
    """Informed RRT* (Gammell et al.), OMPL's ``InformedRRTstar``."""

    name = "IRRT*"
    ompl_class = og.InformedRRTstar
    optimizing = True


class RRTStar(OmplPlanner):
    """RRT* (Karaman and Frazzoli), OMPL's ``RRTstar``."""

    name = "RRT*"
    ompl_class = og.RRTstar
    optimizing = True


class RRTConnect(OmplPlanner):
    """Bidirectional RRT (Kuffner and LaValle), OMPL's ``RRTConnect``."""

    name = "RRT-Connect"
    ompl_class = og.RRTConnect


class RRT(OmplPlanner):
    """RRT (LaValle), OMPL's ``RRT``: the paper's replanner."""

    name = "RRT"
    ompl_class = og.RRT


class BKPIECE(OmplPlanner):
    """Bidirectional KPIECE (Sucan and Kavraki), OMPL's ``BKPIECE1``: two trees grown from the least explored
    cells of a grid on a projection of the configuration space (OMPL's default projection of the joint space),
    which leaves the crowded regions a tree has already covered. Among MotionBenchMaker's shelves it finds the
    paths RRT-Connect misses within 5 s (docs/design.md)."""

    name = "BKPIECE"
    ompl_class = og.BKPIECE1


class LBKPIECE(OmplPlanner):
    """Lazy bidirectional KPIECE, OMPL's ``LBKPIECE1``: BKPIECE that checks a motion only once it lies on a
    path joining the trees (a colliding one is removed and the search goes on), so it spends Drake's edge
    checks on the candidate paths alone."""

    name = "LBKPIECE"
    ompl_class = og.LBKPIECE1
