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
from mnp_drake.paths import segment_feasibility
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
