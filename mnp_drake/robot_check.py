"""Try a robot as a new user would: load it, build its sphere model, plan among a few boxes with RRT-Connect
and with the network-free planner, time the path, simulate it headless and (optionally) replay it to HTML.

    from mnp_drake.robot_check import check_robot
    report = check_robot(get_robot(robot_reference("arm.urdf", base_frame="base_link")), seed=0)

The command ``mnp-drake check-robot --robot-model URDF ...`` prints the report.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mnp_drake.collision import CollisionWorld, make_world, obstacle_pose
from mnp_drake.learned_planners import NeuralPlannerOptions, UninformedPlanner, UninformedSampler
from mnp_drake.ompl_planners import OmplOptions, RRTConnect
from mnp_drake.robot import RobotSpec
from mnp_drake.scenes import Scene, box_obstacle
from mnp_drake.simulation import simulate
from mnp_drake.trajectory import TrajectoryOptions, timed_trajectory
from mnp_drake.visualization import body_positions


@dataclass(frozen=True)
class RobotCheck:
    """What :func:`check_robot` measured.

    Attributes:
        robot: the robot's name; joints: its planned joints; meshes: collision geometries that are meshes.
        spheres: leaf spheres of its sphere model (0: checked by Drake alone).
        boxes: obstacles placed; query: (start, goal) configurations.
        rrtconnect_time, uninformed_time: planning time (s), None where the planner failed.
        duration: the timed path's duration (s), at the largest of 1, 1/2, ... 1/16 of the acceleration limits
            whose simulated torques stay within the effort limits; tracking_error: the simulation's largest
            |q - q_des| (m or rad); torque_ratio: its largest |torque| / effort limit; collision_free: the
            simulated states re-checked.
    """

    robot: str
    joints: int
    meshes: int
    spheres: int
    boxes: int
    query: tuple[np.ndarray, np.ndarray]
    rrtconnect_time: float | None
    uninformed_time: float | None
    duration: float | None
    tracking_error: float | None
    torque_ratio: float | None
    collision_free: bool | None

    @property
    def planned(self) -> bool:
        return self.rrtconnect_time is not None and self.uninformed_time is not None

    def row(self) -> str:
        """One markdown table row: robot, joints, meshes, spheres, the two plan times, duration, tracking
        error."""

        def ms(t):
            return "failed" if t is None else f"{1e3 * t:,.0f} ms"

        err = "-" if self.tracking_error is None else f"{self.tracking_error:.2g}"
        dur = "-" if self.duration is None else f"{self.duration:.2f} s"
        torque = "-" if self.torque_ratio is None else f"{self.torque_ratio:.2f}"
        return (
            f"| {self.robot} | {self.joints} | {self.meshes} | {self.spheres} | {ms(self.rrtconnect_time)} | "
            f"{ms(self.uninformed_time)} | {dur} | {err} | {torque} | {self.collision_free} |"
        )


def boxes_around(world: CollisionWorld, rng: np.random.Generator, count: int = 4) -> Scene:
    """``count`` boxes in the robot's reach, each clear of the robot at a free home configuration (zero
    clipped into the limits, else the middle of the limits, else a random free one): clear of every leaf
    sphere of its sphere model by 1 cm, or, for a robot without one, by Drake's check of a world with the
    box."""
    spec = world.robot
    candidates = [
        np.clip(np.zeros(spec.dim), spec.lower_array, spec.upper_array),
        0.5 * (spec.lower_array + spec.upper_array),
    ]
    candidates += list(spec.sample_uniform(rng, 200))
    home = next((q for q in candidates if world.is_free(q)), candidates[0])
    plant, instance = world.plant, world.model_instance
    points = body_positions(plant, instance, home[None]).reshape(-1, 3)
    reach = max(0.3, float(np.max(np.linalg.norm(points - points[0], axis=1))))
    fast = world.sphere_checker()
    spheres = fast.world_spheres(home)[0] if fast is not None else None
    boxes = []
    for _ in range(200):
        if len(boxes) == count:
            break
        direction = rng.normal(size=3)
        direction[2] = abs(direction[2])
        p = points[0] + direction / np.linalg.norm(direction) * rng.uniform(0.45, 0.8) * reach
        size = tuple(rng.uniform(0.08, 0.2, 3) * reach)
        candidate = box_obstacle(f"box{len(boxes)}", tuple(p), size, float(rng.uniform(0, np.pi)))
        if spheres is not None:
            clear = _box_clear_of(candidate, spheres, 0.01)
        else:
            clear = make_world(spec, Scene((*boxes, candidate)), collision="drake").is_free(home)
        if clear:
            boxes.append(candidate)
    return Scene(tuple(boxes))


def _box_clear_of(box, spheres: np.ndarray, margin: float) -> bool:
    """Whether every sphere (rows x, y, z, r) is farther than ``margin`` (m) from the box obstacle."""

    X = obstacle_pose(box)
    local = (spheres[:, :3] - X.translation()) @ X.rotation().matrix()
    outside = np.maximum(np.abs(local) - 0.5 * np.asarray(box.size), 0.0)
    return bool(np.all(np.linalg.norm(outside, axis=1) > spheres[:, 3] + margin))


def _query(world: CollisionWorld, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """A free start and goal at most a fifth of the joint-limit box's diagonal apart (a typical arm motion,
    not a tour of every joint's range), the longest such pair whose straight line collides, else the
    longest."""
    spec = world.robot
    qs = spec.sample_uniform(rng, 600)
    free = qs[world.are_free(qs)]
    if len(free) < 2:
        raise ValueError(
            f"robot {spec.name}: fewer than 2 of 600 random configurations are free among the boxes"
        )
    limit = 0.2 * float(np.linalg.norm(spec.upper_array - spec.lower_array))
    best = None
    for a in free[:40]:
        for b in free[:120]:
            far = float(np.linalg.norm(b - a))
            if 0 < far <= limit:
                key = (not world.edge_is_free(a, b), far)
                if best is None or key > best[0]:
                    best = (key, a, b)
    if best is None:
        return free[0], free[1]
    return best[1], best[2]


def check_robot(
    spec: RobotSpec, *, seed: int = 0, time_limit: float = 10.0, html: str | Path | None = None
) -> RobotCheck:
    """Plan, time and simulate ``spec`` among a few seeded boxes (see the module docstring)."""
    rng = np.random.default_rng(seed)
    empty = make_world(spec)
    scene = boxes_around(empty, rng)
    world = make_world(spec, scene)
    fast = world.sphere_checker()
    inspector = world.diagram.scene_graph().model_inspector()
    from pydrake.geometry import Convex, Mesh

    meshes = sum(
        isinstance(inspector.GetShape(g), (Convex, Mesh))
        for b in world.plant.GetBodyIndices(world.model_instance)
        for g in world.plant.GetCollisionGeometriesForBody(world.plant.get_body(b))
    )
    start, goal = _query(world, rng)
    t = time.perf_counter()
    rrt = RRTConnect(OmplOptions(seed=seed, time_limit=time_limit), world=world).plan(start, goal)
    rrt_time = time.perf_counter() - t if rrt else None
    uninformed = UninformedPlanner(
        spec,
        UninformedSampler(step=0.1, sigma=0.05),
        NeuralPlannerOptions.from_fields(time_limit=time_limit, seed=seed, replanner="rrtconnect"),
        world=world,
    )
    t = time.perf_counter()
    free_planner = uninformed.plan(start, goal)
    free_time = time.perf_counter() - t if free_planner else None
    duration = error = ratio = free_sim = None
    if rrt:
        # a description's acceleration limits are often missing (the default is 10 rad/s²): slow the timing
        # down until the simulated torques stay within the effort limits, as a user tuning the robot's YAML
        # would
        for scale in (1.0, 0.5, 0.25, 0.125, 0.0625):
            trajectory = timed_trajectory(
                rrt.path,
                spec,
                TrajectoryOptions(velocity_scale=min(1.0, 2 * scale), acceleration_scale=scale),
            )
            report = simulate(world, trajectory, html=html, path=rrt.path)
            if report.max_torque_ratio <= 1.0:
                break
        duration, error, ratio, free_sim = (
            trajectory.end_time(),
            report.max_tracking_error,
            report.max_torque_ratio,
            report.collision_free,
        )
    return RobotCheck(
        spec.name,
        spec.dim,
        int(meshes),
        0 if fast is None else sum(r[2] for r in fast.table.rows),
        len(scene.obstacles),
        (start, goal),
        rrt_time,
        free_time,
        duration,
        error,
        ratio,
        free_sim,
    )
