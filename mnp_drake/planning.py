"""Planning types shared by every planner: the problem, the result and its status, and the planner
contract."""

from __future__ import annotations

import abc
import enum
import functools
from dataclasses import dataclass, field

import numpy as np
from pydrake.trajectories import PiecewisePolynomial

from mnp_drake.collision import CollisionWorld, describe_pairs
from mnp_drake.paths import path_length
from mnp_drake.robot import RobotSpec
from mnp_drake.trajectory import (
    SmoothOptions,
    TrajectoryOptions,
    path_trajectory,
    smooth_trajectory,
    timed_trajectory,
)


class PlanStatus(enum.Enum):
    """How a planning call ended. Only ``SOLVED`` is truthy (see :meth:`PlanResult.__bool__`)."""

    SOLVED = "solved"
    START_IN_COLLISION = "start_in_collision"
    GOAL_IN_COLLISION = "goal_in_collision"
    TIMEOUT = "timeout"
    """No feasible path within the time limit."""
    INFEASIBLE_PATH = "infeasible_path"
    """The planner returned a path with a colliding edge and was not allowed to repair it (MNP(Origin),
    MPNet(NR))."""
    FAILED = "failed"
    """The planner gave up before the time limit (for example all its iterations were spent)."""


@dataclass(frozen=True)
class PlanningProblem:
    """A query for a robot among obstacles.

    Attributes:
        world: the robot, obstacles and collision checker.
        start, goal: configurations, shape (d,); validated against the robot's dimension and joint limits.
        point_cloud: optional obstacle cloud (N, 2|3) in metres, for learned planners; when None they sample
            one from the obstacle geometry.
    """

    world: CollisionWorld
    start: np.ndarray
    goal: np.ndarray
    point_cloud: np.ndarray | None = None

    def __post_init__(self) -> None:
        spec = self.world.robot
        object.__setattr__(self, "start", spec.validate_configuration(self.start, "start"))
        object.__setattr__(self, "goal", spec.validate_configuration(self.goal, "goal"))
        if self.point_cloud is not None:
            cloud = np.asarray(self.point_cloud, dtype=float)
            if cloud.ndim != 2 or cloud.shape[1] != spec.workspace_dim:
                raise ValueError(
                    f"point_cloud: expected shape (N, {spec.workspace_dim}) for {spec.name}, got "
                    f"{cloud.shape}"
                )
            if not np.all(np.isfinite(cloud)):
                raise ValueError("point_cloud: contains NaN or inf")
            object.__setattr__(self, "point_cloud", cloud)

    def endpoint_status(self) -> PlanStatus | None:
        """``START_IN_COLLISION`` / ``GOAL_IN_COLLISION`` when an end collides, else None."""
        if not self.world.is_free(self.start):
            return PlanStatus.START_IN_COLLISION
        if not self.world.is_free(self.goal):
            return PlanStatus.GOAL_IN_COLLISION
        return None

    def endpoint_failure(self, planner: str, stats: PlanStats, elapsed: float) -> PlanResult | None:
        """The result of a query whose start or goal collides, naming what collides; None when both are
        free."""
        stats.config_checks += 2
        status = self.endpoint_status()
        if status is None:
            return None
        which = "start" if status is PlanStatus.START_IN_COLLISION else "goal"
        q = self.start if which == "start" else self.goal
        try:
            pairs = self.world.colliding_pairs(q)
        except (
            RuntimeError,
            SystemExit,
        ):  # a distance query Drake cannot answer (two boxes touching exactly)
            pairs = []
        detail = describe_pairs(pairs[:3]) or "pairs not measurable"
        return PlanResult(
            status,
            None,
            elapsed,
            planner,
            stats=stats,
            message=f"{which} in collision: {detail}",
            world=self.world,
        )


