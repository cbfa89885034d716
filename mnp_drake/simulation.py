"""Headless simulation of a robot tracking a timed trajectory in Drake, with a Meshcat HTML replay.

The plant (time step 1 ms, obstacles included, contact on) is driven by an ``InverseDynamicsController`` (PID
plus gravity and Coriolis compensation, on a robot-only plant) fed by one ``TrajectorySource`` that gives the
desired position, velocity and acceleration. The simulated states are logged and re-checked for collision with
the planning world's checker.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydrake.geometry import Meshcat, Rgba
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.analysis import Simulator
from pydrake.systems.controllers import InverseDynamicsController
from pydrake.systems.primitives import Demultiplexer, LogVectorOutput, TrajectorySource
from pydrake.trajectories import Trajectory

from mnp_drake.collision import CollisionWorld, add_robot_and_scene, recheck_world, scene_from_checker
from mnp_drake.files import atomic_write_text
from mnp_drake.visualization import (
    add_point_cloud,
    add_polyline,
    body_positions,
    build_visual_diagram,
    camera_view,
    densify,
    end_effector_positions,
    static_html,
)


@dataclass(frozen=True)
class SimulationOptions:
    """Tracking simulation options.

    Attributes:
        time_step: plant time step (s).
        kp, kd, ki: controller gains (1/s², 1/s, 1/s³), applied on top of inverse dynamics.
        settle_time: extra simulated time after the trajectory ends (s).
        log_period: state logging period (s).
    """

    time_step: float = 1e-3
    kp: float = 400.0
    kd: float = 40.0
    ki: float = 0.0
    settle_time: float = 0.2
    log_period: float = 5e-3


@dataclass
class SimulationReport:
    """What a tracking simulation measured.

    Attributes:
        max_tracking_error: largest |q(t) - q_des(t)| over joints and time (m or rad).
        max_torque_ratio: largest |τ_j| / effort limit_j over the run (1 means at the limit).
        max_torques: largest |τ_j| per joint (N·m or N), shape (d,).
        collision_free: whether every logged state was collision-free: by the unpadded geometry where the
            world was built from a scene, else by the planning checker.
        colliding_times: times (s) of the logged states in collision.
        final_error: |q(T) - q_goal| at the end (max over joints).
        sim_time: simulated seconds; wall_time: seconds it took.
        times, positions: the log, (M,) and (M, d).
    """

    max_tracking_error: float
    max_torque_ratio: float
    max_torques: np.ndarray
    collision_free: bool
    colliding_times: np.ndarray
    final_error: float
    sim_time: float
    wall_time: float
    times: np.ndarray
    positions: np.ndarray


def _robot_only_plant(world: CollisionWorld) -> MultibodyPlant:
    plant = MultibodyPlant(0.0)
    add_robot_and_scene(plant, world.robot, None, actuated=True)
    return plant


def simulate(
    world: CollisionWorld,
    trajectory: Trajectory,
    options: SimulationOptions = SimulationOptions(),
    *,
    html: str | Path | None = None,
    path: np.ndarray | None = None,
    point_cloud: np.ndarray | None = None,
) -> SimulationReport:
    """Simulate the robot of ``world`` tracking ``trajectory`` (q(t), at least C¹) among its obstacles.

    Args:
        world: robot, scene and the checker used to re-check the simulated states.
        trajectory: the timed trajectory, e.g. from :func:`mnp_drake.trajectory.timed_trajectory`.
        options: gains and time step.
        html: where to write a self-contained Meshcat replay (obstacles, cloud, planned path, motion).
        path: the planned waypoints, drawn as the tool's trace in the replay.
        point_cloud: drawn in the replay.
    """
    import time

    spec = world.robot
    d = spec.dim
    meshcat = Meshcat() if html is not None else None
    # a caller's own checker: its obstacles, rebuilt, so that the simulation and the replay meet them too
    scene = world.scene if world.scene is not None else scene_from_checker(world.checker)
    builder, plant, instance = build_visual_diagram(spec, scene, meshcat, time_step=options.time_step)
    control_plant = _robot_only_plant(world)
    controller = builder.AddSystem(
        InverseDynamicsController(
            control_plant, np.full(d, options.kp), np.full(d, options.ki), np.full(d, options.kd), True
        )
    )
    source = builder.AddSystem(TrajectorySource(trajectory, output_derivative_order=2))
    split = builder.AddSystem(Demultiplexer([2 * d, d]))
    builder.Connect(source.get_output_port(), split.get_input_port())
    builder.Connect(split.get_output_port(0), controller.get_input_port_desired_state())
    builder.Connect(split.get_output_port(1), controller.get_input_port_desired_acceleration())
    builder.Connect(plant.get_state_output_port(instance), controller.get_input_port_estimated_state())
    builder.Connect(controller.get_output_port_control(), plant.get_actuation_input_port(instance))
    state_log = LogVectorOutput(plant.get_state_output_port(instance), builder, options.log_period)
    torque_log = LogVectorOutput(controller.get_output_port_control(), builder, options.log_period)
    desired_log = LogVectorOutput(split.get_output_port(0), builder, options.log_period)
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    q0 = trajectory.value(trajectory.start_time()).ravel()
    plant.SetPositions(plant.GetMyMutableContextFromRoot(context), instance, q0)
    visualizer = None
    if meshcat is not None:
        from pydrake.geometry import MeshcatVisualizer

        visualizer = next(s for s in diagram.GetSystems() if isinstance(s, MeshcatVisualizer))
        visualizer.StartRecording(set_transforms_while_recording=False)
    end = trajectory.end_time() + options.settle_time
    wall = time.perf_counter()
    simulator.Initialize()
    simulator.AdvanceTo(end)
    wall = time.perf_counter() - wall
    states = state_log.FindLog(context)
    times = states.sample_times()
    q = states.data()[:d].T
    desired = desired_log.FindLog(context).data()[:d].T
    torques = np.abs(torque_log.FindLog(context).data().T)
    n = min(len(q), len(desired))
    # contact of the real geometry: the unpadded world where the scene is known (the padding is a planning
    # margin)
    contact_world = recheck_world(world, refine=1) if world.scene is not None else world
    free = contact_world.are_free(q)
    goal = trajectory.value(trajectory.end_time()).ravel()
    effort = np.asarray(spec.effort_limits)
    max_torques = torques.max(axis=0) if len(torques) else np.zeros(d)
    report = SimulationReport(
        max_tracking_error=float(np.abs(q[:n] - desired[:n]).max()),
        max_torque_ratio=float((max_torques / effort).max()),
        max_torques=max_torques,
        collision_free=bool(free.all()),
        colliding_times=times[~free],
        final_error=float(np.abs(q[-1] - goal).max()),
        sim_time=float(end),
        wall_time=float(wall),
        times=times,
        positions=q,
    )
    if meshcat is not None and visualizer is not None:
        visualizer.StopRecording()
        recording = visualizer.get_mutable_recording()
        recording.set_autoplay(True)
        recording.set_loop_mode(recording.LoopMode.kLoopRepeat)
        visualizer.PublishRecording()
        if point_cloud is not None and len(point_cloud):
            add_point_cloud(meshcat, point_cloud)
        if path is not None:
            add_polyline(meshcat, end_effector_positions(plant, instance, densify(path)), "planned_path")
            add_polyline(
                meshcat,
                end_effector_positions(plant, instance, q[:: max(1, len(q) // 400)]),
                "simulated_path",
                Rgba(0.1, 0.7, 0.2, 1.0),
            )
        camera = camera_view(world, body_positions(plant, instance, q[:: max(1, len(q) // 50)]))
        atomic_write_text(html, static_html(meshcat, camera))
    return report
