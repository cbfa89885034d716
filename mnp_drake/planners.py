"""Every planner by name, for the command line and the benchmark: OMPL's and the learned ones."""

from __future__ import annotations

from mnp_drake.ompl_planners import OMPL_PLANNERS, OmplOptions

LEARNED_PLANNERS: dict[str, tuple[str, str]] = {
    "mnp": ("MnpPlanner", "rrt"),
    "mnp_origin": ("MnpPlanner", "none"),
    "mnp_rrtconnect": ("MnpPlanner", "rrtconnect"),
    "mpnet_nr": ("MPNetPlanner", "neural"),
    "mpnet_hr": ("MPNetPlanner", "hybrid"),
    "uninformed": ("UninformedPlanner", "rrt"),
    "uninformed_origin": ("UninformedPlanner", "none"),
}
"""Names of the learned planners: (class in mnp_drake.learned_planners, replanner)."""


def planner_names() -> list[str]:
    return sorted(OMPL_PLANNERS) + sorted(LEARNED_PLANNERS)


def make_planner(name: str, *, seed: int = 0, time_limit: float = 1.0, model: str | None = None, robot: str | None = None, world=None):
    """A planner by name; learned ones load ``model`` (a shipped model name or a .pt path; default: the
    robot's shipped model). ``world`` makes a planner that plans ``plan(start, goal)`` there."""
    if name in OMPL_PLANNERS:
        return OMPL_PLANNERS[name](OmplOptions(time_limit=time_limit, seed=seed), world=world)
    if name in LEARNED_PLANNERS:
        from mnp_drake import learned_planners

        cls_name, replanner = LEARNED_PLANNERS[name]
        cls = getattr(learned_planners, cls_name)
        if model is None and robot is None:
            raise ValueError(f"model: the learned planner {name!r} needs a model or a robot name")
        options = learned_planners.NeuralPlannerOptions(time_limit=time_limit, seed=seed, replanner=replanner)
        kind = {"MnpPlanner": "mnp", "MPNetPlanner": "mpnet", "UninformedPlanner": "uninformed"}[cls_name]
        options = learned_planners.recommended_options(model or robot, options, kind)
        return cls.from_pretrained(model or robot, world, options)
    raise ValueError(f"planner: expected one of {', '.join(planner_names())}, got {name!r}")
