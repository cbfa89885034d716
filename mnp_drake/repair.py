"""Replan (the paper's Algorithm 3) and the shortcutting: what the online planner does with a path after
PathSimplify.

Each colliding segment is reconnected, by an OMPL planner (MNP(RRT) and its relatives; complete), by the
sampler's own bidirectional planning (MPNet(NR)) or by both in turn (MPNet(HR)), and the path simplified
again.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from mnp_drake.collision import CollisionWorld
from mnp_drake.ompl_planners import BKPIECE, LBKPIECE, RRT, OmplOptions, OmplPlanner, RRTConnect, shortcut
from mnp_drake.options import RepairOptions, Replanner
from mnp_drake.paths import remove_duplicates, segment_feasibility
from mnp_drake.planning import PlanningProblem, PlanStats

if TYPE_CHECKING:
    from mnp_drake.online import BidirectionalSteps, Budget

REPAIR_PLANNERS: dict[Replanner, type[OmplPlanner]] = {
    Replanner.RRT_CONNECT: RRTConnect,
    Replanner.BKPIECE: BKPIECE,
    Replanner.LBKPIECE: LBKPIECE,
}
"""The OMPL planner of each repair; RRT for the others (``HYBRID``'s second half)."""


class Repair:
    """The repair and shortcutting of :class:`~mnp_drake.options.RepairOptions`, seeded by ``seed``."""

    def __init__(self, options: RepairOptions, seed: int) -> None:
        self.options = options
        self.planner = REPAIR_PLANNERS.get(options.replanner, RRT)(OmplOptions(seed=seed, simplify_time=0.0))

    @property
    def repairs(self) -> bool:
        """Whether a colliding path is repaired at all (False for ``Replanner.NONE``)."""
        return self.options.replanner is not Replanner.NONE

    def shortcut(
        self, world: CollisionWorld, path: np.ndarray, stats: PlanStats, budget: Budget
    ) -> np.ndarray:
        """``path`` after ``shortcut_steps`` attempts of OMPL's shortcutting (unchecked: the caller
        re-checks)."""
        if self.options.shortcut_steps < 1 or budget.left() <= 0:
            return path
        return shortcut(world, path, self.options.shortcut_steps, stats)

    def replan(
        self,
        steps: BidirectionalSteps,
        world: CollisionWorld,
        latent: Any,
        path: np.ndarray,
        stats: PlanStats,
        budget: Budget,
    ) -> np.ndarray | None:
        """Algorithm 3: drop colliding waypoints, reconnect every colliding segment, simplify again; None
        where a segment could not be reconnected within the budget."""
        free = world.are_free(path)
        stats.config_checks += len(path)
        free[0] = free[-1] = True
        path = path[free]
        if self.options.replanner in (Replanner.NEURAL, Replanner.HYBRID):
            path = self._neural(steps, world, latent, path, stats, budget)
            if self.options.replanner is Replanner.NEURAL:
                return path
        ok = segment_feasibility(world, path)
        if self.options.repair_roots > 1 and np.count_nonzero(~ok) == 1:
            return self._gap(steps, world, path, int(np.flatnonzero(~ok)[0]), stats, budget)
        pieces = [path[:1]]
        for i in range(len(path) - 1):
            if ok[i]:
                pieces.append(path[i + 1 : i + 2])
                continue
            if budget.left() <= 0:
                return None
            stats.replanned_segments += 1
            result = self.planner.plan(
                PlanningProblem(world, path[i], path[i + 1]), time_limit=max(budget.left(), 1e-3)
            )
            stats.edge_checks += result.stats.edge_checks
            stats.config_checks += result.stats.config_checks
            if not result:
                return None
            pieces.append(result.path[1:])
        return steps.checks.simplify(world, np.concatenate(pieces), stats, budget)

    def _neural(
        self,
        steps: BidirectionalSteps,
        world: CollisionWorld,
        latent: Any,
        path: np.ndarray,
        stats: PlanStats,
        budget: Budget,
    ) -> np.ndarray:
        """Rounds of the sampler's own bidirectional planning between the ends of each colliding segment."""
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
                sub, _ = steps.bidirectional(world, latent, path[i], path[i + 1], stats, budget)
                keep = world.are_free(sub)
                stats.config_checks += len(sub)
                keep[0] = keep[-1] = True
                pieces.append(sub[keep][1:])
            path = steps.checks.simplify(world, np.concatenate(pieces), stats, budget)
        return path

    def _gap(
        self,
        steps: BidirectionalSteps,
        world: CollisionWorld,
        path: np.ndarray,
        i: int,
        stats: PlanStats,
        budget: Budget,
    ) -> np.ndarray | None:
        """Repair the one colliding segment ``i`` of ``path`` (waypoints free) by the repair planner grown
        from the free path on both sides of it (``repair_roots``)."""
        if budget.left() <= 0:
            return None
        stats.replanned_segments += 1
        robot = world.robot
        # OMPL's own default range, where neither sets one: a fifth of the joint-limit box's diagonal
        spacing = self.planner.extension_range(robot) or 0.2 * float(
            np.linalg.norm(robot.upper_array - robot.lower_array)
        )
        starts, before = roots_along(path[: i + 1], spacing, self.options.repair_roots)
        goals, after = roots_along(path[i + 1 :][::-1], spacing, self.options.repair_roots)
        result = self.planner.connect(world, starts, goals, time_limit=max(budget.left(), 1e-3))
        stats.edge_checks += result.stats.edge_checks
        stats.config_checks += result.stats.config_checks
        if not result:
            return None
        j = int(np.flatnonzero((starts == result.path[0]).all(axis=1))[0])
        k = int(np.flatnonzero((goals == result.path[-1]).all(axis=1))[0])
        tail = path[i + 1 :][::-1][: after[k] + 1][::-1]
        joined = np.concatenate([path[: before[j] + 1], result.path, tail])
        return steps.checks.simplify(world, remove_duplicates(joined), stats, budget)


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
