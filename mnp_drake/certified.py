"""Certified edge checks: a segment is called free only when Drake's distance queries prove it (conservative
advancement), instead of sampling it at a fixed step and hoping the padding covers the motion in between.

At a configuration q with clearance d_B between robot body B and everything it may collide with, no point of B
moves farther than Σ_i L_Bi·|Δq_i| when the configuration moves by Δq, where L_Bi bounds the speed of any
point of B per unit of joint i (:func:`mnp_drake.kinematics.motion_bounds`, from the plant's kinematic tree
and B's collision geometry; zero for joints that do not move B). So the walk along the segment may jump by the
largest step that keeps every body's (and every self-collision pair's) motion below its clearance; it stops
with "in collision" when a clearance falls to zero (the checker's padding, the safety margin, is taken off
every distance). It walks from both ends in turn, so a collision near either end is found as early as by a
fixed-step check. Each step stops :data:`MIN_GAP` (10 µm) short of touching, since Drake's box-box distance
aborts on boxes that touch exactly, and an edge that comes within twice that of anything counts as colliding.
Where Drake cannot measure a distance, the walk measures a hair along the segment and takes the motion in
between off the clearances (:data:`NUDGE`); where it cannot there either, the edge is not certified and counts
as colliding. (The first version checked the rest of such an edge at the fixed step, which is not a proof.)

The clearances are proven lower bounds, not Drake's distances as they come: Drake's distance between two boxes
(FCL's GJK) is sometimes too large, by up to a metre in the planning fuzz, and each distance is therefore
capped by the gap between the two shapes along Drake's own normal (and, where that does not confirm it, along
a few other directions), which no pair of shapes can undercut (:class:`_PairCertifier`).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
from pydrake.geometry import Box, Capsule, Convex, Cylinder, Ellipsoid, HalfSpace, Mesh, Role, Sphere
from pydrake.multibody.tree import BodyIndex, ModelInstanceIndex
from pydrake.planning import SceneGraphCollisionChecker

from mnp_drake.kinematics import motion_bounds, shape_radius

logger = logging.getLogger(__name__)

NUDGE = 1e-6
"""Where Drake cannot measure a distance at a configuration, the walk measures this far along the segment (a
fraction of it) and takes the motion over that distance off every clearance."""

MIN_GAP = 1e-5
"""Clearance (m) a walk keeps from touching: Drake's box-box distance aborts the process for boxes that touch
exactly, which a step of the full certified motion reaches where the bound is tight (a box translating
straight at a box). An edge that comes closer than twice this to anything counts as colliding (the
conservative side)."""


@dataclass
class CertifiedStats:
    """Counters of a certified checker: edges checked and Drake distance queries made."""

    edges: int = 0
    queries: int = 0
    fallbacks: int = 0
    """Configurations where Drake could not measure a distance, measured a hair along the segment instead."""


CYLINDER_SIDES = 16
"""A cylinder's support is taken from the prism of this many sides around it (a superset, so gaps stay lower
bounds)."""


def _support_points(shape) -> tuple[np.ndarray, float] | None:
    """A shape as a superset of it: (vertices (k, 3) in the shape's frame, radius r), the set of points within
    r of their convex hull; None for a half space (Drake's distances to it are analytic)."""
    if isinstance(shape, Box):
        half = 0.5 * np.array([shape.width(), shape.depth(), shape.height()])
        return np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * half, 0.0
    if isinstance(shape, Sphere):
        return np.zeros((1, 3)), shape.radius()
    if isinstance(shape, Capsule):
        return np.array([[0.0, 0.0, -0.5 * shape.length()], [0.0, 0.0, 0.5 * shape.length()]]), shape.radius()
    if isinstance(shape, Cylinder):
        angles = 2 * np.pi * np.arange(CYLINDER_SIDES) / CYLINDER_SIDES
        ring = (
            shape.radius()
            / np.cos(np.pi / CYLINDER_SIDES)
            * np.stack([np.cos(angles), np.sin(angles)], axis=1)
        )
        half = 0.5 * shape.length()
        return np.concatenate([np.c_[ring, np.full(CYLINDER_SIDES, z)] for z in (-half, half)]), 0.0
    if isinstance(shape, Ellipsoid):
        half = np.array([shape.a(), shape.b(), shape.c()])
        return np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * half, 0.0
    if isinstance(shape, (Convex, Mesh)):
        hull = shape.GetConvexHull()
        return np.array([hull.vertex(i) for i in range(hull.num_vertices())]), 0.0
    if isinstance(shape, HalfSpace):
        return None
    raise ValueError(f"shape: no support function for a {type(shape).__name__}")


class _PairCertifier:
    """Proven lower bounds of the distances between the robot's geometries and everything they are checked
    against, from Drake's signed-distance queries.

    Drake's distance between two boxes (and other convex pairs it hands to FCL's GJK) can come out too large:
    a link2 box sliding along a block was reported 1.08 m away where it was 0.27 m, one 5 mm step after a
    correct 0.27 m (tests/test_certified.py keeps that edge). A walk that trusted it jumped over a collision.
    For any unit vector n, the gap min over A of n·x − max over B of n·x is at most the distance between A and
    B, and it is exact along the true closest points' normal; so each of Drake's distances is replaced by the
    smaller of it and the largest gap along a few directions (Drake's normal, its witness points' difference,
    the centres' difference, the axes of the two shapes), from the support functions of the shapes (or of
    supersets of them: a cylinder's prism, an ellipsoid's box). A pair that Drake leaves out of a thresholded
    query (its distance, possibly too large, above the threshold) but whose bounding spheres come within the
    threshold is queried alone and bounded the same way.

    Each pair's bound goes to ``targets[k]``: a robot body's row (environment pairs) or ``len(rows)`` plus the
    index of a self-collision pair in ``self_pairs``.
    """

    def __init__(
        self,
        checker: SceneGraphCollisionChecker,
        inspector,
        query,
        row_of_body: dict[int, int],
        self_pairs: dict[tuple[int, int], int],
    ) -> None:
        plant = checker.plant()
        geometry_ids = list(inspector.GetAllGeometryIds(Role.kProximity))
        body_of = {g: plant.GetBodyFromFrameId(inspector.GetFrameId(g)) for g in geometry_ids}
        robot = [g for g in geometry_ids if int(body_of[g].index()) in row_of_body]
        others = [g for g in geometry_ids if int(body_of[g].index()) not in row_of_body]
        self._geometries = robot + others
        self._slot = {g: k for k, g in enumerate(self._geometries)}
        supports = [_support_points(inspector.GetShape(g)) for g in self._geometries]
        self._certifiable = np.array([sp is not None for sp in supports])
        most = max((len(sp[0]) for sp in supports if sp is not None), default=1)
        # vertices padded to a common count by repeating the last, which leaves every max unchanged
        self._vertices = np.stack(
            [
                np.zeros((most, 3)) if sp is None else sp[0][np.minimum(np.arange(most), len(sp[0]) - 1)]
                for sp in supports
            ]
        )
        self._inflation = np.array([0.0 if sp is None else sp[1] for sp in supports])
        self._radius = np.array([shape_radius(inspector.GetShape(g)) for g in self._geometries])
        poses = [query.GetPoseInWorld(g) for g in self._geometries]
        self._rotations = np.stack([X.rotation().matrix() for X in poses]).reshape(-1, 3, 3)
        self._positions = np.stack([X.translation() for X in poses]).reshape(-1, 3)
        self._moving = [
            (self._slot[g], g) for g in robot + [g for g in others if not plant.IsAnchored(body_of[g])]
        ]
        a, b, targets, padding = [], [], [], []
        for i, ga in enumerate(robot):
            row_a = row_of_body[int(body_of[ga].index())]
            for gb in robot[i + 1 :] + others:
                body_b = body_of[gb]
                row_b = row_of_body.get(int(body_b.index()))
                if (
                    row_b == row_a
                    or checker.IsCollisionFilteredBetween(body_of[ga], body_b)
                    or inspector.CollisionFiltered(ga, gb)
                ):
                    continue
                if row_b is None:
                    target = row_a
                elif (min(row_a, row_b), max(row_a, row_b)) in self_pairs:
                    target = len(row_of_body) + self_pairs[(min(row_a, row_b), max(row_a, row_b))]
                else:
                    continue
                a.append(self._slot[ga])
                b.append(self._slot[gb])
                targets.append(target)
                padding.append(checker.GetPaddingBetween(body_of[ga], body_b))
        self._a, self._b = np.array(a, dtype=int), np.array(b, dtype=int)
        self.targets, self._padding = np.array(targets, dtype=int), np.array(padding, dtype=float)
        self._pair_certifiable = self._certifiable[self._a] & self._certifiable[self._b]
        self._pair_of = {}
        for k, (i, j) in enumerate(zip(a, b)):
            self._pair_of[(self._geometries[i], self._geometries[j])] = k
            self._pair_of[(self._geometries[j], self._geometries[i])] = k

    def _support(self, slots: np.ndarray, u: np.ndarray) -> np.ndarray:
        """max over the points x of each geometry ``slots[n]`` of u[n]·x (world frame): (n,)."""
        local = np.einsum("nji,nj->ni", self._rotations[slots], u)  # Rᵀu
        return (
            np.einsum("nj,nj->n", u, self._positions[slots])
            + np.einsum("nkd,nd->nk", self._vertices[slots], local).max(axis=1)
            + self._inflation[slots] * np.linalg.norm(u, axis=1)
        )

    def lower_bounds(self, query, influence: float) -> tuple[np.ndarray, np.ndarray] | None:
        """(pair indices (n,), proven lower bounds of their distances, padding taken off (n,), m) for every
        pair that may be within ``influence`` at the query's configuration; None where a bound cannot be
        had."""
        for slot, g in self._moving:
            X = query.GetPoseInWorld(g)
            self._rotations[slot], self._positions[slot] = X.rotation().matrix(), X.translation()
        results = list(
            query.ComputeSignedDistancePairwiseClosestPoints(
                influence + float(self._padding.max(initial=0.0))
            )
        )
        kept = [(k, r) for r in results if (k := self._pair_of.get((r.id_A, r.id_B))) is not None]
        seen = {k for k, _ in kept}
        spheres = (
            np.linalg.norm(self._positions[self._a] - self._positions[self._b], axis=1)
            - self._radius[self._a]
            - self._radius[self._b]
            - self._padding
        )
        for k in np.flatnonzero(
            (spheres < influence) & self._pair_certifiable
        ):  # a half space's distance is analytic
            if int(k) not in seen:
                kept.append(
                    (
                        int(k),
                        query.ComputeSignedDistancePairClosestPoints(
                            self._geometries[self._a[k]], self._geometries[self._b[k]]
                        ),
                    )
                )
        if not kept:
            return np.zeros(0, dtype=int), np.zeros(0)
        pairs = np.array([k for k, _ in kept], dtype=int)
        distance = np.array([r.distance for _, r in kept], dtype=float)
        normal = np.array([r.nhat_BA_W for _, r in kept], dtype=float).reshape(-1, 3)
        slot_a = np.array([self._slot[r.id_A] for _, r in kept], dtype=int)
        slot_b = np.array([self._slot[r.id_B] for _, r in kept], dtype=int)
        certifiable = self._certifiable[slot_a] & self._certifiable[slot_b]
        gap = -self._support(slot_a, -normal) - self._support(slot_b, normal)
        weak = np.flatnonzero(
            certifiable & ~(gap >= distance - 1e-9)
        )  # Drake's normal does not prove its distance
        if weak.size:
            kept_weak = [kept[i][1] for i in weak]
            sa, sb = slot_a[weak], slot_b[weak]
            witness_a = (
                np.einsum(
                    "nij,nj->ni", self._rotations[sa], np.array([r.p_ACa for r in kept_weak]).reshape(-1, 3)
                )
                + self._positions[sa]
            )
            witness_b = (
                np.einsum(
                    "nij,nj->ni", self._rotations[sb], np.array([r.p_BCb for r in kept_weak]).reshape(-1, 3)
                )
                + self._positions[sb]
            )
            gap[weak] = np.maximum(gap[weak], self._best_gap(sa, sb, normal[weak], witness_a - witness_b))
        if not np.all(np.isfinite(gap[certifiable])):
            return None
        bound = np.where(certifiable, np.minimum(distance, gap), distance) - self._padding[pairs]
        return pairs, bound

    def _best_gap(
        self, slot_a: np.ndarray, slot_b: np.ndarray, normal: np.ndarray, witness: np.ndarray
    ) -> np.ndarray:
        """The largest gap between A and B (n,) along a few directions, each a lower bound of their distance:
        Drake's normal, its witness points' difference, the centres' difference and the six axes of the two
        shapes' frames (which find the distance of boxes facing each other where Drake's normal is wrong)."""
        centres = self._positions[slot_a] - self._positions[slot_b]
        axes = np.concatenate([self._rotations[slot_a], self._rotations[slot_b]], axis=2).transpose(
            0, 2, 1
        )  # (n, 6, 3)
        axes = (
            axes * np.where(np.einsum("nkd,nd->nk", axes, centres) < 0, -1.0, 1.0)[..., None]
        )  # each pointing from B to A
        directions = np.concatenate(
            [normal[:, None], witness[:, None], centres[:, None], axes], axis=1
        )  # (n, 9, 3)
        length = np.linalg.norm(directions, axis=2, keepdims=True)
        directions = np.where(length > 1e-12, directions / np.maximum(length, 1e-12), normal[:, None])
        m = directions.shape[1]
        u = directions.reshape(-1, 3)
        gaps = -self._support(np.repeat(slot_a, m), -u) - self._support(np.repeat(slot_b, m), u)
        return gaps.reshape(-1, m).max(axis=1)


class CertifiedEdgeChecker:
    """Certifies segments free with a SceneGraphCollisionChecker's plant and SceneGraph.

    Args:
        checker: the collision checker. Its collision filters are respected, and its padding is the safety
            margin: ``CalcRobotClearance`` takes it off every distance, so a body closer than its padding to
            anything counts as in collision (``make_world(..., edge_check="certified", safety_margin=...)``
            sets it).
        instance: the robot's model instance (its positions are the configuration).
        lower, upper: joint limits (d,), for the travel of prismatic joints.
        max_queries: distance queries per edge before it is given up as not certifiable (counted in
        collision). max_influence: pairs farther apart than this (m) are not measured (Drake's influence
        distance): a
            query then costs less, a step certifies at most this much motion.
    """

    def __init__(
        self,
        checker: SceneGraphCollisionChecker,
        instance: ModelInstanceIndex,
        lower: np.ndarray,
        upper: np.ndarray,
        *,
        max_queries: int = 2000,
        max_influence: float = np.inf,
    ) -> None:
        self._checker = checker
        self._plant = checker.plant()
        inspector = checker.model().scene_graph().model_inspector()
        self.bounds = motion_bounds(self._plant, inspector, instance, lower, upper)
        self.max_queries = int(max_queries)
        self.max_influence = float(max_influence)
        self.stats = CertifiedStats()
        row = {b: k for k, b in enumerate(self.bounds.bodies)}
        bodies = [self._plant.get_body(BodyIndex(int(b))) for b in self.bounds.bodies]
        self._pairs = [
            (i, j)
            for i in range(len(bodies))
            for j in range(i + 1, len(bodies))
            if not checker.IsCollisionFilteredBetween(bodies[i], bodies[j])
        ]
        self._pair_index = {p: k for k, p in enumerate(self._pairs)}
        d = self.bounds.rates.shape[1]
        self._pair_rates = (
            np.stack([self.bounds.pair_rates(i, j) for i, j in self._pairs])
            if self._pairs
            else np.zeros((0, d))
        )
        self._context = checker.MakeStandaloneModelContext()
        self._pair_certifier = _PairCertifier(
            checker, inspector, self._context.GetQueryObject(), row, self._pair_index
        )

    def clearances(self, q: np.ndarray, influence: float) -> tuple[np.ndarray, np.ndarray] | None:
        """(clearance of each robot body to the environment (B,), of each checked self pair (P,)), in metres,
        each capped at ``influence``, at configuration ``q``, the checker's padding (the safety margin) taken
        off. Each is a proven lower bound: Drake's distance, or less where the gap between the shapes is
        smaller (see :class:`_PairCertifier`). None where Drake cannot measure a distance there (its box-box
        query asserts when two boxes touch exactly, for one)."""
        self.stats.queries += 1
        self._checker.UpdateContextPositions(self._context, q)
        query = self._context.GetQueryObject()
        try:
            measured = self._pair_certifier.lower_bounds(query, influence)
        except (SystemExit, RuntimeError):
            return None
        if measured is None:
            return None
        bodies = len(self.bounds.bodies)
        clearance = np.full(bodies + len(self._pairs), influence)
        np.minimum.at(clearance, self._pair_certifier.targets[measured[0]], measured[1])
        return clearance[:bodies], clearance[bodies:]

    def edge_is_free(self, a: np.ndarray, b: np.ndarray) -> bool:
        """Whether the segment a → b (d,) is certified free (both ends included)."""
        a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
        self.stats.edges += 1
        delta = np.abs(b - a)
        rates = np.concatenate(
            [self.bounds.rates @ delta, self._pair_rates @ delta]
        )  # m per unit of the segment
        fastest = float(rates.max(initial=0.0))
        moving = rates > 0
        lo, hi, from_start = 0.0, 1.0, True
        probe_step = self._checker.edge_step_size() / max(
            float(np.linalg.norm(b - a)), 1e-12
        )  # one fixed step
        for _ in range(self.max_queries):
            t = lo if from_start else hi
            # clearances beyond the motion left to certify cannot lengthen a step: measuring no farther is
            # cheaper
            influence = min(max(fastest * (hi - lo) + 2 * MIN_GAP, 1e-3), self.max_influence)
            measured = self.clearances(a + t * (b - a), influence)
            if (
                measured is None
            ):  # Drake measured nothing here: measure a hair along the segment and take the motion off
                self.stats.fallbacks += 1
                nudge = NUDGE if from_start else -NUDGE
                measured = self.clearances(a + float(np.clip(t + nudge, 0.0, 1.0)) * (b - a), influence)
                if measured is None:
                    return False  # unmeasurable twice: not certified, so not free
                measured = tuple(
                    m - r * NUDGE
                    for m, r in zip(measured, (rates[: len(measured[0])], rates[len(measured[0]) :]))
                )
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


def planner_like_edges(
    world,
    edges: int,
    rng: np.random.Generator,
    *,
    min_length: float = 0.02,
    max_length: float = 0.15,
    oversample: int = 4,
) -> tuple[np.ndarray, np.ndarray]:
    """``edges`` edges (starts, ends), each (edges, d), from free configurations of ``world`` (drawn
    ``oversample`` times as many at a time), each ``min_length`` to ``max_length`` of the joint-limit box's
    diagonal long in a random direction, clipped to the limits: a planner's steps and connections."""
    spec = world.robot
    span = float(np.linalg.norm(spec.upper_array - spec.lower_array))
    starts = np.zeros((0, spec.dim))
    while len(starts) < edges:
        batch = spec.sample_uniform(rng, oversample * edges)
        starts = np.concatenate([starts, batch[world.are_free(batch)]])
    starts = starts[:edges]
    direction = rng.normal(size=starts.shape)
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    ends = np.clip(
        starts + direction * rng.uniform(min_length, max_length, size=(edges, 1)) * span,
        spec.lower_array,
        spec.upper_array,
    )
    return starts, ends


def fuzz_edges(
    world,
    reference,
    edges: int,
    rng: np.random.Generator,
    *,
    min_length: float = 0.02,
    max_length: float = 0.15,
) -> FuzzResult:
    """Draw ``edges`` edges from free configurations of ``world`` (a certified CollisionWorld), each
    ``min_length`` to ``max_length`` of the joint-limit box's diagonal long (a planner's steps and
    connections), and re-check every edge called free with ``reference`` (a fine, unpadded fixed-step world of
    the same scene)."""
    starts, ends = planner_like_edges(world, edges, rng, min_length=min_length, max_length=max_length)
    called = np.array([world.edge_is_free(a, b) for a, b in zip(starts, ends)], dtype=bool)
    truth = (
        reference.edges_are_free(starts[called], ends[called]) if called.any() else np.zeros(0, dtype=bool)
    )
    return FuzzResult(edges, int(called.sum()), int((~truth).sum()))
