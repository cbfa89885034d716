"""How near-optimal the expert's paths are: a data job's planner (with its convergence stop) against long runs
of BIT* on the same queries.

    python scripts/expert_quality.py --config training/configs/point2d_data.yaml --queries 30 --reference-time
    5
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
from tqdm import tqdm

from mnp_drake.collision import make_world
from mnp_drake.ompl_planners import BITStar, OmplOptions, seed_ompl
from mnp_drake.planning import PlanningProblem
from mnp_drake.queries import family_queries
from mnp_drake.robot import get_robot
from mnp_drake.scenes import get_family
from mnp_drake.training.generate import GenerateConfig

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class ExpertQuality:
    """Attributes:
    queries: queries compared (both planners solved them).
    unsolved: queries the expert did not solve.
    ratios: expert length / reference length per query, shape (queries,).
    expert_seconds, reference_seconds: planning time per query (s), shape (queries,).
    """

    queries: int
    unsolved: int
    ratios: np.ndarray
    expert_seconds: np.ndarray
    reference_seconds: np.ndarray

    def summary(self) -> str:
        r, t = self.ratios, self.expert_seconds
        return (
            f"{self.queries} queries ({self.unsolved} unsolved by the expert): length / reference median "
            f"{np.median(r):.4f}, p90 {np.quantile(r, 0.9):.4f}, max {r.max():.4f}; expert time median "
            f"{np.median(t) * 1e3:.1f} ms, p90 {np.quantile(t, 0.9) * 1e3:.1f} ms"
        )


def expert_quality(
    config: GenerateConfig, queries: int, reference_time: float, *, seed: int = 0, progress: bool = True
) -> ExpertQuality:
    """Plan ``queries`` queries of ``config`` 's environments (one per environment, cycling) with its expert
    and with BIT* for ``reference_time`` seconds (no convergence stop), and compare the lengths (the reference
    is the shorter of the two, so a ratio is at least 1)."""

    seed_ompl(seed)
    family = get_family(config.family)
    expert = config.expert()
    reference = BITStar(OmplOptions(time_limit=reference_time))
    rng = np.random.default_rng(seed)
    envs = list(range(config.env_start, config.env_stop))
    ratios, t_expert, t_ref, unsolved = [], [], [], 0
    for k in tqdm(
        range(queries), desc=f"{get_robot(config.robot).name} expert quality", disable=not progress
    ):
        world = make_world(config.expert_robot(), family.make(envs[k % len(envs)]))
        q = family_queries(world, 1, rng)[0]
        problem = PlanningProblem(world, q.start, q.goal)
        runs = [expert.plan(problem) for _ in range(config.runs)]
        solved = [r for r in runs if r]
        if not solved:
            unsolved += 1
            continue
        best = min(r.length for r in solved)
        ref = reference.plan(problem)
        best_ref = min(best, ref.length) if ref else best
        ratios.append(best / best_ref)
        t_expert.append(sum(r.planning_time for r in runs))
        t_ref.append(ref.planning_time)
    return ExpertQuality(len(ratios), unsolved, np.asarray(ratios), np.asarray(t_expert), np.asarray(t_ref))
