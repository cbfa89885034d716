"""MnpPlanner inside a plain Drake script: the script builds its own RobotDiagram (our Panda model and its own
obstacles) and its own SceneGraphCollisionChecker; the planner takes the checker, reads a point cloud off the
obstacle geometry, and returns a result whose trajectory is a PiecewisePolynomial q(t), timed under the
Panda's limits; it is simulated headless among the script's own obstacles and replayed to HTML.

    python examples/plan_in_drake.py [REPLAY.html]
"""

from __future__ import annotations

import sys

import numpy as np
from pydrake.geometry import Box
from pydrake.math import RigidTransform
from pydrake.multibody.plant import CoulombFriction
from pydrake.planning import RobotDiagramBuilder, SceneGraphCollisionChecker

from mnp_drake import MnpPlanner, get_robot, simulate


def main(replay: str = "plan_in_drake.html") -> None:
    builder = RobotDiagramBuilder(time_step=0.0)
    plant = builder.plant()
    panda = get_robot("panda").add_to_plant(builder.plant())  # our URDF, fingers welded at their opening
    for name, xyz, size in (
        ("table", (0.5, 0.0, -0.02), (1.2, 1.4, 0.04)),
        ("crate", (0.55, 0.0, 0.2), (0.15, 0.3, 0.4)),
    ):
        shape = Box(*size)
        X = RigidTransform(np.array(xyz))
        plant.RegisterCollisionGeometry(plant.world_body(), X, shape, name, CoulombFriction(0.5, 0.5))
        plant.RegisterVisualGeometry(plant.world_body(), X, shape, name, np.array([0.6, 0.5, 0.4, 1.0]))
    plant.Finalize()
    checker = SceneGraphCollisionChecker(
        model=builder.Build(),
        robot_model_instances=[panda],
        edge_step_size=0.01,
        env_collision_padding=0.005,
        self_collision_padding=0.0,
    )

    planner = MnpPlanner.from_pretrained("panda_cubes", checker)
    start = np.array([-0.9, 0.6, 0.0, -1.6, 0.0, 2.2, 0.785])
    goal = np.array([0.9, 0.6, 0.0, -1.6, 0.0, 2.2, 0.785])
    print("straight line free:", checker.CheckEdgeCollisionFree(start, goal))
    result = planner.plan(start, goal)
    print(
        f"status: {result.status.name}, planning time: {result.planning_time * 1e3:.1f} ms, "
        f"length: {result.length:.3f} rad, waypoints: {len(result.path)}"
    )
    print(
        f"network calls: {result.stats.network_calls}, collision checks: {result.stats.collision_checks}, "
        f"replanned segments: {result.stats.replanned_segments}"
    )
    trajectory = result.trajectory  # q(t) in seconds: corners blended and re-checked, timed under the limits
    samples = np.linspace(trajectory.start_time(), trajectory.end_time(), 2000)
    free = all(checker.CheckConfigCollisionFree(trajectory.value(t).ravel()) for t in samples)
    print(f"trajectory: {type(trajectory).__name__}, 2000 samples re-checked free: {free}")
    stop = result.timed_trajectory()
    print(
        f"trajectory: {trajectory.end_time():.2f} s under the Panda's limits ({stop.end_time():.2f} s "
        "stopping at every waypoint)"
    )
    report = simulate(result.world, trajectory, html=replay, path=result.path)
    print(
        f"simulated among the script's obstacles: tracking error {report.max_tracking_error:.1e} rad, "
        f"collision-free {report.collision_free}; replay: {replay}"
    )


if __name__ == "__main__":
    main(*sys.argv[1:])