@dataclass
class PlanStats:
    """Counters a planner fills in; times in seconds.

    Collision checks are counted the same way by every planner: ``config_checks`` single configurations (the
    query's ends, OMPL's state checks), ``edge_checks`` segments (each one call of the world's edge check,
    however many configurations or distance queries it makes inside). ``configurations`` counts what those
    checks cost Drake: every configuration they asked about, those interpolated along fixed-step edges
    included (:attr:`CollisionWorld.configurations_checked <mnp_drake.collision.CollisionWorld>`), and
    ``drake_configurations`` those of them Drake's checker answered (the rest the compiled sphere check
    decided).
    """

    network_calls: int = 0
    edge_checks: int = 0
    config_checks: int = 0
    configurations: int = 0
    drake_configurations: int = 0
    replanned_segments: int = 0
    network_time: float = 0.0
    collision_time: float = 0.0
    replan_time: float = 0.0
    time_to_first_solution: float | None = None
    time_to_threshold: float | None = None
    iterations: int | None = None
    steps: int = 0
    """Learned planners: bidirectional steps taken (each extends one tree)."""
    blocked_steps: int = 0
    """Learned planners: steps whose candidates all collided."""
    passes: int = 0
    """Learned planners: bidirectional passes made."""
    connected: bool | None = None
    """Learned planners: whether the last pass's two trees connected (None before a pass)."""
    shortcut_edge_checks: int = 0
    """Edge checks the shortcutting spent, its re-check included."""
    encoder_time: float | None = None
    """Learned planners: the encoder's time on the cloud (s), part of ``network_time``."""
    sampler_time: float = 0.0
    """A network-free sampler's time (s)."""
    cost_history: list[tuple[float, float]] = field(default_factory=list)
    """OMPL's optimizing planners: (seconds, raw path length) at each improvement."""
    converged_at: float | None = None
    """OMPL's planners with a convergence stop: when it stopped them (s)."""
    raw_length: float | None = None
    """OMPL's planners: the length of the path before simplification."""

    @property
    def collision_checks(self) -> int:
        """Edges and configurations checked, together."""
        return self.edge_checks + self.config_checks


@dataclass
class PlanResult:
    """What every planner returns.

    Attributes:
        status: how planning ended; the result is truthy only when ``status is PlanStatus.SOLVED``.
        path: waypoints (K, d) from start to goal; None when no path was found. For ``INFEASIBLE_PATH`` it
            holds the (colliding) path the planner produced.
        planning_time: wall-clock seconds of the call.
        planner: the planner's name, for tables.
        raw_path: the path before simplification, when the planner simplifies.
        stats: counters and time split.
        message: why a query could not be planned, where there is more to say than the status (for a start or
            goal in collision: the closest colliding pairs and their signed distances).
        world: the world it was planned in (its robot's limits time :attr:`trajectory`, its checks re-check
            the blends); None for a result made by hand.
    """

    status: PlanStatus
    path: np.ndarray | None
    planning_time: float
    planner: str
    raw_path: np.ndarray | None = None
    stats: PlanStats = field(default_factory=PlanStats)
    message: str = ""
    world: CollisionWorld | None = field(default=None, repr=False, compare=False)

    def __bool__(self) -> bool:
        return self.status is PlanStatus.SOLVED

    @functools.cached_property
    def trajectory(self) -> PiecewisePolynomial | None:
        """The path as the robot would run it: q(t), t in seconds from 0, a ``PiecewisePolynomial`` with its
        corners blended (each blend re-checked in the world), timed under the robot's velocity and
        acceleration limits, at rest at both ends (:meth:`smooth_trajectory` at its defaults, computed on
        first access, outside ``planning_time``). None without a path. :attr:`path_trajectory` is the path
        over arc length."""
        if self.path is None:
            return None
        if self.world is None:
            raise ValueError(
                "world: this result has no world to time its trajectory under; call "
                "smooth_trajectory(robot) or use path_trajectory"
            )
        return self.smooth_trajectory()

    @property
    def path_trajectory(self) -> PiecewisePolynomial | None:
        """The path as a ``PiecewisePolynomial`` over its arc length (untimed, a first-order hold through the
        waypoints), or None without a path."""
        return None if self.path is None else path_trajectory(self.path)

    def smooth_trajectory(
        self, robot: RobotSpec | None = None, world: CollisionWorld | None = None, options=None
    ) -> PiecewisePolynomial | None:
        """The path's corners blended (collision-checked against ``world``; default: the result's world) and
        timed under ``robot`` 's limits (default: the world's robot), at rest at both ends (see
        :func:`mnp_drake.trajectory.smooth_trajectory`); None without a path."""
        if self.path is None:
            return None
        world = self.world if world is None else world
        return smooth_trajectory(self.path, _robot_of(robot, world), world, options or SmoothOptions())[0]

    def timed_trajectory(self, robot: RobotSpec | None = None, options=None) -> PiecewisePolynomial | None:
        """The path timed under ``robot`` 's velocity and acceleration limits (default: the result's world's
        robot), stopping at each waypoint (see :func:`mnp_drake.trajectory.timed_trajectory`); None without a
        path."""
        if self.path is None:
            return None
        return timed_trajectory(self.path, _robot_of(robot, self.world), options or TrajectoryOptions())

    @property
    def length(self) -> float:
        """Path length in the configuration metric (Euclidean), NaN without a path."""
        return float("nan") if self.path is None else path_length(self.path)


