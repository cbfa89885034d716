"""Every planner by name: one record each, read by the command line, the benchmark and the docs.

``make_planner("bitstar", world)`` and ``make_planner("mnp", world, model="panda")`` make any of them the same
way; every planner then keeps the :class:`~mnp_drake.planning.Planner` contract (``plan(start, goal)`` on its
world, or ``plan(problem)``).
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the registry itself stays importable without Drake, OMPL or torch (for --help)
    from mnp_drake.planning import Planner


@dataclass(frozen=True)
class PlannerRecord:
    """One planner of the registry.

    Attributes:
        name: the registry name (``--planner NAME``, benchmark and data configs).
        label: the name in tables and plots.
        description: one line for ``--help`` and the README.
        optimizes: whether it keeps shortening its path until a time limit or cost threshold.
        class_name: the planner class, in :mod:`mnp_drake.ompl_planners` for OMPL's planners and
            :mod:`mnp_drake.learned_planners` for the learned ones (imported when the planner is made, so that
            the registry loads without Drake, OMPL or torch).
        replanner: the learned planners' repair (a :class:`~mnp_drake.options.Replanner` value); None for
        OMPL's. threshold_factor: the benchmark stops an optimizing planner once its path is within this
        factor of
            MNP(RRT)'s on the same query (None: the benchmark's ``threshold_factor``).
    """

    name: str
    label: str
    description: str
    optimizes: bool
    class_name: str
    replanner: str | None = None
    threshold_factor: float | None = None

    @property
    def learned(self) -> bool:
        """Whether it needs a model (a shipped model name or a checkpoint): the learned planners and the
        network-free ablation, whose Gaussian is fitted to a model's training data."""
        return self.replanner is not None

    def planner_class(self) -> type[Planner]:
        """The planner class (importing its module)."""
        module = "learned_planners" if self.learned else "ompl_planners"
        return getattr(importlib.import_module(f"mnp_drake.{module}"), self.class_name)

    def build(
        self, world: object | None, *, seed: int, time_limit: float, model: str | None = None
    ) -> Planner:
        """The planner on ``world`` (see :func:`make_planner`)."""
        cls = self.planner_class()
        if not self.learned:
            from mnp_drake.ompl_planners import OmplOptions

            if model is not None:
                raise ValueError(f"model: {self.label} is an OMPL planner and takes no model")
            return cls(OmplOptions(time_limit=time_limit, seed=seed), world=world)
        from mnp_drake.learned_planners import pretrained_options

        if model is None:
            if world is None or not hasattr(world, "robot"):
                raise ValueError(
                    f"model: {self.label} needs a model (a shipped model name or a .pt checkpoint)"
                )
            model = world.robot.name
        # the registry name fixes the repair; the rest is the model's profile for the class's kind
        options = pretrained_options(
            model, cls.kind, time_limit=time_limit, seed=seed, replanner=self.replanner
        )
        return cls.from_pretrained(model, world, options)


PLANNERS: dict[str, PlannerRecord] = {
    r.name: r
    for r in (
        PlannerRecord(
            "mnp_origin",
            "MNP(Origin)",
            "MNP without replanning: bidirectional MDN steps, then PathSimplify",
            False,
            "MnpPlanner",
            "none",
        ),
        PlannerRecord(
            "mnp",
            "MNP(RRT)",
            "MNP, colliding segments replanned by OMPL's RRT (complete)",
            False,
            "MnpPlanner",
            "rrt",
        ),
        PlannerRecord(
            "mnp_rrtconnect",
            "MNP(RRTConnect)",
            "MNP, colliding segments replanned by RRT-Connect",
            False,
            "MnpPlanner",
            "rrtconnect",
        ),
        PlannerRecord(
            "mnp_lbkpiece",
            "MNP(LBKPIECE)",
            "MNP, colliding segments replanned by lazy bidirectional KPIECE",
            False,
            "MnpPlanner",
            "lbkpiece",
        ),
        PlannerRecord(
            "uninformed_origin",
            "Uninformed(Origin)",
            "the network-free ablation of MNP(Origin)",
            False,
            "UninformedPlanner",
            "none",
        ),
        PlannerRecord(
            "uninformed",
            "Uninformed(RRT)",
            "the network-free ablation of MNP(RRT)",
            False,
            "UninformedPlanner",
            "rrt",
        ),
        PlannerRecord(
            "uninformed_rrtconnect",
            "Uninformed(RRTConnect)",
            "the network-free ablation of MNP(RRTConnect)",
            False,
            "UninformedPlanner",
            "rrtconnect",
        ),
        PlannerRecord(
            "uninformed_lbkpiece",
            "Uninformed(LBKPIECE)",
            "the network-free ablation of MNP(LBKPIECE)",
            False,
            "UninformedPlanner",
            "lbkpiece",
        ),
        PlannerRecord(
            "mpnet_nr",
            "MPNet(NR)",
            "MPNet (re-implemented), neural replanning",
            False,
            "MPNetPlanner",
            "neural",
        ),
        PlannerRecord(
            "mpnet_hr",
            "MPNet(HR)",
            "MPNet (re-implemented), neural then RRT replanning",
            False,
            "MPNetPlanner",
            "hybrid",
        ),
        PlannerRecord("informed_rrtstar", "IRRT*", "OMPL's Informed RRT*", True, "InformedRRTStar"),
        PlannerRecord("bitstar", "BIT*", "OMPL's BIT*", True, "BITStar"),
        PlannerRecord(
            "bitstar_40",
            "BIT*(40%)",
            "BIT*, stopped within 40 % of MNP(RRT)'s length in the benchmark",
            True,
            "BITStar",
            threshold_factor=1.4,
        ),
        PlannerRecord(
            "bitstar_10",
            "BIT*(10%)",
            "BIT*, stopped within 10 % of MNP(RRT)'s length in the benchmark",
            True,
            "BITStar",
            threshold_factor=1.1,
        ),
        PlannerRecord("rrtstar", "RRT*", "OMPL's RRT*", True, "RRTStar"),
        PlannerRecord("rrtconnect", "RRT-Connect", "OMPL's RRT-Connect", False, "RRTConnect"),
        PlannerRecord("rrt", "RRT", "OMPL's RRT (the paper's replanner)", False, "RRT"),
        PlannerRecord("bkpiece", "BKPIECE", "OMPL's bidirectional KPIECE", False, "BKPIECE"),
        PlannerRecord("lbkpiece", "LBKPIECE", "OMPL's lazy bidirectional KPIECE", False, "LBKPIECE"),
    )
}
"""The registry, in the order tables list the planners."""


def planner_record(name: str) -> PlannerRecord:
    """The record of ``name``; ValueError listing the names otherwise."""
    if name not in PLANNERS:
        raise ValueError(f"planner: expected one of {', '.join(PLANNERS)}, got {name!r}")
    return PLANNERS[name]


def ompl_planner_names() -> list[str]:
    """The registry names of OMPL's own planners (what an expert-data config's ``planner`` takes)."""
    return [
        name for name, record in PLANNERS.items() if not record.learned and record.threshold_factor is None
    ]


def make_planner(
    name: str,
    world: object | None = None,
    *,
    model: str | None = None,
    seed: int = 0,
    time_limit: float = 1.0,
) -> Planner:
    """The planner ``name`` on ``world`` (a CollisionWorld, a caller's ``SceneGraphCollisionChecker``, or None
    to plan PlanningProblems); the learned ones load ``model`` (a shipped model name or a .pt path; default:
    the world's robot's shipped model). ``time_limit`` (s) is its default budget per query."""
    return planner_record(name).build(world, seed=seed, time_limit=time_limit, model=model)
