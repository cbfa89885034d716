"""Every planner by name: one record each, read by the command line, the benchmark and the docs.

``make_planner("bitstar", world)`` and ``make_planner("mnp", world, model="panda")`` make any of them the same
way; every planner then keeps the :class:`~mnp_drake.planning.Planner` contract (``plan(start, goal)`` on its
world, or ``plan(problem)``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the registry itself stays importable without Drake, OMPL or torch (for --help)
    from mnp_drake.planning import Planner


@dataclass(frozen=True)
class PlannerRecord:
    """One planner of the registry.

    Attributes:
        name: the registry name (``--planner NAME``, benchmark configs).
        label: the name in tables and plots.
        description: one line for ``--help`` and the README.
        optimizes: whether it keeps shortening its path until a time limit or cost threshold.
        learned: whether it needs a model (a shipped model name or a checkpoint): the learned planners and the
            network-free ablation, whose sampler is calibrated on a model's training data.
        threshold_factor: the benchmark stops an optimizing planner once its path is within this factor of
            MNP(RRT)'s on the same query (None: the benchmark's ``threshold_factor``).
        build: makes the planner: ``build(world, seed=..., time_limit=..., model=...)``.
    """

    name: str
    label: str
    description: str
    optimizes: bool
    learned: bool
    build: Callable[..., Planner]
    threshold_factor: float | None = None


def _ompl(class_name: str) -> Callable[..., Planner]:
    def build(world, *, seed: int, time_limit: float, model: str | None = None) -> Planner:
        from mnp_drake import ompl_planners

        if model is not None:
            raise ValueError(f"model: {class_name} is an OMPL planner and takes no model")
        return getattr(ompl_planners, class_name)(
            ompl_planners.OmplOptions(time_limit=time_limit, seed=seed), world=world
        )

    return build


def _learned(class_name: str, replanner: str) -> Callable[..., Planner]:
    def build(world, *, seed: int, time_limit: float, model: str | None = None) -> Planner:
        from mnp_drake import learned_planners
        from mnp_drake.models import recommended_options, recommended_planner_options

        if model is None:
            if world is None or not hasattr(world, "robot"):
                raise ValueError(
                    f"model: {class_name} needs a model (a shipped model name or a .pt checkpoint)"
                )
            model = world.robot.name
        cls = getattr(learned_planners, class_name)
        kind = {"MnpPlanner": "mnp", "MPNetPlanner": "mpnet", "UninformedPlanner": "uninformed"}[class_name]
        # the registry name fixes the repair; MNP and its ablation take the model's other recommended planner options
        planner_options = (
            {k: v for k, v in recommended_planner_options(model).items() if k != "replanner"}
            if kind != "mpnet"
            else {}
        )
        options = learned_planners.NeuralPlannerOptions(
            time_limit=time_limit, seed=seed, replanner=replanner, **planner_options
        )
        return cls.from_pretrained(model, world, recommended_options(model, options, kind))

    return build


PLANNERS: dict[str, PlannerRecord] = {
    r.name: r
    for r in (
        PlannerRecord(
            "mnp_origin",
            "MNP(Origin)",
            "MNP without replanning: bidirectional MDN steps, then PathSimplify",
            False,
            True,
            _learned("MnpPlanner", "none"),
        ),
        PlannerRecord(
            "mnp",
            "MNP(RRT)",
            "MNP, colliding segments replanned by OMPL's RRT (complete)",
            False,
            True,
            _learned("MnpPlanner", "rrt"),
        ),
        PlannerRecord(
            "mnp_rrtconnect",
            "MNP(RRTConnect)",
            "MNP, colliding segments replanned by RRT-Connect",
            False,
            True,
            _learned("MnpPlanner", "rrtconnect"),
        ),
        PlannerRecord(
            "mnp_lbkpiece",
            "MNP(LBKPIECE)",
            "MNP, colliding segments replanned by lazy bidirectional KPIECE",
            False,
            True,
            _learned("MnpPlanner", "lbkpiece"),
        ),
        PlannerRecord(
            "uninformed_origin",
            "Uninformed(Origin)",
            "the network-free ablation of MNP(Origin)",
            False,
            True,
            _learned("UninformedPlanner", "none"),
        ),
        PlannerRecord(
            "uninformed",
            "Uninformed(RRT)",
            "the network-free ablation of MNP(RRT)",
            False,
            True,
            _learned("UninformedPlanner", "rrt"),
        ),
        PlannerRecord(
            "uninformed_rrtconnect",
            "Uninformed(RRTConnect)",
            "the network-free ablation of MNP(RRTConnect)",
            False,
            True,
            _learned("UninformedPlanner", "rrtconnect"),
        ),
        PlannerRecord(
            "uninformed_lbkpiece",
            "Uninformed(LBKPIECE)",
            "the network-free ablation of MNP(LBKPIECE)",
            False,
            True,
            _learned("UninformedPlanner", "lbkpiece"),
        ),
        PlannerRecord(
            "mpnet_nr",
            "MPNet(NR)",
            "MPNet (re-implemented), neural replanning",
            False,
            True,
            _learned("MPNetPlanner", "neural"),
        ),
        PlannerRecord(
            "mpnet_hr",
            "MPNet(HR)",
            "MPNet (re-implemented), neural then RRT replanning",
            False,
            True,
            _learned("MPNetPlanner", "hybrid"),
        ),
        PlannerRecord(
            "informed_rrtstar", "IRRT*", "OMPL's Informed RRT*", True, False, _ompl("InformedRRTStar")
        ),
        PlannerRecord("bitstar", "BIT*", "OMPL's BIT*", True, False, _ompl("BITStar")),
        PlannerRecord(
            "bitstar_40",
            "BIT*(40%)",
            "BIT*, stopped within 40 % of MNP(RRT)'s length in the benchmark",
            True,
            False,
            _ompl("BITStar"),
            1.4,
        ),
        PlannerRecord(
            "bitstar_10",
            "BIT*(10%)",
            "BIT*, stopped within 10 % of MNP(RRT)'s length in the benchmark",
            True,
            False,
            _ompl("BITStar"),
            1.1,
        ),
        PlannerRecord("rrtstar", "RRT*", "OMPL's RRT*", True, False, _ompl("RRTStar")),
        PlannerRecord("rrtconnect", "RRT-Connect", "OMPL's RRT-Connect", False, False, _ompl("RRTConnect")),
        PlannerRecord("rrt", "RRT", "OMPL's RRT (the paper's replanner)", False, False, _ompl("RRT")),
        PlannerRecord("bkpiece", "BKPIECE", "OMPL's bidirectional KPIECE", False, False, _ompl("BKPIECE")),
        PlannerRecord(
            "lbkpiece", "LBKPIECE", "OMPL's lazy bidirectional KPIECE", False, False, _ompl("LBKPIECE")
        ),
    )
}
"""The registry, in the order tables list the planners."""


def planner_names() -> list[str]:
    """Every registry name, in table order."""
    return list(PLANNERS)


def planner_record(name: str) -> PlannerRecord:
    """The record of ``name``; ValueError listing the names otherwise."""
    if name not in PLANNERS:
        raise ValueError(f"planner: expected one of {', '.join(PLANNERS)}, got {name!r}")
    return PLANNERS[name]


def make_planner(
    name: str,
    world: object | None = None,
    *,
    model: str | None = None,
    seed: int = 0,
    time_limit: float = 1.0,
) -> Planner:
    """The planner ``name`` on ``world`` (a CollisionWorld, a caller's ``SceneGraphCollisionChecker``, or None
    to plan PlanningProblems); the learned ones load ``model`` (a shipped model name or a .pt path; default: the
    world's robot's shipped model). ``time_limit`` (s) is its default budget per query."""
    return planner_record(name).build(world, seed=seed, time_limit=time_limit, model=model)
