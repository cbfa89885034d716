"""mnp_drake: the Multimodal Neural Planner (mixture density networks) for Drake, with OMPL baselines."""

import os

# Drake's batch collision checks use OpenMP; spin-waiting threads make them many times slower when the machine
# has few free cores. Users who want another policy set the variable before importing mnp_drake.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

__version__ = "0.1.0"

# The public API, imported on first use so that `import mnp_drake` stays cheap (no Drake, OMPL or torch until
# a name that needs them is touched).
_PUBLIC = {
    "MnpPlanner": "mnp_drake.learned_planners",
    "MPNetPlanner": "mnp_drake.learned_planners",
    "UninformedPlanner": "mnp_drake.learned_planners",
    "UninformedSampler": "mnp_drake.models",
    "ModelProfile": "mnp_drake.models",
    "model_profile": "mnp_drake.models",
    "NeuralPlannerOptions": "mnp_drake.options",
    "StepOptions": "mnp_drake.options",
    "SamplingOptions": "mnp_drake.options",
    "RepairOptions": "mnp_drake.options",
    "Replanner": "mnp_drake.options",
    "pretrained_options": "mnp_drake.learned_planners",
    "OnlinePlanner": "mnp_drake.online",
    "Sampler": "mnp_drake.online",
    "BITStar": "mnp_drake.ompl_planners",
    "InformedRRTStar": "mnp_drake.ompl_planners",
    "RRTStar": "mnp_drake.ompl_planners",
    "RRTConnect": "mnp_drake.ompl_planners",
    "RRT": "mnp_drake.ompl_planners",
    "BKPIECE": "mnp_drake.ompl_planners",
    "LBKPIECE": "mnp_drake.ompl_planners",
    "OmplOptions": "mnp_drake.ompl_planners",
    "ConvergenceStop": "mnp_drake.ompl_planners",
    "Planner": "mnp_drake.planning",
    "PlanningProblem": "mnp_drake.planning",
    "PlanResult": "mnp_drake.planning",
    "PlanStatus": "mnp_drake.planning",
    "CollisionWorld": "mnp_drake.collision",
    "EdgeCheck": "mnp_drake.collision",
    "make_world": "mnp_drake.collision",
    "world_from_checker": "mnp_drake.collision",
    "RobotSpec": "mnp_drake.robot",
    "get_robot": "mnp_drake.robot",
    "robot_from_model": "mnp_drake.robot",
    "robot_from_plant": "mnp_drake.robot",
    "robot_reference": "mnp_drake.robot",
    "load_family": "mnp_drake.family_files",
    "SceneProblem": "mnp_drake.problems",
    "ProblemSet": "mnp_drake.problems",
    "make_scene": "mnp_drake.scenes",
    "load_problems": "mnp_drake.problems",
    "load_motionbenchmaker": "mnp_drake.problems",
    "make_planner": "mnp_drake.planners",
    "PLANNERS": "mnp_drake.planners",
    "simulate": "mnp_drake.simulation",
    "SimulationOptions": "mnp_drake.simulation",
    "smooth_trajectory": "mnp_drake.trajectory",
    "SmoothOptions": "mnp_drake.trajectory",
    "Collision": "mnp_drake.collision",
}

__all__ = ["__version__", *_PUBLIC]


def __getattr__(name: str):
    if name in _PUBLIC:
        import importlib

        return getattr(importlib.import_module(_PUBLIC[name]), name)
    raise AttributeError(f"module 'mnp_drake' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(__all__)
