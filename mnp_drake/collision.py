"""A robot among obstacles in Drake: RobotDiagram + SceneGraphCollisionChecker.

Every collision query in the project goes through :class:`CollisionWorld`, which wraps Drake's
``SceneGraphCollisionChecker``. By default a compiled sphere model of the robot answers first
(:mod:`mnp_drake.fastcheck`) and Drake decides whatever it cannot prove, so the answers are Drake's; batch
calls (many configurations or edges in one call) are the fast path.
"""

from __future__ import annotations

import enum
import logging
from dataclasses import dataclass, field

import numpy as np
from pydrake.common import Parallelism
from pydrake.common.eigen_geometry import Quaternion
from pydrake.geometry import Box, Capsule, Cylinder, Role, Sphere
from pydrake.math import RigidTransform
from pydrake.multibody.plant import CoulombFriction, MultibodyPlant
from pydrake.multibody.tree import ModelInstanceIndex
from pydrake.planning import (
    CollisionCheckerParams,
    RobotDiagram,
    RobotDiagramBuilder,
    SceneGraphCollisionChecker,
)

from mnp_drake.certified import MIN_GAP, CertifiedEdgeChecker
from mnp_drake.fastcheck import (
    COLLIDING,
    FREE,
    UNKNOWN,
    SphereChecker,
    UnsupportedModel,
    edge_configurations,
)
from mnp_drake.robot import RobotSpec, get_robot, robot_from_plant
from mnp_drake.scenes import Obstacle, Scene, ShapeKind

logger = logging.getLogger(__name__)


def drake_shape(obstacle: Obstacle) -> Box | Sphere | Cylinder | Capsule:
    """The pydrake.geometry shape of an obstacle."""
    s = obstacle.size
    if obstacle.kind is ShapeKind.BOX:
        return Box(*s)
    if obstacle.kind is ShapeKind.SPHERE:
        return Sphere(s[0])
    if obstacle.kind is ShapeKind.CYLINDER:
        return Cylinder(s[0], s[1])
    return Capsule(s[0], s[1])


def obstacle_pose(obstacle: Obstacle) -> RigidTransform:
    """X_WO, the obstacle's pose in the world."""
    return RigidTransform(Quaternion(np.asarray(obstacle.quaternion)), np.asarray(obstacle.position))


def add_obstacles(plant: MultibodyPlant, scene: Scene) -> None:
    """Register every obstacle of ``scene`` as collision and visual geometry fixed to the world body."""
    world = plant.world_body()
    friction = CoulombFriction(0.9, 0.8)
    for ob in scene.obstacles:
        shape, X = drake_shape(ob), obstacle_pose(ob)
        plant.RegisterCollisionGeometry(world, X, shape, f"obstacle::{ob.name}", friction)
        plant.RegisterVisualGeometry(
            world, X, shape, f"obstacle::{ob.name}", np.array([0.55, 0.45, 0.35, 1.0])
        )


def add_robot_and_scene(
    plant: MultibodyPlant, spec: RobotSpec, scene: Scene | None, *, actuated: bool = False
) -> ModelInstanceIndex:
    """Add the robot (:meth:`RobotSpec.add_to_plant`) and the scene's obstacles to ``plant`` and finalize it;
    every diagram of a robot among obstacles (the checker's, the camera's, the simulator's, the replay's) is
    built by this. Returns the robot's model instance."""
    instance = spec.add_to_plant(plant, actuated=actuated)
    if scene is not None:
        add_obstacles(plant, scene)
    plant.Finalize()
    return instance


def apply_collision_filters(
    checker: SceneGraphCollisionChecker, spec: RobotSpec, instance: ModelInstanceIndex
) -> None:
    """Filter the body pairs that ``spec.collision_filters`` names."""
    plant = checker.plant()
    for a, b in spec.collision_filters:
        checker.SetCollisionFilteredBetween(
            plant.GetBodyByName(a, instance), plant.GetBodyByName(b, instance), True
        )


class Collision(str, enum.Enum):
    """Which collision check answers a world's queries."""

    SPHERES = "spheres"
    """The robot's sphere model against the scene's exact shapes in compiled batches
    (:mod:`mnp_drake.fastcheck`), Drake's checker wherever the spheres cannot prove the answer: Drake's
    answers at compiled speed where there is clearance."""
    DRAKE = "drake"
    """Drake's ``SceneGraphCollisionChecker`` for every query: the reference."""


