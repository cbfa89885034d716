"""Collision checks at compiled speed: the robot's sphere model (:mod:`mnp_drake.spheres`) against the scene's
exact shapes, in numba kernels, with Drake's checker deciding whatever the spheres cannot.

A :class:`SphereChecker` is built from a ``SceneGraphCollisionChecker``: the robot's kinematic tree and
collision geometry come from its MultibodyPlant, the obstacles (every proximity geometry of a body that is not
the robot's, at its fixed pose) from its SceneGraph, and the collision filters and paddings from the checker.
Each configuration gets one of three answers:

- :data:`FREE`: every outer sphere of every body is farther than the padding from every obstacle it is checked
  against and from every sphere of every body pair the checker does not filter: a proof that Drake would call
  it free, since the outer spheres contain the collision geometry.
- :data:`COLLIDING`: an inner sphere (wholly inside a collision shape) lies within the padding of an obstacle
  or of another body's inner sphere: a proof that Drake would call it colliding.
- :data:`UNKNOWN`: neither; Drake's exact query decides (:class:`mnp_drake.collision.CollisionWorld` asks it).

Obstacle distances are exact for spheres, boxes, cylinders, capsules and half-spaces; for convex meshes (and
non-convex meshes, through the convex hull Drake uses for them) a lower bound from the hull's face planes; for
ellipsoids lower and upper bounds from the ellipsoid scaled about its centre. A uniform grid over the
obstacles (built once per scene) gives each body the obstacles near it, so clutter costs little.
"""

from __future__ import annotations

import hashlib
import logging
import math
from dataclasses import dataclass
from typing import NamedTuple

import numba
import numpy as np
from numba.core import types as nbtypes
from numba.experimental import structref
from pydrake.geometry import Box, Capsule, Convex, Cylinder, Ellipsoid, HalfSpace, Mesh, Role, Sphere
from pydrake.multibody.tree import BodyIndex, ModelInstanceIndex, PrismaticJoint, RevoluteJoint, WeldJoint
from pydrake.planning import SceneGraphCollisionChecker

from mnp_drake.files import atomic_write
from mnp_drake.kinematics import motion_bounds
from mnp_drake.meshes import cache_dir
from mnp_drake.spheres import SphereFit, cover_shape

logger = logging.getLogger(__name__)

FREE, COLLIDING, UNKNOWN = 0, 1, 2
"""The three answers of the compiled check (int8 codes)."""

EPSILON = 1e-6
"""Margin (m) by which a sphere must clear (or reach) the padding for the answer to count as proven."""

_WELD, _REVOLUTE, _PRISMATIC = 0, 1, 2
_SPHERE, _BOX, _CYLINDER, _CAPSULE, _ELLIPSOID, _HALFSPACE, _CONVEX = range(7)
_GRID_CELLS = 32
"""Cells of the obstacle grid along its longest side (at most)."""
_BRUTE_FORCE = 24
"""Up to this many obstacles, every body meets every obstacle (a grid costs more than it saves)."""


class UnsupportedModel(ValueError):
    """The checker's model has something the compiled path cannot represent (a joint type, a robot shape);
    planning then uses Drake alone."""


@dataclass(frozen=True)
class SphereModelTable:
    """The robot's spheres per body, for the results page: rows (body name, root spheres, leaf spheres, the
    leaf balls' volume (m³, summed, overlaps counted twice), the geometry's volume (m³, of the shapes' convex
    hulls))."""

    rows: tuple[tuple[str, int, int, float, float], ...]


class KinematicTree(NamedTuple):
    """The plant's bodies in parent-before-child order, as the kernels read them: each one's parent slot (-1
    for the world), joint type and position index, axis, and the joint's fixed frames (parent to F, M to
    child)."""

    parent: np.ndarray
    jtype: np.ndarray
    qindex: np.ndarray
    axis: np.ndarray
    R_PF: np.ndarray
    p_PF: np.ndarray
    R_MC: np.ndarray
    p_MC: np.ndarray


class PairTables(NamedTuple):
    """Per self-collision pair: the joints of its distance table (-1: none), their motion bounds, the grid's
    lower corner and step, and the table's slice of ``values`` (``start``, one more than the pairs)."""

    joints: np.ndarray
    rates: np.ndarray
    lo: np.ndarray
    step: np.ndarray
    start: np.ndarray
    values: np.ndarray