def _robot_of(robot: RobotSpec | None, world: CollisionWorld | None) -> RobotSpec:
    """``robot``, or the world's robot where it is None; ValueError where neither is given."""
    if robot is not None:
        return robot
    if world is None:
        raise ValueError("robot: expected a RobotSpec (this result has no world to take it from)")
    return world.robot


class Planner(abc.ABC):
    """The contract every planner keeps (OMPL's, the learned ones, the network-free ablation).

    A planner is made with its options and, optionally, ``world=``: a
    :class:`~mnp_drake.collision.CollisionWorld` or a caller's own Drake ``SceneGraphCollisionChecker``; then
    ``plan(q_start, q_goal)`` plans there. Without a world, ``plan`` takes a :class:`PlanningProblem`.
    :func:`mnp_drake.planners.make_planner` makes any of them by its registry name.
    """

    name: str
    """The label results carry (``BIT*``, ``MNP(RRT)``, ...)."""
    optimizing: bool = False
    """Whether the planner keeps shortening its path until a time limit or cost threshold."""
    world: CollisionWorld | None

    @abc.abstractmethod
    def plan(
        self,
        problem: PlanningProblem | np.ndarray,
        goal: np.ndarray | None = None,
        *,
        time_limit: float | None = None,
        point_cloud: np.ndarray | None = None,
    ) -> PlanResult:
        """Plan ``problem`` (or ``start, goal`` on the planner's world) within ``time_limit`` seconds
        (default: the options'). ``point_cloud`` (N, 2|3), in metres, replaces the problem's cloud for
        planners that read one; the others plan on the collision checker alone."""

    @abc.abstractmethod
    def with_options(self, **changes: object) -> Planner:
        """The same planner, on the same world, with some options changed."""


def as_problem(
    world: CollisionWorld | None,
    problem_or_start: PlanningProblem | np.ndarray,
    goal: np.ndarray | None = None,
    point_cloud: np.ndarray | None = None,
) -> PlanningProblem:
    """The PlanningProblem of a ``plan`` call: given as is, or built from a start and goal on the planner's
    world."""
    if isinstance(problem_or_start, PlanningProblem):
        if goal is not None:
            raise ValueError("goal: give a PlanningProblem or a start and a goal, not both")
        return problem_or_start
    if world is None:
        raise ValueError(
            "problem: this planner has no world; pass a PlanningProblem, or make the planner with world=..."
        )
    if goal is None:
        raise ValueError("goal: expected a goal configuration after the start")
    return PlanningProblem(world, problem_or_start, goal, point_cloud)


def validate_time_limit(time_limit: float | None, default: float) -> float:
    """A positive finite time limit in seconds, or ValueError naming ``time_limit``."""
    t = default if time_limit is None else float(time_limit)
    if not np.isfinite(t) or t <= 0:
        raise ValueError(f"time_limit: expected a positive number of seconds, got {time_limit!r}")
    return t