class EdgeCheck(str, enum.Enum):
    """How a world checks that a segment between two configurations is free."""

    FIXED_STEP = "fixed_step"
    """Drake's ``CheckEdgeCollisionFree``: configurations at the edge step, each against the padded geometry;
    the padding is meant to cover the motion between two of them (not a strict bound)."""
    CERTIFIED = "certified"
    """Conservative advancement on Drake's distance queries (:mod:`mnp_drake.certified`): no motion between
    checks is left unchecked; the padding is only the safety margin."""


@dataclass
class CollisionWorld:
    """A robot in a scene: the Drake diagram, the collision checker, and the robot's spec.

    Attributes:
        robot: the robot spec (limits, edge step).
        scene: the obstacles (None when the diagram came from the caller).
        diagram: the ``RobotDiagram`` (MultibodyPlant + SceneGraph).
        checker: the ``SceneGraphCollisionChecker``; every collision query uses it.
        model_instance: the robot's model instance in the plant.
        edge_check: how segments are checked (every planner's edges go through :meth:`edge_is_free` and
            :meth:`edges_are_free`); with ``CERTIFIED`` the checker's padding is the safety margin.
        collision: which check answers (:class:`Collision`); with ``SPHERES`` a model the compiled check
            cannot represent (:class:`~mnp_drake.fastcheck.UnsupportedModel`) is checked by Drake alone, with
            a log line.
        configurations_checked: a running count of the configurations the world's checks have asked about:
            one per configuration check, and per fixed-step edge ``ceil(length / edge_step) + 1`` (length in
            the Euclidean configuration metric, Drake's default; at most, since a check stops at the first
            colliding configuration). Certified edge checks are not counted. Planners report their share as
            ``PlanStats.configurations``: an edge's cost grows with its length, which the edge count hides.
        drake_configurations: of those, the configurations Drake's checker was asked about (all of them with
            ``collision="drake"``; with spheres, those the sphere model could not decide).
    """

    robot: RobotSpec
    scene: Scene | None
    diagram: RobotDiagram
    checker: SceneGraphCollisionChecker
    model_instance: ModelInstanceIndex
    edge_check: EdgeCheck = EdgeCheck.FIXED_STEP
    collision: Collision = Collision.SPHERES
    configurations_checked: int = field(default=0, repr=False, compare=False)
    drake_configurations: int = field(default=0, repr=False, compare=False)
    _certified: object = field(default=None, repr=False, compare=False)
    _fast: object = field(default=None, repr=False, compare=False)

    def __post_init__(self) -> None:
        self.collision = Collision(self.collision)
        # built (and its kernels loaded) with the world, so that no planner's clock pays for it
        self.sphere_checker()
        lower = np.ascontiguousarray(self.robot.lower_array, dtype=float)[None]
        edge_configurations(lower, lower, 1.0)

    def sphere_checker(self):
        """The world's :class:`~mnp_drake.fastcheck.SphereChecker` (made on first use), or None where the
        world checks with Drake alone."""
        if self.collision is not Collision.SPHERES:
            return None
        if self._fast is None:
            try:
                if not _linear_metric(self.checker, self.robot):
                    raise UnsupportedModel(
                        "the checker measures or interpolates configurations in its own way"
                    )
                self._fast = SphereChecker(self.checker)
                q = np.ascontiguousarray(self.robot.lower_array, dtype=float)
                self._fast.classify(q[None])  # the kernels compiled (or loaded) here, off every clock
                self._fast.config_code(q)
                self._fast.edge_code(q, q, 1.0)
            except UnsupportedModel as exc:
                logger.info("collision checks by Drake alone: %s", exc)
                self.collision = Collision.DRAKE
                return None
        return self._fast

    def certified_checker(self):
        """The world's :class:`~mnp_drake.certified.CertifiedEdgeChecker` (made on first use)."""
        if self._certified is None:
            self._certified = CertifiedEdgeChecker(
                self.checker, self.model_instance, self.robot.lower_array, self.robot.upper_array
            )
        return self._certified

    @property
    def plant(self) -> MultibodyPlant:
        return self.diagram.plant()

    def is_free(self, q: np.ndarray) -> bool:
        """Whether configuration ``q`` (d,) is collision-free."""
        fast = self._fast if self.collision is Collision.SPHERES else None
        if fast is None:
            return bool(self.are_free(np.asarray(q, dtype=float)[None])[0])
        q = self._one(q, "q")
        self.configurations_checked += 1
        code = fast.config_code(q)
        if code == UNKNOWN:
            self.drake_configurations += 1
            return bool(self.checker.CheckConfigCollisionFree(q))
        return code == FREE

    def _one(self, q: np.ndarray, name: str) -> np.ndarray:
        """``q`` as a contiguous float64 (d,) array; a ValueError naming ``name`` if it is not d long."""
        q = np.ascontiguousarray(q, dtype=float)
        if q.shape != (self.robot.dim,):
            raise ValueError(f"{name}: expected a configuration of shape ({self.robot.dim},), got {q.shape}")
        return q

    def are_free(self, qs: np.ndarray) -> np.ndarray:
        """Collision-free flags, shape (n,) bool, for configurations ``qs`` (n, d), in one batch."""
        qs = np.asarray(qs, dtype=float).reshape(-1, self.robot.dim)
        if len(qs) == 0:
            return np.zeros(0, dtype=bool)
        self.configurations_checked += len(qs)
        fast = self.sphere_checker()
        if fast is None:
            return self._drake_free(qs)
        codes = fast.classify(qs)
        free = codes == FREE
        unknown = np.flatnonzero(codes == UNKNOWN)
        if unknown.size:
            free[unknown] = self._drake_free(qs[unknown])
        return free

    def _drake_free(self, qs: np.ndarray) -> np.ndarray:
        self.drake_configurations += len(qs)
        if len(qs) == 1:
            return np.array([self.checker.CheckConfigCollisionFree(qs[0])], dtype=bool)
        return np.asarray(
            self.checker.CheckConfigsCollisionFree(list(qs), parallelize=len(qs) > 16), dtype=bool
        )

    def edge_is_free(self, a: np.ndarray, b: np.ndarray) -> bool:
        """Whether the straight segment a→b (and both ends) is free, by the world's ``edge_check``."""
        fast = self._fast if self.collision is Collision.SPHERES else None
        if fast is None or self.edge_check is EdgeCheck.CERTIFIED:
            a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
            return bool(self.edges_are_free(a[None], b[None])[0])
        a, b = self._one(a, "a"), self._one(b, "b")
        code, configurations = fast.edge_code(a, b, self.edge_step_size())
        if code == UNKNOWN:  # the batch path asks Drake about the configurations the spheres left
            return bool(self.edges_are_free(a[None], b[None])[0])
        self.configurations_checked += configurations
        return code == FREE

    def edges_are_free(self, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
        """Flags (n,) bool for the edges starts[i]→ends[i] (each (n, d)), in one batch. Fixed-step edges are
        Drake's ``CheckEdgeCollisionFree``: every configuration at the edge step, both ends included."""
        starts, ends = np.asarray(starts, dtype=float), np.asarray(ends, dtype=float)
        if len(starts) == 0:
            return np.zeros(0, dtype=bool)
        if self.edge_check is EdgeCheck.CERTIFIED:
            return self._certified_free(starts, ends)
        self._count_edges(starts, ends)
        fast = self.sphere_checker()
        if fast is None:
            self.drake_configurations += self._edge_configurations(starts, ends)
            if len(starts) == 1:
                return np.array([self.checker.CheckEdgeCollisionFree(starts[0], ends[0])], dtype=bool)
            pairs = list(zip(starts, ends))
            return np.asarray(
                self.checker.CheckEdgesCollisionFree(pairs, parallelize=len(pairs) > 16), dtype=bool
            )
        codes, edge, t = fast.classify_edges(starts, ends, self.edge_step_size())
        free = codes == FREE
        if edge.size:
            qs = starts[edge] + t[:, None] * (ends[edge] - starts[edge])
            answers = self._drake_free(qs)
            unknown = codes == UNKNOWN
            blocked = np.zeros(len(starts), dtype=bool)
            np.logical_or.at(blocked, edge, ~answers)
            free[unknown] = ~blocked[unknown]
        return free

    def _certified_free(self, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
        """Certified edges: proven free by the sphere model's conservative advancement where it can, by
        Drake's certified walk (:mod:`mnp_drake.certified`) for the rest."""

        fast = self.sphere_checker()
        free = np.zeros(len(starts), dtype=bool)
        todo = np.arange(len(starts))
        if fast is not None and fast.can_certify:
            free = fast.certify_edges(starts, ends, 2 * MIN_GAP) == FREE
            todo = np.flatnonzero(~free)
            if todo.size:  # a configuration proven colliding at the fixed step settles an edge too
                codes, _, _ = fast.classify_edges(starts[todo], ends[todo], self.edge_step_size())
                todo = todo[codes != COLLIDING]
        certified = self.certified_checker() if todo.size else None
        for i in todo:
            free[i] = certified.edge_is_free(starts[i], ends[i])
        return free

    def _count_edges(self, starts: np.ndarray, ends: np.ndarray) -> None:
        self.configurations_checked += self._edge_configurations(starts, ends)

    def _edge_configurations(self, starts: np.ndarray, ends: np.ndarray) -> int:
        starts, ends = (np.ascontiguousarray(a, dtype=float) for a in (starts, ends))
        return edge_configurations(starts, ends, self.edge_step_size())

    def edge_step_size(self) -> float:
        return float(self.checker.edge_step_size())

    def colliding_pairs(self, q: np.ndarray, padding: float | None = None) -> list[tuple[str, str, float]]:
        """The checked pairs closer than their padding at configuration ``q`` (d,), closest first: (robot
        body, other body or obstacle, signed distance in m). What makes the checker call ``q`` in collision.
        ``padding`` (m) overrides the checker's largest padding."""
        plant, checker = self.plant, self.checker
        limit = checker.GetLargestPadding() if padding is None else float(padding)
        context = checker.MakeStandaloneModelContext()
        plant.SetPositions(context.plant_context(), np.asarray(q, dtype=float))
        query = context.GetQueryObject()
        inspector = query.inspector()
        out: dict[tuple[str, str], float] = {}
        for pair in query.ComputeSignedDistancePairwiseClosestPoints(max(limit, 0.0)):
            a, b = (plant.GetBodyFromFrameId(inspector.GetFrameId(g)) for g in (pair.id_A, pair.id_B))
            if checker.IsCollisionFilteredBetween(a, b):
                continue
            pad = limit if padding is not None else checker.GetPaddingBetween(a, b)
            if pair.distance >= pad:
                continue

            def name(body, g):
                return body.name() if checker.IsPartOfRobot(body) else inspector.GetName(g).split("::")[-1]

            first, second = (a, pair.id_A), (b, pair.id_B)
            if not checker.IsPartOfRobot(a):
                first, second = second, first
            key = (name(*first), name(*second))
            out[key] = min(out.get(key, np.inf), float(pair.distance))
        return [(k[0], k[1], d) for k, d in sorted(out.items(), key=lambda kv: kv[1])]


_SCENE_KINDS = {
    Box: (ShapeKind.BOX, lambda s: (s.width(), s.depth(), s.height())),
    Sphere: (ShapeKind.SPHERE, lambda s: (s.radius(),)),
    Cylinder: (ShapeKind.CYLINDER, lambda s: (s.radius(), s.length())),
    Capsule: (ShapeKind.CAPSULE, lambda s: (s.radius(), s.length())),
}
"""The Drake shapes a Scene can hold: their ShapeKind and size (the inverse of :func:`drake_shape`)."""


def scene_from_checker(checker: SceneGraphCollisionChecker) -> Scene:
    """The obstacles of a caller's checker as a :class:`~mnp_drake.scenes.Scene`: every proximity geometry of
    a body that is not the robot's, at its pose, where it is a box, sphere, cylinder or capsule (what a
    simulation or replay rebuilds; other shapes are left out, with a log line)."""
    plant = checker.plant()
    context = checker.MakeStandaloneModelContext().plant_context()
    inspector = checker.model().scene_graph().model_inspector()
    obstacles, skipped = [], []
    for gid in inspector.GetAllGeometryIds(Role.kProximity):
        body = plant.GetBodyFromFrameId(inspector.GetFrameId(gid))
        if body is None or checker.IsPartOfRobot(body):
            continue
        shape = inspector.GetShape(gid)
        X = plant.EvalBodyPoseInWorld(context, body) @ inspector.GetPoseInFrame(gid)
        if type(shape) not in _SCENE_KINDS:
            skipped.append(f"{inspector.GetName(gid)} ({type(shape).__name__})")
            continue
        kind, size = _SCENE_KINDS[type(shape)]
        q = X.rotation().ToQuaternion()
        obstacles.append(
            Obstacle(
                kind,
                size(shape),
                tuple(X.translation()),
                (q.w(), q.x(), q.y(), q.z()),
                f"{len(obstacles)}_{inspector.GetName(gid).split('::')[-1]}",
            )
        )
    if skipped:
        logger.info("obstacles left out of the rebuilt scene: %s", ", ".join(skipped))
    return Scene(tuple(obstacles))


def _linear_metric(checker: SceneGraphCollisionChecker, robot: RobotSpec) -> bool:
    """Whether the checker measures configurations by the Euclidean norm and interpolates them linearly (its
    defaults), as the compiled edge check does."""
    rng = np.random.default_rng(0)
    a, b = robot.sample_uniform(rng, 2)
    distance = checker.ComputeConfigurationDistance(a, b)
    middle = checker.InterpolateBetweenConfigurations(a, b, 0.3)
    return bool(
        np.isclose(distance, np.linalg.norm(b - a), rtol=1e-9, atol=1e-12)
        and np.allclose(middle, a + 0.3 * (b - a), rtol=1e-9, atol=1e-12)
    )


def describe_pairs(pairs: list[tuple[str, str, float]]) -> str:
    """``colliding_pairs`` as text: ``panda_hand-shelf (-3.2 mm), ...``."""
    return ", ".join(f"{a}-{b} ({1e3 * d:+.1f} mm)" for a, b, d in pairs)


def make_world(
    robot: RobotSpec | str,
    scene: Scene | None = None,
    *,
    edge_step_size: float | None = None,
    env_collision_padding: float | None = None,
    self_collision_padding: float | None = None,
    parallelism: int | None = None,
    edge_check: EdgeCheck | str = EdgeCheck.FIXED_STEP,
    safety_margin: float = 0.0,
    collision: Collision | str = Collision.SPHERES,
) -> CollisionWorld:
    """Build the Drake model of ``robot`` among ``scene`` 's obstacles and its collision checker.

    Args:
        robot: a spec or a robot name.
        scene: obstacles; None for an empty world.
        edge_step_size: overrides the spec's edge step (configuration units).
        env_collision_padding, self_collision_padding: override the spec's paddings (m).
        parallelism: threads for batch checks (default: all cores).
        edge_check: ``fixed_step`` (Drake's edge check at the edge step, padded) or ``certified``
            (conservative advancement; the paddings become ``safety_margin``).
        safety_margin: certified checks only: the clearance (m) below which a body counts as colliding.
        collision: ``spheres`` (the compiled sphere check, Drake where it cannot decide; the default) or
            ``drake`` (Drake's checker for every query, the reference).
    """
    spec = get_robot(robot) if isinstance(robot, str) else robot
    builder = RobotDiagramBuilder(time_step=0.0)
    instance = add_robot_and_scene(builder.plant(), spec, scene)
    diagram = builder.Build()
    edge_check = EdgeCheck(edge_check)
    if edge_check is EdgeCheck.CERTIFIED:
        if safety_margin < 0:
            raise ValueError(f"safety_margin: expected metres >= 0, got {safety_margin}")
        env_collision_padding = self_collision_padding = safety_margin
    world = world_from_diagram(
        spec,
        diagram,
        [instance],
        scene=scene,
        edge_step_size=edge_step_size,
        env_collision_padding=env_collision_padding,
        self_collision_padding=self_collision_padding,
        parallelism=parallelism,
        collision=collision,
    )
    world.edge_check = edge_check
    return world


def recheck_world(
    world: CollisionWorld, refine: int = 4, collision: Collision | str | None = None
) -> CollisionWorld:
    """The same robot and scene with no padding and an edge step ``refine`` times finer: what a plan is
    re-checked against (by ``collision``, default the world's). The spec's padding covers the motion between
    two checked configurations, so a path that is free in ``world`` is free here too."""
    if world.scene is None:
        raise ValueError("world: recheck_world needs the world's scene (build it with make_world)")
    return make_world(
        world.robot,
        world.scene,
        edge_step_size=world.edge_step_size() / refine,
        env_collision_padding=0.0,
        self_collision_padding=0.0,
        collision=world.collision if collision is None else collision,
    )


def world_from_diagram(
    spec: RobotSpec,
    diagram: RobotDiagram,
    robot_instances: list[ModelInstanceIndex],
    *,
    scene: Scene | None = None,
    edge_step_size: float | None = None,
    env_collision_padding: float | None = None,
    self_collision_padding: float | None = None,
    parallelism: int | None = None,
    collision: Collision | str = Collision.SPHERES,
) -> CollisionWorld:
    """Wrap a caller's own ``RobotDiagram`` (holding our robot model and any obstacles) in a
    CollisionWorld."""
    plant = diagram.plant()
    if plant.num_positions() != spec.dim:
        raise ValueError(
            f"diagram: plant has {plant.num_positions()} positions, but robot {spec.name} expects {spec.dim}"
        )
    params = CollisionCheckerParams()
    params.model = diagram
    params.robot_model_instances = robot_instances
    params.edge_step_size = edge_step_size if edge_step_size is not None else spec.edge_step_size
    params.env_collision_padding = (
        spec.env_collision_padding if env_collision_padding is None else env_collision_padding
    )
    params.self_collision_padding = (
        spec.self_collision_padding if self_collision_padding is None else self_collision_padding
    )
    params.implicit_context_parallelism = Parallelism(parallelism) if parallelism else Parallelism.Max()
    checker = SceneGraphCollisionChecker(params)
    apply_collision_filters(checker, spec, robot_instances[0])
    return CollisionWorld(
        spec, scene, checker.model(), checker, robot_instances[0], collision=Collision(collision)
    )


def world_from_checker(
    spec: RobotSpec | None,
    checker: SceneGraphCollisionChecker,
    collision: Collision | str = Collision.SPHERES,
) -> CollisionWorld:
    """Wrap a caller's own ``SceneGraphCollisionChecker`` (its plant holding the robot and any obstacles).
    With ``spec`` (our model of the robot) its collision filters are applied; with None the robot is read from
    the checker's plant (its first robot model instance: joint names and limits, as
    :func:`mnp_drake.robot.robot_from_plant`). With ``collision="spheres"`` (the default) the checker's robot
    and scene get the compiled sphere check, and the checker decides what the spheres cannot."""
    plant = checker.plant()
    instance = checker.robot_model_instances()[0]
    if spec is None:
        spec = robot_from_plant(
            plant,
            checker.model().scene_graph().model_inspector(),
            instance,
            {"edge_step_size": checker.edge_step_size()},
        )
    if plant.num_positions() != spec.dim:
        welded = (
            "; add the robot with RobotSpec.add_to_plant, which welds "
            f"{', '.join(n for n, _ in spec.welded_joints)}"
            if spec.welded_joints
            else ""
        )
        raise ValueError(
            f"checker: plant has {plant.num_positions()} positions, but robot {spec.name} expects "
            f"{spec.dim}{welded}"
        )
    apply_collision_filters(checker, spec, instance)
    return CollisionWorld(spec, None, checker.model(), checker, instance, collision=Collision(collision))


def as_world(
    target: CollisionWorld | SceneGraphCollisionChecker | None, spec: RobotSpec | None = None
) -> CollisionWorld | None:
    """What a planner's ``world=`` accepts, as a CollisionWorld: a world as it is, a caller's Drake checker
    wrapped (:func:`world_from_checker` with ``spec``), None as None; ValueError for anything else."""
    if target is None or isinstance(target, CollisionWorld):
        return target
    if isinstance(target, SceneGraphCollisionChecker):
        return world_from_checker(spec, target)
    raise ValueError(
        f"world: expected a CollisionWorld or a SceneGraphCollisionChecker, got {type(target).__name__}"
    )