class SphereChecker:
    """The compiled collision check of one checker's robot and scene (see the module docstring).

    Args:
        checker: the Drake checker whose plant, scene, filters and paddings are mirrored; its robot's joints
            must be revolute, prismatic or welded.
        fit: how finely the robot's shapes are covered.

    Raises:
        UnsupportedModel: a joint or robot shape the compiled path cannot represent.
    """

    def __init__(self, checker: SceneGraphCollisionChecker, fit: SphereFit = SphereFit()) -> None:
        self.fit = fit
        plant = checker.plant()
        context = checker.MakeStandaloneModelContext()
        plant_context = context.plant_context()
        inspector = checker.model().scene_graph().model_inspector()
        self.order, self.slot, self._kin = _kinematic_tree(plant)
        robot_bodies = [
            BodyIndex(b) for b in self.order if checker.IsPartOfRobot(plant.get_body(BodyIndex(b)))
        ]
        nodes, kids, roots, root_start, body_rows, table = _robot_covers(plant, inspector, robot_bodies, fit)
        if not body_rows:
            raise UnsupportedModel("robot: no collision geometry")
        self.table = SphereModelTable(tuple(table))
        self.body_names = tuple(plant.get_body(BodyIndex(b)).name() for b in body_rows)
        nb = len(body_rows)
        self._body_slot = np.array([self.slot[b] for b in body_rows], dtype=np.int64)
        self._nodes = np.ascontiguousarray(np.concatenate(nodes))
        self._kids = np.ascontiguousarray(np.concatenate(kids))
        self._roots = np.array(roots, dtype=np.int64)
        self._root_start = np.array(root_start, dtype=np.int64)
        self._bound = np.array(
            [
                _bounding(self._nodes[self._roots[self._root_start[b] : self._root_start[b + 1]]])
                for b in range(nb)
            ]
        )

        # obstacles: every proximity geometry of a body not part of the robot, at its pose in the model's
        # context
        obstacles, owner = [], []
        for gid in inspector.GetAllGeometryIds(Role.kProximity):
            body = plant.GetBodyFromFrameId(inspector.GetFrameId(gid))
            if body is None:
                raise UnsupportedModel(
                    f"geometry {inspector.GetName(gid)}: not attached to a body of the plant"
                )
            if checker.IsPartOfRobot(body):
                continue
            if self._moved_by_robot(body):
                raise UnsupportedModel(f"body {body.name()}: moves with the robot but is not part of it")
            X_WG = plant.EvalBodyPoseInWorld(plant_context, body) @ inspector.GetPoseInFrame(gid)
            obstacles.append(_obstacle_row(inspector.GetShape(gid), X_WG, inspector.GetName(gid)))
            owner.append(body)
        self.num_obstacles = len(obstacles)
        self._obs_type = np.array([o[0] for o in obstacles], dtype=np.int64)
        self._obs_R = np.array([o[1] for o in obstacles], dtype=float).reshape(-1, 3, 3)
        self._obs_p = np.array([o[2] for o in obstacles], dtype=float).reshape(-1, 3)
        self._obs_param = np.array([o[3] for o in obstacles], dtype=float).reshape(-1, 4)
        planes = [o[4] for o in obstacles]
        self._plane_start = np.cumsum([0] + [len(p) for p in planes]).astype(np.int64)
        self._planes = np.concatenate(planes) if planes else np.zeros((0, 4))
        # padding and filters per (body, obstacle), and per body pair
        robot_body = [plant.get_body(BodyIndex(b)) for b in body_rows]
        self._env_pad = np.full((nb, max(1, len(obstacles))), np.inf)
        for i, rb in enumerate(robot_body):
            for j, ob in enumerate(owner):
                if not checker.IsCollisionFilteredBetween(rb, ob):
                    self._env_pad[i, j] = checker.GetPaddingBetween(rb, ob)
        pairs = []
        for i in range(nb):
            for j in range(i + 1, nb):
                if not checker.IsCollisionFilteredBetween(robot_body[i], robot_body[j]):
                    pairs.append((i, j, checker.GetPaddingBetween(robot_body[i], robot_body[j])))
        self._pairs = np.array([(i, j) for i, j, _ in pairs], dtype=np.int64).reshape(-1, 2)
        self._pair_pad = np.array([p for _, _, p in pairs], dtype=float)
        tables = _pair_tables(checker, robot_body, inspector, self._pairs)
        self._tables, self._rates, self._pair_rates = tables
        self._grid = _build_grid(
            self._obs_type,
            self._obs_R,
            self._obs_p,
            self._obs_param,
            float(np.max(self._env_pad[np.isfinite(self._env_pad)], initial=0.0)),
            float(np.median(self._bound[:, 3])),
        )
        self.dim = plant.num_positions()
        self._model = _packed_model(self._arrays())

    def _moved_by_robot(self, body) -> bool:
        """Whether a joint that is not a weld lies between the world and ``body``."""
        k = self.slot[int(body.index())]
        while k > 0:
            if self._kin.jtype[k] != _WELD:
                return True
            k = self._kin.parent[k]
        return False

    def body_poses(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World poses of the robot's bodies with spheres at ``q`` (d,): rotations (B, 3, 3), translations (B,
        3) in :attr:`body_names` order (what the tests compare with Drake's)."""
        n = len(self._kin.parent)
        R, p = np.empty((n, 3, 3)), np.empty((n, 3))
        _forward_kinematics(np.asarray(q, dtype=float), *self._kin, R, p)
        return R[self._body_slot], p[self._body_slot]

    def world_spheres(self, q: np.ndarray, leaves: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """The outer spheres at ``q`` (d,) (the leaves, or the roots), rows (x, y, z, radius) in the world
        frame, and the row of :attr:`body_names` each belongs to."""
        R, p = self.body_poses(q)
        body_of = np.repeat(np.arange(len(self.body_names)), np.diff(self._root_start))
        owner = np.full(len(self._nodes), -1)
        owner[self._roots] = body_of
        for n in range(len(self._nodes)):  # children follow their parents
            first, count = self._kids[n]
            owner[first : first + count] = owner[n]
        pick = (self._kids[:, 1] == 0) if leaves else np.isin(np.arange(len(self._nodes)), self._roots)
        s, body = self._nodes[pick], owner[pick]
        return np.c_[np.einsum("nij,nj->ni", R[body], s[:, :3]) + p[body], s[:, 3]], body

    def classify(self, qs: np.ndarray) -> np.ndarray:
        """:data:`FREE`, :data:`COLLIDING` or :data:`UNKNOWN` (int8, shape (n,)) for configurations ``qs`` (n,
        d)."""
        qs = np.ascontiguousarray(qs, dtype=float).reshape(-1, self.dim)
        return _classify_model(qs, qs, 1.0, True, self._model)[0]

    def config_code(self, q: np.ndarray) -> int:
        """The code of one configuration ``q`` (d,) float64, contiguous (the caller's one-query path: no
        arrays are made or returned)."""
        return _config_code(q, self._model)

    def edge_code(self, a: np.ndarray, b: np.ndarray, step: float) -> tuple[int, int]:
        """The code of one edge a→b (each (d,) float64, contiguous) at ``step``, and the number of its
        configurations at Drake's interpolation. The configurations an UNKNOWN edge leaves to Drake come from
        :meth:`classify_edges`."""
        return _edge_code(a, b, step, self._model)

    def classify_edges(
        self, starts: np.ndarray, ends: np.ndarray, step: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Edges starts[i]→ends[i] (each (m, d)) at Drake's interpolation (``max(1, ceil(|b − a| / step))``
        steps, both ends included), each configuration classified until one is proven colliding. Returns the
        edges' codes (m,) (UNKNOWN: some configurations are left to Drake and none is proven colliding), and
        for the UNKNOWN edges the configurations to ask Drake about: their edge indices (k,) and their
        fractions along the edge (k,)."""
        starts = np.ascontiguousarray(starts, dtype=float).reshape(-1, self.dim)
        ends = np.ascontiguousarray(ends, dtype=float).reshape(-1, self.dim)
        return _classify_model(starts, ends, float(step), False, self._model)

    @property
    def can_certify(self) -> bool:
        """Whether :meth:`certify_edges` can prove edges (the plant's motion bounds are known)."""
        return self._rates is not None

    def certify_edges(
        self, starts: np.ndarray, ends: np.ndarray, min_gap: float, max_steps: int = 200
    ) -> np.ndarray:
        """Codes (m,) for edges starts[i]→ends[i] (each (m, d)): :data:`FREE` where conservative advancement
        on the root spheres (and the pair tables) proves every body and pair clearer than its padding by more
        than ``min_gap`` (m) all along the edge, :data:`UNKNOWN` where it cannot (a clearance within
        ``min_gap``, or more than ``max_steps`` steps): Drake's certified walk decides those."""
        if self._rates is None:
            raise ValueError("certify_edges: this model has no motion bounds (see can_certify)")
        starts = np.ascontiguousarray(starts, dtype=float).reshape(-1, self.dim)
        ends = np.ascontiguousarray(ends, dtype=float).reshape(-1, self.dim)
        arrays = self._arrays()[:-6]  # the grid is not used: every obstacle bounds the clearance
        return _certified_edges(
            starts, ends, float(min_gap), int(max_steps), *arrays, self._rates, self._pair_rates
        )

    def _arrays(self) -> tuple:
        g = self._grid
        return (
            *self._kin,
            self._body_slot,
            self._nodes,
            self._kids,
            self._roots,
            self._root_start,
            self._bound,
            self._obs_type,
            self._obs_R,
            self._obs_p,
            self._obs_param,
            self._planes,
            self._plane_start,
            self._env_pad,
            self._pairs,
            self._pair_pad,
            *self._tables,
            *g,
        )


def _robot_covers(plant, inspector, robot_bodies: list, fit: SphereFit) -> tuple:
    """The sphere trees of the robot's bodies with collision geometry, in the bodies' frames: the nodes, the
    children, the roots and each body's first root, the bodies (indices) and their rows of the sphere
    table."""
    nodes, kids, roots, root_start, body_rows, table = [], [], [], [0], [], []
    for bidx in robot_bodies:
        body = plant.get_body(bidx)
        covers, hull_volume = [], 0.0
        for gid in plant.GetCollisionGeometriesForBody(body):
            shape = inspector.GetShape(gid)
            if isinstance(shape, HalfSpace):
                raise UnsupportedModel(f"robot body {body.name()}: a HalfSpace cannot be covered by spheres")
            try:
                cover = cover_shape(shape, fit)
            except ValueError as exc:
                raise UnsupportedModel(f"robot body {body.name()}: {exc}") from exc
            X_BG = inspector.GetPoseInFrame(gid)
            covers.append(cover.transformed(X_BG.rotation().matrix(), X_BG.translation()))
            hull_volume += _shape_volume(shape)
        if not covers:
            continue
        body_rows.append(int(bidx))
        leaves = 0
        for cover in covers:
            offset = sum(len(n) for n in nodes)
            nodes.append(cover.spheres)
            k = cover.children.copy()
            k[k[:, 1] > 0, 0] += offset
            kids.append(k)
            roots.extend(range(offset, offset + cover.roots))
            leaves += len(cover.leaves)
        root_start.append(len(roots))
        leaf_volume = sum(float(np.sum(4 / 3 * np.pi * c.leaves[:, 3] ** 3)) for c in covers)
        table.append((body.name(), root_start[-1] - root_start[-2], leaves, leaf_volume, hull_volume))
    return nodes, kids, roots, root_start, body_rows, table


def _kinematic_tree(plant) -> tuple[list[int], dict[int, int], KinematicTree]:
    """The plant's bodies parent before child (body indices), each one's slot in that order, and the tree's
    arrays."""
    inboard = {}
    for m in range(plant.num_model_instances()):
        for j in plant.GetJointIndices(ModelInstanceIndex(m)):
            joint = plant.get_joint(j)
            inboard[int(joint.child_body().index())] = joint
    depth = {0: 0}

    def depth_of(b: int) -> int:
        if b not in depth:
            if b not in inboard:
                raise UnsupportedModel(f"body {plant.get_body(BodyIndex(b)).name()}: no inboard joint")
            depth[b] = depth_of(int(inboard[b].parent_body().index())) + 1
        return depth[b]

    bodies = list(range(plant.num_bodies()))
    order = sorted(bodies, key=depth_of)
    slot = {b: k for k, b in enumerate(order)}
    n = len(order)
    parent = np.full(n, -1, dtype=np.int64)
    jtype = np.zeros(n, dtype=np.int64)
    qindex = np.zeros(n, dtype=np.int64)
    axis = np.zeros((n, 3))
    R_PF = np.tile(np.eye(3), (n, 1, 1))
    p_PF = np.zeros((n, 3))
    R_MC = np.tile(np.eye(3), (n, 1, 1))
    p_MC = np.zeros((n, 3))
    for k, b in enumerate(order):
        if b == 0:
            continue
        joint = inboard[b]
        parent[k] = slot[int(joint.parent_body().index())]
        X_PF = joint.frame_on_parent().GetFixedPoseInBodyFrame()
        X_MC = joint.frame_on_child().GetFixedPoseInBodyFrame().inverse()
        if isinstance(joint, WeldJoint):
            X_PF = X_PF @ joint.X_FM()
            jtype[k] = _WELD
        elif isinstance(joint, RevoluteJoint):
            jtype[k], axis[k] = _REVOLUTE, joint.revolute_axis()
            qindex[k] = joint.position_start()
        elif isinstance(joint, PrismaticJoint):
            jtype[k], axis[k] = _PRISMATIC, joint.translation_axis()
            qindex[k] = joint.position_start()
        else:
            raise UnsupportedModel(
                f"joint {joint.name()}: a {type(joint).__name__}; the compiled check supports "
                "revolute, prismatic and welded joints"
            )
        R_PF[k], p_PF[k] = X_PF.rotation().matrix(), X_PF.translation()
        R_MC[k], p_MC[k] = X_MC.rotation().matrix(), X_MC.translation()
    return order, slot, KinematicTree(parent, jtype, qindex, axis, R_PF, p_PF, R_MC, p_MC)


def _pair_tables(checker: SceneGraphCollisionChecker, bodies: list, inspector, pairs: np.ndarray):
    """Distance tables for the body pairs that only one or two joints move apart (the Panda's wrist: link5
    against link7 and the hand, which come within centimetres of each other everywhere, where spheres cannot
    tell), and the bodies' and pairs' motion bounds (None where the plant's are not known). Each table holds
    Drake's distance between the pair on a grid over those joints; the distance anywhere else is bounded
    through the pair's motion bounds (m per unit of each joint): |d(q) − d(g)| <= Σ_i L_i |q_i − g_i| at the
    nearest grid node g."""
    plant = checker.plant()
    n_pairs = len(pairs)
    table_joints = np.full((n_pairs, 2), -1, dtype=np.int64)
    table_rates = np.zeros((n_pairs, 2))
    table_lo = np.zeros((n_pairs, 2))
    table_step = np.ones((n_pairs, 2))
    table_start = np.zeros(n_pairs + 1, dtype=np.int64)
    rates = pair_rates = None  # motion bounds (m per unit of each joint) of the bodies and pairs
    values = []
    try:
        instance = checker.robot_model_instances()[0]
        lower, upper = plant.GetPositionLowerLimits(), plant.GetPositionUpperLimits()
        bounds = motion_bounds(plant, inspector, instance, lower, upper)
    except (ValueError, RuntimeError) as exc:
        logger.debug("no pair distance tables: %s", exc)
        return (
            PairTables(table_joints, table_rates, table_lo, table_step, table_start, np.zeros(0)),
            None,
            None,
        )
    row_of = {int(b): r for r, b in enumerate(bounds.bodies)}
    rows = [row_of.get(int(b.index())) for b in bodies]
    if all(r is not None for r in rows):
        rates = np.ascontiguousarray(bounds.rates[rows])
        pair_rates = np.array([bounds.pair_rates(rows[i], rows[j]) for i, j in pairs]).reshape(
            -1, plant.num_positions()
        )
    context = checker.MakeStandaloneModelContext()
    for e, (i, j) in enumerate(pairs):
        a, b = bodies[i], bodies[j]
        ra, rb = row_of.get(int(a.index())), row_of.get(int(b.index()))
        if ra is None or rb is None:
            table_start[e + 1] = table_start[e]
            continue
        pair = bounds.pair_rates(ra, rb)
        joints = np.flatnonzero(bounds.ancestors[ra] ^ bounds.ancestors[rb])
        if not 1 <= len(joints) <= 2 or not np.all(np.isfinite(lower[joints]) & np.isfinite(upper[joints])):
            table_start[e + 1] = table_start[e]
            continue
        table = _pair_table(checker, context, a, b, joints, lower, upper)
        k = len(joints)
        table_joints[e, :k] = joints
        table_rates[e, :k] = pair[joints]
        table_lo[e, :k] = lower[joints]
        table_step[e, :k] = (upper[joints] - lower[joints]) / (_TABLE_NODES - 1)
        values.append(table.ravel())
        table_start[e + 1] = table_start[e] + table.size
    table_values = np.concatenate(values) if values else np.zeros(0)
    tables = PairTables(table_joints, table_rates, table_lo, table_step, table_start, table_values)
    return tables, rates, pair_rates


_TABLE_NODES = 128
"""Grid nodes along each joint of a pair's distance table."""


def _pair_table(
    checker, context, a, b, joints: np.ndarray, lower: np.ndarray, upper: np.ndarray
) -> np.ndarray:
    """Drake's signed distance (m) between bodies a and b on the grid over ``joints``, the other joints at the
    middle of their limits: shape (_TABLE_NODES,) * len(joints), from the disk cache where it was made
    before."""
    plant = checker.plant()
    inspector = checker.model().scene_graph().model_inspector()
    ga, gb = plant.GetCollisionGeometriesForBody(a), plant.GetCollisionGeometriesForBody(b)
    q0 = np.where(np.isfinite(lower) & np.isfinite(upper), 0.5 * (lower + upper), 0.0)
    grids = [np.linspace(lower[j], upper[j], _TABLE_NODES) for j in joints]
    digest = hashlib.sha256(f"pair-table v1 {_TABLE_NODES} {list(joints)}".encode())
    for q in (q0, lower, upper):
        digest.update(np.asarray(q).tobytes())
    for body, geometries in ((a, ga), (b, gb)):
        X = plant.EvalBodyPoseInWorld(context.plant_context(), body)
        digest.update(X.GetAsMatrix4().tobytes())
        for g in geometries:
            digest.update(
                repr((inspector.GetShape(g), inspector.GetPoseInFrame(g).GetAsMatrix4().tobytes())).encode()
            )
    # the chain between the two bodies: sample poses at a few configurations
    rng = np.random.default_rng(0)
    for _ in range(3):
        q = q0.copy()
        q[joints] = rng.uniform(lower[joints], upper[joints])
        plant.SetPositions(context.plant_context(), q)
        digest.update(
            plant.CalcRelativeTransform(context.plant_context(), a.body_frame(), b.body_frame())
            .GetAsMatrix4()
            .round(12)
            .tobytes()
        )
    path = cache_dir() / "pair_tables" / f"{digest.hexdigest()[:24]}.npy"
    if path.is_file():
        try:
            return np.load(path)
        except (OSError, ValueError):
            logger.warning("pair table %s is unreadable; computing it again", path.name)
    shape = (_TABLE_NODES,) * len(joints)
    table = np.empty(shape)
    for index in np.ndindex(*shape):
        q = q0.copy()
        for axis_k, j in enumerate(joints):
            q[j] = grids[axis_k][index[axis_k]]
        plant.SetPositions(context.plant_context(), q)
        query = context.GetQueryObject()
        table[index] = min(
            query.ComputeSignedDistancePairClosestPoints(x, y).distance for x in ga for y in gb
        )
    try:
        atomic_write(path, lambda f: np.save(f, table))
    except OSError as exc:
        logger.debug("cannot cache pair table %s: %s", path, exc)
    return table


def _shape_volume(shape) -> float:
    if isinstance(shape, Sphere):
        return 4 / 3 * np.pi * shape.radius() ** 3
    if isinstance(shape, Box):
        return shape.width() * shape.depth() * shape.height()
    if isinstance(shape, Cylinder):
        return np.pi * shape.radius() ** 2 * shape.length()
    if isinstance(shape, Capsule):
        return np.pi * shape.radius() ** 2 * shape.length() + 4 / 3 * np.pi * shape.radius() ** 3
    if isinstance(shape, Ellipsoid):
        return 4 / 3 * np.pi * shape.a() * shape.b() * shape.c()
    if isinstance(shape, (Convex, Mesh)):
        return _hull_volume(shape)
    return 0.0


def _hull_volume(shape) -> float:
    from scipy.spatial import ConvexHull

    hull = shape.GetConvexHull()
    return float(ConvexHull(np.array([hull.vertex(i) for i in range(hull.num_vertices())])).volume)


def _bounding(s: np.ndarray) -> np.ndarray:
    """A ball (x, y, z, radius) around the outer spheres of rows ``s`` (k, >= 4)."""
    centre = 0.5 * (s[:, :3].min(axis=0) + s[:, :3].max(axis=0))
    radius = float(np.max(np.linalg.norm(s[:, :3] - centre, axis=1) + s[:, 3]))
    return np.r_[centre, radius + 1e-9]


def _obstacle_row(shape, X_WG, name: str) -> tuple[int, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    R, p = X_WG.rotation().matrix(), X_WG.translation()
    none = np.zeros((0, 4))
    if isinstance(shape, Sphere):
        return _SPHERE, R, p, np.array([shape.radius(), 0, 0, 0]), none
    if isinstance(shape, Box):
        return _BOX, R, p, np.array([shape.width() / 2, shape.depth() / 2, shape.height() / 2, 0]), none
    if isinstance(shape, Cylinder):
        return _CYLINDER, R, p, np.array([shape.radius(), shape.length() / 2, 0, 0]), none
    if isinstance(shape, Capsule):
        return _CAPSULE, R, p, np.array([shape.radius(), shape.length() / 2, 0, 0]), none
    if isinstance(shape, Ellipsoid):
        return _ELLIPSOID, R, p, np.array([shape.a(), shape.b(), shape.c(), 0]), none
    if isinstance(shape, HalfSpace):
        return _HALFSPACE, R, p, np.zeros(4), none
    if isinstance(shape, (Convex, Mesh)):
        hull = shape.GetConvexHull()
        vertices = np.array([hull.vertex(i) for i in range(hull.num_vertices())])
        from scipy.spatial import ConvexHull

        h = ConvexHull(vertices)
        planes = np.c_[h.equations[:, :3], -h.equations[:, 3]]
        radius = float(np.max(np.linalg.norm(vertices, axis=1)))
        return _CONVEX, R, p, np.array([radius, 0, 0, 0]), planes
    raise UnsupportedModel(
        f"obstacle {name}: a {type(shape).__name__}, which the compiled check does not know"
    )


def _obstacle_aabb(
    kind: int, R: np.ndarray, p: np.ndarray, param: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    if kind == _SPHERE:
        r = np.full(3, param[0])
    elif kind == _BOX or kind == _ELLIPSOID:
        r = np.abs(R) @ param[:3]
    elif kind in (_CYLINDER, _CAPSULE):
        axis = np.abs(R[:, 2]) * param[1]
        radial = param[0] * np.sqrt(np.maximum(0.0, 1.0 - R[:, 2] ** 2))
        r = axis + (radial if kind == _CYLINDER else np.full(3, param[0]))
    else:  # convex: its bounding radius
        r = np.full(3, param[0])
    return p - r, p + r


def _build_grid(kinds, Rs, ps, params, pad: float, body_radius: float):
    """A uniform grid over the finite obstacles' boxes (inflated by the largest padding), its cells about as
    wide as a body's bounding ball (a body then meets a few cells): (origin (3,), cell size, counts (3,), cell
    start offsets, obstacle indices, unbounded obstacles (half-spaces))."""
    finite = [i for i in range(len(kinds)) if kinds[i] != _HALFSPACE]
    unbounded = np.array([i for i in range(len(kinds)) if kinds[i] == _HALFSPACE], dtype=np.int64)
    if len(finite) <= _BRUTE_FORCE:
        # one cell holding every obstacle: a body meets each once, cheaper than walking cells
        return (
            np.full(3, -1e9),
            2e9,
            np.ones(3, dtype=np.int64),
            np.array([0, len(finite)], dtype=np.int64),
            np.array(finite, dtype=np.int64),
            unbounded,
        )
    if not finite:
        return (
            np.zeros(3),
            1.0,
            np.ones(3, dtype=np.int64),
            np.zeros(2, dtype=np.int64),
            np.zeros(0, dtype=np.int64),
            unbounded,
        )
    boxes = [_obstacle_aabb(kinds[i], Rs[i], ps[i], params[i]) for i in finite]
    lo = np.min([b[0] for b in boxes], axis=0) - pad - EPSILON
    hi = np.max([b[1] for b in boxes], axis=0) + pad + EPSILON
    size = max(float(np.max(hi - lo)) / _GRID_CELLS, body_radius, 1e-6)
    counts = np.maximum(1, np.ceil((hi - lo) / size)).astype(np.int64)
    cells: list[list[int]] = [[] for _ in range(int(counts.prod()))]
    for i, (blo, bhi) in zip(finite, boxes):
        a = np.clip(np.floor((blo - pad - EPSILON - lo) / size).astype(int), 0, counts - 1)
        b = np.clip(np.floor((bhi + pad + EPSILON - lo) / size).astype(int), 0, counts - 1)
        for x in range(a[0], b[0] + 1):
            for y in range(a[1], b[1] + 1):
                for z in range(a[2], b[2] + 1):
                    cells[(x * counts[1] + y) * counts[2] + z].append(i)
    start = np.cumsum([0] + [len(c) for c in cells]).astype(np.int64)
    items = np.array([i for c in cells for i in c], dtype=np.int64)
    return lo, size, counts, start, items, unbounded


# -----------------------------------------------------------------------------------------------------
# kernels


@numba.njit(cache=True, inline="always")
def _forward_kinematics(q, parent, jtype, qindex, axis, R_PF, p_PF, R_MC, p_MC, R, p):
    """World poses (R (n, 3, 3), p (n, 3), filled in) of the tree's bodies at ``q``: X_WC = X_WP X_PF X_FM(q)
    X_MC."""
    n = parent.shape[0]
    for i in range(3):
        for j in range(3):
            R[0, i, j] = 1.0 if i == j else 0.0
        p[0, i] = 0.0
    for k in range(1, n):
        a = parent[k]
        # X_WF = X_WP X_PF
        f00 = R[a, 0, 0] * R_PF[k, 0, 0] + R[a, 0, 1] * R_PF[k, 1, 0] + R[a, 0, 2] * R_PF[k, 2, 0]
        f01 = R[a, 0, 0] * R_PF[k, 0, 1] + R[a, 0, 1] * R_PF[k, 1, 1] + R[a, 0, 2] * R_PF[k, 2, 1]
        f02 = R[a, 0, 0] * R_PF[k, 0, 2] + R[a, 0, 1] * R_PF[k, 1, 2] + R[a, 0, 2] * R_PF[k, 2, 2]
        f10 = R[a, 1, 0] * R_PF[k, 0, 0] + R[a, 1, 1] * R_PF[k, 1, 0] + R[a, 1, 2] * R_PF[k, 2, 0]
        f11 = R[a, 1, 0] * R_PF[k, 0, 1] + R[a, 1, 1] * R_PF[k, 1, 1] + R[a, 1, 2] * R_PF[k, 2, 1]
        f12 = R[a, 1, 0] * R_PF[k, 0, 2] + R[a, 1, 1] * R_PF[k, 1, 2] + R[a, 1, 2] * R_PF[k, 2, 2]
        f20 = R[a, 2, 0] * R_PF[k, 0, 0] + R[a, 2, 1] * R_PF[k, 1, 0] + R[a, 2, 2] * R_PF[k, 2, 0]
        f21 = R[a, 2, 0] * R_PF[k, 0, 1] + R[a, 2, 1] * R_PF[k, 1, 1] + R[a, 2, 2] * R_PF[k, 2, 1]
        f22 = R[a, 2, 0] * R_PF[k, 0, 2] + R[a, 2, 1] * R_PF[k, 1, 2] + R[a, 2, 2] * R_PF[k, 2, 2]
        x0 = R[a, 0, 0] * p_PF[k, 0] + R[a, 0, 1] * p_PF[k, 1] + R[a, 0, 2] * p_PF[k, 2] + p[a, 0]
        x1 = R[a, 1, 0] * p_PF[k, 0] + R[a, 1, 1] * p_PF[k, 1] + R[a, 1, 2] * p_PF[k, 2] + p[a, 1]
        x2 = R[a, 2, 0] * p_PF[k, 0] + R[a, 2, 1] * p_PF[k, 1] + R[a, 2, 2] * p_PF[k, 2] + p[a, 2]
        # X_WM = X_WF X_FM(q)
        t = jtype[k]
        if t == 1:
            c, s = math.cos(q[qindex[k]]), math.sin(q[qindex[k]])
            ux, uy, uz = axis[k, 0], axis[k, 1], axis[k, 2]
            C = 1.0 - c
            r00, r01, r02 = c + ux * ux * C, ux * uy * C - uz * s, ux * uz * C + uy * s
            r10, r11, r12 = uy * ux * C + uz * s, c + uy * uy * C, uy * uz * C - ux * s
            r20, r21, r22 = uz * ux * C - uy * s, uz * uy * C + ux * s, c + uz * uz * C
            m00, m01, m02 = (
                f00 * r00 + f01 * r10 + f02 * r20,
                f00 * r01 + f01 * r11 + f02 * r21,
                f00 * r02 + f01 * r12 + f02 * r22,
            )
            m10, m11, m12 = (
                f10 * r00 + f11 * r10 + f12 * r20,
                f10 * r01 + f11 * r11 + f12 * r21,
                f10 * r02 + f11 * r12 + f12 * r22,
            )
            m20, m21, m22 = (
                f20 * r00 + f21 * r10 + f22 * r20,
                f20 * r01 + f21 * r11 + f22 * r21,
                f20 * r02 + f21 * r12 + f22 * r22,
            )
        else:
            m00, m01, m02, m10, m11, m12, m20, m21, m22 = f00, f01, f02, f10, f11, f12, f20, f21, f22
            if t == 2:
                d = q[qindex[k]]
                x0 += (f00 * axis[k, 0] + f01 * axis[k, 1] + f02 * axis[k, 2]) * d
                x1 += (f10 * axis[k, 0] + f11 * axis[k, 1] + f12 * axis[k, 2]) * d
                x2 += (f20 * axis[k, 0] + f21 * axis[k, 1] + f22 * axis[k, 2]) * d
        # X_WC = X_WM X_MC
        for j in range(3):
            R[k, 0, j] = m00 * R_MC[k, 0, j] + m01 * R_MC[k, 1, j] + m02 * R_MC[k, 2, j]
            R[k, 1, j] = m10 * R_MC[k, 0, j] + m11 * R_MC[k, 1, j] + m12 * R_MC[k, 2, j]
            R[k, 2, j] = m20 * R_MC[k, 0, j] + m21 * R_MC[k, 1, j] + m22 * R_MC[k, 2, j]
        p[k, 0] = m00 * p_MC[k, 0] + m01 * p_MC[k, 1] + m02 * p_MC[k, 2] + x0
        p[k, 1] = m10 * p_MC[k, 0] + m11 * p_MC[k, 1] + m12 * p_MC[k, 2] + x1
        p[k, 2] = m20 * p_MC[k, 0] + m21 * p_MC[k, 1] + m22 * p_MC[k, 2] + x2


@numba.njit(cache=True, inline="always")
def _distance_bounds(kind, R, p, param, planes, p0, p1, x, y, z):
    """(lower, upper) bounds on the signed distance (m) from point (x, y, z) to one obstacle."""
    # the point in the obstacle's frame
    dx, dy, dz = x - p[0], y - p[1], z - p[2]
    lx = R[0, 0] * dx + R[1, 0] * dy + R[2, 0] * dz
    ly = R[0, 1] * dx + R[1, 1] * dy + R[2, 1] * dz
    lz = R[0, 2] * dx + R[1, 2] * dy + R[2, 2] * dz
    if kind == 0:
        d = math.sqrt(lx * lx + ly * ly + lz * lz) - param[0]
        return d, d
    if kind == 1:
        qx, qy, qz = abs(lx) - param[0], abs(ly) - param[1], abs(lz) - param[2]
        ox, oy, oz = max(qx, 0.0), max(qy, 0.0), max(qz, 0.0)
        d = math.sqrt(ox * ox + oy * oy + oz * oz) + min(max(qx, max(qy, qz)), 0.0)
        return d, d
    if kind == 2:
        rho = math.sqrt(lx * lx + ly * ly)
        qr, qz = rho - param[0], abs(lz) - param[1]
        orr, oz = max(qr, 0.0), max(qz, 0.0)
        d = math.sqrt(orr * orr + oz * oz) + min(max(qr, qz), 0.0)
        return d, d
    if kind == 3:
        cz = min(max(lz, -param[1]), param[1])
        d = math.sqrt(lx * lx + ly * ly + (lz - cz) * (lz - cz)) - param[0]
        return d, d
    if kind == 4:
        a, b, c = param[0], param[1], param[2]
        s = math.sqrt((lx / a) ** 2 + (ly / b) ** 2 + (lz / c) ** 2)
        amin = min(a, min(b, c))
        amax = max(a, max(b, c))
        if s >= 1.0:
            return (s - 1.0) * amin, (s - 1.0) * amax
        return (s - 1.0) * amax, (s - 1.0) * amin
    if kind == 5:
        return lz, lz
    # convex hull: the largest face-plane distance, a lower bound outside and exact inside
    best = -1e300
    for k in range(p0, p1):
        v = planes[k, 0] * lx + planes[k, 1] * ly + planes[k, 2] * lz - planes[k, 3]
        if v > best:
            best = v
    if best < 0.0:
        return best, best
    return best, 1e300


_STACK = 1 << 10
"""Entries of a kernel's descent stack; a descent that would overflow it answers UNKNOWN (Drake decides)."""


@numba.njit(cache=True, inline="always")
def _to_world(R, p, k, x, y, z):
    return (
        R[k, 0, 0] * x + R[k, 0, 1] * y + R[k, 0, 2] * z + p[k, 0],
        R[k, 1, 0] * x + R[k, 1, 1] * y + R[k, 1, 2] * z + p[k, 1],
        R[k, 2, 0] * x + R[k, 2, 1] * y + R[k, 2, 2] * z + p[k, 2],
    )


@numba.njit(cache=True, inline="always")
def _body_obstacle(
    b, o, k, R, p, nodes, kids, roots, root_start, kinds, oR, op, oparam, planes, plane_start, pad, stack
):
    """Body b (its bodies' pose slot k) against obstacle o, down its sphere trees: 0 clear, 1 proven
    colliding, 2 unknown."""
    p0, p1 = plane_start[o], plane_start[o + 1]
    top = 0
    for r in range(root_start[b], root_start[b + 1]):
        stack[top] = roots[r]
        top += 1
    unknown = False
    while top > 0:
        top -= 1
        n = stack[top]
        x, y, z = _to_world(R, p, k, nodes[n, 0], nodes[n, 1], nodes[n, 2])
        lo, hi = _distance_bounds(kinds[o], oR[o], op[o], oparam[o], planes, p0, p1, x, y, z)
        if lo - nodes[n, 3] > pad + EPSILON:
            continue
        if nodes[n, 7] >= 0.0:
            x, y, z = _to_world(R, p, k, nodes[n, 4], nodes[n, 5], nodes[n, 6])
            lo, hi = _distance_bounds(kinds[o], oR[o], op[o], oparam[o], planes, p0, p1, x, y, z)
            gap = hi - nodes[n, 7]
            if gap < pad - EPSILON and (gap < -EPSILON or pad > 0.0):
                return 1
        count = kids[n, 1]
        if count == 0 or top + count > stack.shape[0]:
            unknown = True
            continue
        for c in range(kids[n, 0], kids[n, 0] + count):
            stack[top] = c
            top += 1
    return 2 if unknown else 0


@numba.njit(cache=True, inline="always")
def _body_pair(a, b, ka, kb, R, p, nodes, kids, roots, root_start, pad, stack):
    """Bodies a and b (pose slots ka, kb) against each other, down both sphere trees: 0 clear, 1 proven
    colliding, 2 unknown. ``stack`` holds node pairs, shape (S, 2)."""
    top = 0
    for r in range(root_start[a], root_start[a + 1]):
        for s in range(root_start[b], root_start[b + 1]):
            if top < stack.shape[0]:
                stack[top, 0] = roots[r]
                stack[top, 1] = roots[s]
                top += 1
            else:
                return 2
    unknown = False
    while top > 0:
        top -= 1
        m, n = stack[top, 0], stack[top, 1]
        ax, ay, az = _to_world(R, p, ka, nodes[m, 0], nodes[m, 1], nodes[m, 2])
        bx, by, bz = _to_world(R, p, kb, nodes[n, 0], nodes[n, 1], nodes[n, 2])
        d = math.sqrt((ax - bx) ** 2 + (ay - by) ** 2 + (az - bz) ** 2) - nodes[m, 3] - nodes[n, 3]
        if d > pad + EPSILON:
            continue
        if nodes[m, 7] >= 0.0 and nodes[n, 7] >= 0.0:
            ax, ay, az = _to_world(R, p, ka, nodes[m, 4], nodes[m, 5], nodes[m, 6])
            bx, by, bz = _to_world(R, p, kb, nodes[n, 4], nodes[n, 5], nodes[n, 6])
            d = math.sqrt((ax - bx) ** 2 + (ay - by) ** 2 + (az - bz) ** 2) - nodes[m, 7] - nodes[n, 7]
            if d < pad - EPSILON and (d < -EPSILON or pad > 0.0):
                return 1
        m_leaf, n_leaf = kids[m, 1] == 0, kids[n, 1] == 0
        if m_leaf and n_leaf:
            unknown = True
            continue
        split_m = n_leaf or (not m_leaf and nodes[m, 3] >= nodes[n, 3])
        node = m if split_m else n
        count = kids[node, 1]
        if top + count > stack.shape[0]:
            unknown = True
            continue
        for c in range(kids[node, 0], kids[node, 0] + count):
            stack[top, 0] = c if split_m else m
            stack[top, 1] = n if split_m else c
            top += 1
    return 2 if unknown else 0


@numba.njit(cache=True, inline="always")
def _table_distance(q, e, t_joints, t_rates, t_lo, t_step, t_start, t_values):
    """Pair e's table at ``q``: (Drake's distance d at the nearest grid node, slack), the pair's distance at
    ``q`` lying within d ± slack."""
    n = _TABLE_NODES
    index = 0
    slack = 0.0
    for k in range(2):
        j = t_joints[e, k]
        if j < 0:
            break
        g = int(round((q[j] - t_lo[e, k]) / t_step[e, k]))
        g = min(max(g, 0), n - 1)
        slack += t_rates[e, k] * abs(q[j] - (t_lo[e, k] + g * t_step[e, k]))
        index = index * n + g
    return t_values[t_start[e] + index], slack


@numba.njit(cache=True, inline="always")
def _table_answer(q, e, t_joints, t_rates, t_lo, t_step, t_start, t_values, pad):
    """Pair e by its distance table: 0 clear, 1 proven colliding, 2 unknown."""
    d, slack = _table_distance(q, e, t_joints, t_rates, t_lo, t_step, t_start, t_values)
    if d - slack > pad + EPSILON:
        return 0
    upper = d + slack
    if upper < pad - EPSILON and (upper < -EPSILON or pad > 0.0):
        return 1
    return 2


@numba.njit(cache=True)
def _edge_order(steps, out):
    """The configurations 0..steps of an edge in the order they are checked: both ends, then the odd multiples
    of ever smaller powers of two (a bisection), each once."""
    out[0] = 0
    out[1] = steps
    n = 2
    stride = 1
    while stride < steps:
        stride *= 2
    stride //= 2
    while stride >= 1:
        i = stride
        while i < steps:
            out[n] = i
            n += 1
            i += 2 * stride
        stride //= 2
    return n


@numba.njit(cache=True)
def _classify_edges(
    starts,
    ends,
    step,
    single,
    parent,
    jtype,
    qindex,
    axis,
    R_PF,
    p_PF,
    R_MC,
    p_MC,
    body_slot,
    nodes,
    kids,
    roots,
    root_start,
    bound,
    kinds,
    oR,
    op,
    oparam,
    planes,
    plane_start,
    env_pad,
    pairs,
    pair_pad,
    t_joints,
    t_rates,
    t_lo,
    t_step,
    t_start,
    t_values,
    g_lo,
    g_size,
    g_counts,
    g_start,
    g_items,
    unbounded,
):
    """Codes (m,) of edges starts[i]→ends[i] (each (m, d)) checked at Drake's interpolation, and the
    configurations left to Drake (edge index, fraction); ``single``: each row is one configuration instead."""
    m, d = starts.shape
    codes = np.empty(m, dtype=np.int8)
    R = np.empty((parent.shape[0], 3, 3))
    p = np.empty((parent.shape[0], 3))
    stamp = np.zeros(max(kinds.shape[0], 1), dtype=np.int64)
    stack = np.empty(_STACK, dtype=np.int64)
    pair_stack = np.empty((_STACK, 2), dtype=np.int64)
    stamp_id = 0
    q = np.empty(d)
    order = np.empty(64, dtype=np.int64)
    cap = 64
    pend_edge = np.empty(cap, dtype=np.int64)
    pend_t = np.empty(cap)
    n_pend = 0
    nb = body_slot.shape[0]
    n_obs = kinds.shape[0]
    for e in range(m):
        if single:
            steps = 0
            order[0] = 0
        else:
            length = 0.0
            for j in range(d):
                length += (ends[e, j] - starts[e, j]) ** 2
            steps = max(1, int(math.ceil(math.sqrt(length) / step)))
            if order.shape[0] < steps + 1:
                order = np.empty(2 * (steps + 1), dtype=np.int64)
            _edge_order(steps, order)
        first_pending = n_pend
        code = 0
        for c in range(steps + 1):
            t = order[c] / steps if steps > 0 else 0.0
            for j in range(d):
                q[j] = starts[e, j] + t * (ends[e, j] - starts[e, j])
            # ---- one configuration: FREE (0), COLLIDING (1) or UNKNOWN (2)
            _forward_kinematics(q, parent, jtype, qindex, axis, R_PF, p_PF, R_MC, p_MC, R, p)
            unknown = False
            proven = False
            for b in range(nb if n_obs > 0 else 0):
                k = body_slot[b]
                bx, by, bz = _to_world(R, p, k, bound[b, 0], bound[b, 1], bound[b, 2])
                reach = bound[b, 3] + EPSILON
                stamp_id += 1
                # candidate obstacles: the grid cells the body's bounding ball reaches, then the half-spaces
                ix0 = max(int(math.floor((bx - reach - g_lo[0]) / g_size)), 0)
                ix1 = min(int(math.floor((bx + reach - g_lo[0]) / g_size)), g_counts[0] - 1)
                iy0 = max(int(math.floor((by - reach - g_lo[1]) / g_size)), 0)
                iy1 = min(int(math.floor((by + reach - g_lo[1]) / g_size)), g_counts[1] - 1)
                iz0 = max(int(math.floor((bz - reach - g_lo[2]) / g_size)), 0)
                iz1 = min(int(math.floor((bz + reach - g_lo[2]) / g_size)), g_counts[2] - 1)
                n_cells = (ix1 - ix0 + 1) * (iy1 - iy0 + 1) * (iz1 - iz0 + 1)
                for ci in range(n_cells + (1 if unbounded.shape[0] > 0 else 0)):
                    if ci < n_cells:
                        iz = iz0 + ci % (iz1 - iz0 + 1)
                        iy = iy0 + (ci // (iz1 - iz0 + 1)) % (iy1 - iy0 + 1)
                        ix = ix0 + ci // ((iz1 - iz0 + 1) * (iy1 - iy0 + 1))
                        cell = (ix * g_counts[1] + iy) * g_counts[2] + iz
                        lo_item, hi_item = g_start[cell], g_start[cell + 1]
                    else:
                        lo_item, hi_item = 0, unbounded.shape[0]
                    for it in range(lo_item, hi_item):
                        o = g_items[it] if ci < n_cells else unbounded[it]
                        pad = env_pad[b, o]
                        if stamp[o] == stamp_id or pad == np.inf:
                            continue
                        stamp[o] = stamp_id
                        lo, hi = _distance_bounds(
                            kinds[o],
                            oR[o],
                            op[o],
                            oparam[o],
                            planes,
                            plane_start[o],
                            plane_start[o + 1],
                            bx,
                            by,
                            bz,
                        )
                        if lo - bound[b, 3] > pad + EPSILON:
                            continue
                        r = _body_obstacle(
                            b,
                            o,
                            k,
                            R,
                            p,
                            nodes,
                            kids,
                            roots,
                            root_start,
                            kinds,
                            oR,
                            op,
                            oparam,
                            planes,
                            plane_start,
                            pad,
                            stack,
                        )
                        if r == 1:
                            proven = True
                            break
                        if r == 2:
                            unknown = True
                    if proven:
                        break
                if proven:
                    break
            if not proven:
                for pe in range(pairs.shape[0]):
                    a, b = pairs[pe, 0], pairs[pe, 1]
                    ka, kb = body_slot[a], body_slot[b]
                    ax, ay, az = _to_world(R, p, ka, bound[a, 0], bound[a, 1], bound[a, 2])
                    bx, by, bz = _to_world(R, p, kb, bound[b, 0], bound[b, 1], bound[b, 2])
                    gap = (
                        math.sqrt((ax - bx) ** 2 + (ay - by) ** 2 + (az - bz) ** 2)
                        - bound[a, 3]
                        - bound[b, 3]
                    )
                    if gap > pair_pad[pe] + EPSILON:
                        continue
                    if t_start[pe + 1] > t_start[pe]:
                        r = _table_answer(
                            q, pe, t_joints, t_rates, t_lo, t_step, t_start, t_values, pair_pad[pe]
                        )
                        if r == 0:
                            continue
                        if r == 1:
                            proven = True
                            break
                    r = _body_pair(
                        a, b, ka, kb, R, p, nodes, kids, roots, root_start, pair_pad[pe], pair_stack
                    )
                    if r == 1:
                        proven = True
                        break
                    if r == 2:
                        unknown = True
            # ----
            if proven:
                code = 1
                break
            if unknown:
                code = 2
                if n_pend == cap:
                    cap *= 2
                    grown_e = np.empty(cap, dtype=np.int64)
                    grown_t = np.empty(cap)
                    grown_e[:n_pend] = pend_edge[:n_pend]
                    grown_t[:n_pend] = pend_t[:n_pend]
                    pend_edge, pend_t = grown_e, grown_t
                pend_edge[n_pend] = e
                pend_t[n_pend] = t
                n_pend += 1
        if code == 1:
            n_pend = first_pending
        codes[e] = code
    return codes, pend_edge[:n_pend].copy(), pend_t[:n_pend].copy()


@numba.njit(cache=True)
def _certified_edges(
    starts,
    ends,
    min_gap,
    max_steps,
    parent,
    jtype,
    qindex,
    axis,
    R_PF,
    p_PF,
    R_MC,
    p_MC,
    body_slot,
    nodes,
    kids,
    roots,
    root_start,
    bound,
    kinds,
    oR,
    op,
    oparam,
    planes,
    plane_start,
    env_pad,
    pairs,
    pair_pad,
    t_joints,
    t_rates,
    t_lo,
    t_step,
    t_start,
    t_values,
    rates,
    pair_rates,
):
    """Conservative advancement on the root spheres (and the pair tables), per edge (m,): 0 where the edge is
    proven free (every body and pair clearer than the padding by ``min_gap`` (m) all along it), 2 where a
    clearance came within ``min_gap`` or the walk took ``max_steps`` (Drake's certified walk decides)."""
    m, d = starts.shape
    nb = body_slot.shape[0]
    codes = np.zeros(m, dtype=np.int8)
    R = np.empty((parent.shape[0], 3, 3))
    p = np.empty((parent.shape[0], 3))
    q = np.empty(d)
    speed_b = np.empty(nb)
    speed_p = np.empty(pairs.shape[0])
    stack = np.empty(_STACK, dtype=np.int64)
    for e in range(m):
        for b in range(nb):
            speed_b[b] = 0.0
            for j in range(d):
                speed_b[b] += rates[b, j] * abs(ends[e, j] - starts[e, j])
        for pe in range(pairs.shape[0]):
            speed_p[pe] = 0.0
            for j in range(d):
                speed_p[pe] += pair_rates[pe, j] * abs(ends[e, j] - starts[e, j])
        t = 0.0
        code = 2
        for _ in range(max_steps):
            for j in range(d):
                q[j] = starts[e, j] + t * (ends[e, j] - starts[e, j])
            _forward_kinematics(q, parent, jtype, qindex, axis, R_PF, p_PF, R_MC, p_MC, R, p)
            advance = 1e300
            blocked = False
            for b in range(nb):
                k = body_slot[b]
                if speed_b[b] == 0.0:
                    # a body this edge does not move: clear all along if its sphere tree is clear at the start
                    if t == 0.0:
                        for o in range(kinds.shape[0]):
                            if (
                                env_pad[b, o] != np.inf
                                and _body_obstacle(
                                    b,
                                    o,
                                    k,
                                    R,
                                    p,
                                    nodes,
                                    kids,
                                    roots,
                                    root_start,
                                    kinds,
                                    oR,
                                    op,
                                    oparam,
                                    planes,
                                    plane_start,
                                    env_pad[b, o] + min_gap,
                                    stack,
                                )
                                != 0
                            ):
                                blocked = True
                                break
                    if blocked:
                        break
                    continue
                bx, by, bz = _to_world(R, p, k, bound[b, 0], bound[b, 1], bound[b, 2])
                clear = 1e300
                for o in range(kinds.shape[0]):
                    pad = env_pad[b, o]
                    if pad == np.inf:
                        continue
                    lo, hi = _distance_bounds(
                        kinds[o],
                        oR[o],
                        op[o],
                        oparam[o],
                        planes,
                        plane_start[o],
                        plane_start[o + 1],
                        bx,
                        by,
                        bz,
                    )
                    if lo - bound[b, 3] - pad >= clear:
                        continue
                    for r in range(root_start[b], root_start[b + 1]):
                        n = roots[r]
                        x, y, z = _to_world(R, p, k, nodes[n, 0], nodes[n, 1], nodes[n, 2])
                        lo, hi = _distance_bounds(
                            kinds[o],
                            oR[o],
                            op[o],
                            oparam[o],
                            planes,
                            plane_start[o],
                            plane_start[o + 1],
                            x,
                            y,
                            z,
                        )
                        clear = min(clear, lo - nodes[n, 3] - pad)
                if clear <= min_gap:
                    blocked = True
                    break
                if speed_b[b] > 0.0:
                    advance = min(advance, (clear - min_gap) / speed_b[b])
            if not blocked:
                for pe in range(pairs.shape[0]):
                    a, b = pairs[pe, 0], pairs[pe, 1]
                    pad = pair_pad[pe]
                    if t_start[pe + 1] > t_start[pe]:
                        distance, slack = _table_distance(
                            q, pe, t_joints, t_rates, t_lo, t_step, t_start, t_values
                        )
                        clear = distance - slack - pad
                    else:
                        ka, kb = body_slot[a], body_slot[b]
                        clear = 1e300
                        for r in range(root_start[a], root_start[a + 1]):
                            na = roots[r]
                            ax, ay, az = _to_world(R, p, ka, nodes[na, 0], nodes[na, 1], nodes[na, 2])
                            for s in range(root_start[b], root_start[b + 1]):
                                nn = roots[s]
                                bx, by, bz = _to_world(R, p, kb, nodes[nn, 0], nodes[nn, 1], nodes[nn, 2])
                                gap = math.sqrt((ax - bx) ** 2 + (ay - by) ** 2 + (az - bz) ** 2)
                                clear = min(clear, gap - nodes[na, 3] - nodes[nn, 3] - pad)
                    if clear <= min_gap:
                        blocked = True
                        break
                    if speed_p[pe] > 0.0:
                        advance = min(advance, (clear - min_gap) / speed_p[pe])
            if blocked:
                break
            if t >= 1.0:
                code = 0
                break
            t = min(1.0, t + advance)
        codes[e] = code
    return codes


# -----------------------------------------------------------------------------------------------------
# the model's arrays as one numba object


@structref.register
class _KernelModelType(nbtypes.StructRef):
    def preprocess_fields(self, fields):
        return tuple((name, nbtypes.unliteral(typ)) for name, typ in fields)


class _KernelModel(structref.StructRefProxy):
    """The arrays a kernel reads (:data:`_MODEL_FIELDS`), held by one numba object, so that a call from
    Python unboxes one argument instead of 35."""


structref.define_boxing(_KernelModelType, _KernelModel)

_TYPES = {
    "I1": (nbtypes.int64[::1], np.int64, 1),
    "I2": (nbtypes.int64[:, ::1], np.int64, 2),
    "F0": (nbtypes.float64, float, 0),
    "F1": (nbtypes.float64[::1], np.float64, 1),
    "F2": (nbtypes.float64[:, ::1], np.float64, 2),
    "F3": (nbtypes.float64[:, :, ::1], np.float64, 3),
}
_MODEL_FIELDS = (
    ("parent", "I1"),
    ("jtype", "I1"),
    ("qindex", "I1"),
    ("axis", "F2"),
    ("R_PF", "F3"),
    ("p_PF", "F2"),
    ("R_MC", "F3"),
    ("p_MC", "F2"),
    ("body_slot", "I1"),
    ("nodes", "F2"),
    ("kids", "I2"),
    ("roots", "I1"),
    ("root_start", "I1"),
    ("bound", "F2"),
    ("kinds", "I1"),
    ("oR", "F3"),
    ("op", "F2"),
    ("oparam", "F2"),
    ("planes", "F2"),
    ("plane_start", "I1"),
    ("env_pad", "F2"),
    ("pairs", "I2"),
    ("pair_pad", "F1"),
    ("t_joints", "I2"),
    ("t_rates", "F2"),
    ("t_lo", "F2"),
    ("t_step", "F2"),
    ("t_start", "I1"),
    ("t_values", "F1"),
    ("g_lo", "F1"),
    ("g_size", "F0"),
    ("g_counts", "I1"),
    ("g_start", "I1"),
    ("g_items", "I1"),
    ("unbounded", "I1"),
)
"""The kernels' model arrays in argument order: (name, kind), the kind a key of ``_TYPES``."""
_MODEL_TYPE = _KernelModelType([(name, _TYPES[kind][0]) for name, kind in _MODEL_FIELDS])


def _packed_model(arrays: tuple) -> _KernelModel:
    """``arrays`` (:meth:`SphereChecker._arrays`'s order) as one :class:`_KernelModel`."""
    if len(arrays) != len(_MODEL_FIELDS):
        raise ValueError(f"arrays: expected {len(_MODEL_FIELDS)} model arrays, got {len(arrays)}")
    values = []
    for (name, kind), a in zip(_MODEL_FIELDS, arrays):
        _, dtype, ndim = _TYPES[kind]
        if ndim == 0:
            values.append(float(a))
            continue
        a = np.ascontiguousarray(a, dtype=dtype)
        if a.ndim != ndim:
            raise ValueError(f"{name}: expected a {ndim}-d array, got shape {a.shape}")
        values.append(a)
    return _pack(*values)


@numba.njit(cache=True)
def _pack(
    parent,
    jtype,
    qindex,
    axis,
    R_PF,
    p_PF,
    R_MC,
    p_MC,
    body_slot,
    nodes,
    kids,
    roots,
    root_start,
    bound,
    kinds,
    oR,
    op,
    oparam,
    planes,
    plane_start,
    env_pad,
    pairs,
    pair_pad,
    t_joints,
    t_rates,
    t_lo,
    t_step,
    t_start,
    t_values,
    g_lo,
    g_size,
    g_counts,
    g_start,
    g_items,
    unbounded,
):
    m = structref.new(_MODEL_TYPE)
    m.parent = parent
    m.jtype = jtype
    m.qindex = qindex
    m.axis = axis
    m.R_PF = R_PF
    m.p_PF = p_PF
    m.R_MC = R_MC
    m.p_MC = p_MC
    m.body_slot = body_slot
    m.nodes = nodes
    m.kids = kids
    m.roots = roots
    m.root_start = root_start
    m.bound = bound
    m.kinds = kinds
    m.oR = oR
    m.op = op
    m.oparam = oparam
    m.planes = planes
    m.plane_start = plane_start
    m.env_pad = env_pad
    m.pairs = pairs
    m.pair_pad = pair_pad
    m.t_joints = t_joints
    m.t_rates = t_rates
    m.t_lo = t_lo
    m.t_step = t_step
    m.t_start = t_start
    m.t_values = t_values
    m.g_lo = g_lo
    m.g_size = g_size
    m.g_counts = g_counts
    m.g_start = g_start
    m.g_items = g_items
    m.unbounded = unbounded
    return m


@numba.njit(cache=True)
def _classify_model(starts, ends, step, single, m):
    """:func:`_classify_edges` on a packed model."""
    return _classify_edges(
        starts,
        ends,
        step,
        single,
        m.parent,
        m.jtype,
        m.qindex,
        m.axis,
        m.R_PF,
        m.p_PF,
        m.R_MC,
        m.p_MC,
        m.body_slot,
        m.nodes,
        m.kids,
        m.roots,
        m.root_start,
        m.bound,
        m.kinds,
        m.oR,
        m.op,
        m.oparam,
        m.planes,
        m.plane_start,
        m.env_pad,
        m.pairs,
        m.pair_pad,
        m.t_joints,
        m.t_rates,
        m.t_lo,
        m.t_step,
        m.t_start,
        m.t_values,
        m.g_lo,
        m.g_size,
        m.g_counts,
        m.g_start,
        m.g_items,
        m.unbounded,
    )


@numba.njit(cache=True)
def _config_code(q, m):
    """The code of one configuration ``q`` (d,) (contiguous)."""
    qs = q.reshape(1, q.shape[0])
    return _classify_model(qs, qs, 1.0, True, m)[0][0]


@numba.njit(cache=True)
def _edge_code(a, b, step, m):
    """The code of one edge a→b (each (d,), contiguous) at ``step``, and its configurations at Drake's
    interpolation (both ends included)."""
    starts, ends = a.reshape(1, a.shape[0]), b.reshape(1, b.shape[0])
    codes = _classify_model(starts, ends, step, False, m)[0]
    return codes[0], edge_configurations(starts, ends, step)


@numba.njit(cache=True)
def edge_configurations(starts, ends, step):
    """The configurations Drake's interpolation checks on the edges starts[i]→ends[i] (each (m, d)) at
    ``step``: ``max(1, ceil(|b − a| / step)) + 1`` an edge, summed."""
    total = 0
    for e in range(starts.shape[0]):
        length = 0.0
        for j in range(starts.shape[1]):
            length += (ends[e, j] - starts[e, j]) ** 2
        total += max(1, int(math.ceil(math.sqrt(length) / step))) + 1
    return total
