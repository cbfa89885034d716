"""Certified edge checks: a segment is called free only when Drake's distance queries prove it (conservative
advancement), instead of sampling it at a fixed step and hoping the padding covers the motion in between.

At a configuration q with clearance d_B between robot body B and everything it may collide with, no point of B
moves farther than Σ_i L_Bi·|Δq_i| when the configuration moves by Δq, where L_Bi bounds the speed of any point
of B per unit of joint i (:func:`mnp_drake.kinematics.motion_bounds`, from the plant's kinematic tree and B's collision geometry;
zero for joints that do not move B). So the walk along the segment may jump by the largest step that keeps every
body's (and every self-collision pair's) motion below its clearance; it stops with "in collision" when a
clearance falls to zero (the checker's padding, the safety margin, is taken off every distance). It walks from both ends in turn, so a collision near either end is
found as early as by a fixed-step check. Each step stops :data:`MIN_GAP` (10 µm) short of touching, since Drake's
box-box distance aborts on boxes that touch exactly, and an edge that comes within twice that of anything counts
as colliding. Where Drake cannot measure a distance, the walk measures a hair along the segment and takes the
motion in between off the clearances (:data:`NUDGE`); where it cannot there either, the edge is not certified and
counts as colliding. (The first version checked the rest of such an edge at the fixed step, which is not a proof.)
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
from pydrake.multibody.tree import BodyIndex, ModelInstanceIndex
from pydrake.planning import RobotCollisionType, SceneGraphCollisionChecker

from mnp_drake.kinematics import motion_bounds

logger = logging.getLogger(__name__)

NUDGE = 1e-6
"""Where Drake cannot measure a distance at a configuration, the walk measures this far along the segment (a
fraction of it) and takes the motion over that distance off every clearance."""

MIN_GAP = 1e-5
"""Clearance (m) a walk keeps from touching: Drake's box-box distance aborts the process for boxes that touch
exactly, which a step of the full certified motion reaches where the bound is tight (a box translating straight at
a box). An edge that comes closer than twice this to anything counts as colliding (the conservative side)."""


@dataclass
class CertifiedStats:
    """Counters of a certified checker: edges checked and Drake distance queries made."""

    edges: int = 0
    queries: int = 0
    fallbacks: int = 0
    """Configurations where Drake could not measure a distance, measured a hair along the segment instead."""


class CertifiedEdgeChecker:
    """Certifies segments free with a SceneGraphCollisionChecker's plant and SceneGraph.

    Args:
        checker: the collision checker. Its collision filters are respected, and its padding is the safety margin:
            ``CalcRobotClearance`` takes it off every distance, so a body closer than its padding to anything
            counts as in collision (``make_world(..., edge_check="certified", safety_margin=...)`` sets it).
        instance: the robot's model instance (its positions are the configuration).
        lower, upper: joint limits (d,), for the travel of prismatic joints.
        max_queries: distance queries per edge before it is given up as not certifiable (counted in collision).
        max_influence: pairs farther apart than this (m) are not measured (Drake's influence distance): a
            query then costs less, a step certifies at most this much motion.
    """

    def __init__(self, checker: SceneGraphCollisionChecker, instance: ModelInstanceIndex, lower: np.ndarray, upper: np.ndarray,
                 *, max_queries: int = 2000, max_influence: float = np.inf) -> None:
        self._checker = checker
        self._plant = checker.plant()
        inspector = checker.model().scene_graph().model_inspector()
        self.bounds = motion_bounds(self._plant, inspector, instance, lower, upper)
        self.max_queries = int(max_queries)
        self.max_influence = float(max_influence)
        self.stats = CertifiedStats()
        row = {b: k for k, b in enumerate(self.bounds.bodies)}
        bodies = [self._plant.get_body(BodyIndex(int(b))) for b in self.bounds.bodies]
        self._row_of_body = row
        self._pairs = [(i, j) for i in range(len(bodies)) for j in range(i + 1, len(bodies))
                       if not checker.IsCollisionFilteredBetween(bodies[i], bodies[j])]
        self._pair_index = {p: k for k, p in enumerate(self._pairs)}
        d = self.bounds.rates.shape[1]
        self._pair_rates = np.stack([self.bounds.pair_rates(i, j) for i, j in self._pairs]) if self._pairs else np.zeros((0, d))

    def clearances(self, q: np.ndarray, influence: float) -> tuple[np.ndarray, np.ndarray] | None:
        """(clearance of each robot body to the environment (B,), of each checked self pair (P,)), in metres,
        each capped at ``influence``, at configuration ``q``: Drake's ``CalcRobotClearance`` (it leaves out the
        filtered pairs and takes the checker's padding, the safety margin, off every distance). None where Drake
        cannot measure a distance there (its box-box query asserts when two boxes touch exactly, for one)."""
        self.stats.queries += 1
        env = np.full(len(self.bounds.bodies), influence)
        pairs = np.full(len(self._pairs), influence)
        try:
            clearance = self._checker.CalcRobotClearance(q, influence)
        except (SystemExit, RuntimeError):
            return None
        distances = clearance.distances()
        for k, (ra, rb, kind) in enumerate(zip(clearance.robot_indices(), clearance.other_indices(), clearance.collision_types())):
            row = self._row_of_body.get(int(ra))
            if row is None:
                continue
            if kind == RobotCollisionType.kSelfCollision:
                other = self._row_of_body.get(int(rb))
                index = None if other is None else self._pair_index.get((min(row, other), max(row, other)))
                if index is not None:
                    pairs[index] = min(pairs[index], distances[k])
            else:
                env[row] = min(env[row], distances[k])
        return env, pairs

    def edge_is_free(self, a: np.ndarray, b: np.ndarray) -> bool:
        """Whether the segment a → b (d,) is certified free (both ends included)."""
        a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
        self.stats.edges += 1
        delta = np.abs(b - a)
        rates = np.concatenate([self.bounds.rates @ delta, self._pair_rates @ delta])  # m per unit of the segment
        influence = min(max(float(rates.max(initial=0.0)), 1e-3), self.max_influence)
        moving = rates > 0
        lo, hi, from_start = 0.0, 1.0, True
        probe_step = self._checker.edge_step_size() / max(float(np.linalg.norm(b - a)), 1e-12)  # one fixed step
        for _ in range(self.max_queries):
            t = lo if from_start else hi
            measured = self.clearances(a + t * (b - a), influence)
            if measured is None:  # Drake measured nothing here: measure a hair along the segment and take the motion off
                self.stats.fallbacks += 1
                nudge = NUDGE if from_start else -NUDGE
                measured = self.clearances(a + float(np.clip(t + nudge, 0.0, 1.0)) * (b - a), influence)
                if measured is None:
                    return False  # unmeasurable twice: not certified, so not free
                measured = tuple(m - r * NUDGE for m, r in zip(measured, (rates[: len(measured[0])], rates[len(measured[0]):])))
            clearance = np.concatenate(measured)
            if clearance.min(initial=np.inf) <= 0.0:
                return False
            if clearance[moving].min(initial=np.inf) < 2 * MIN_GAP:  # about to touch: no distance query there
                return False
            step = float(np.min((clearance[moving] - MIN_GAP) / rates[moving], initial=np.inf))
            if step < probe_step:  # slowing down near an obstacle: look one fixed step ahead for a collision
                probe = lo + probe_step if from_start else hi - probe_step
                if 0.0 < probe < 1.0 and not self._checker.CheckConfigCollisionFree(a + probe * (b - a)):
                    return False
            if from_start:
                lo = min(1.0, lo + step)
            else:
                hi = max(0.0, hi - step)
            if lo >= hi:
                return True
            from_start = not from_start
        logger.debug("edge not certified within %d distance queries", self.max_queries)
        return False


@dataclass(frozen=True)
class FuzzResult:
    """Attributes:
        edges: edges drawn; called_free: edges the certified check called free; false_free: of those, edges the
        reference (the fixed step at a tenth of the robot's edge step, no padding) finds in collision."""

    edges: int
    called_free: int
    false_free: int


def fuzz_edges(world, reference, edges: int, rng: np.random.Generator, *, min_length: float = 0.02, max_length: float = 0.15) -> FuzzResult:
    """Draw ``edges`` edges from free configurations of ``world`` (a certified CollisionWorld), each
    ``min_length`` to ``max_length`` of the joint-limit box's diagonal long (a planner's steps and connections), and
    re-check every edge called free with ``reference`` (a fine, unpadded fixed-step world of the same scene)."""
    spec = world.robot
    span = float(np.linalg.norm(spec.upper_array - spec.lower_array))
    starts = np.zeros((0, spec.dim))
    while len(starts) < edges:
        batch = spec.sample_uniform(rng, 4 * edges)
        starts = np.concatenate([starts, batch[world.are_free(batch)]])
    starts = starts[:edges]
    direction = rng.normal(size=starts.shape)
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    ends = np.clip(starts + direction * rng.uniform(min_length, max_length, size=(edges, 1)) * span, spec.lower_array, spec.upper_array)
    called = np.array([world.edge_is_free(a, b) for a, b in zip(starts, ends)], dtype=bool)
    truth = reference.edges_are_free(starts[called], ends[called]) if called.any() else np.zeros(0, dtype=bool)
    return FuzzResult(edges, int(called.sum()), int((~truth).sum()))
