"""The options of the learned planners, nested by the part of the online planner each one sets.

``NeuralPlannerOptions(steps=StepOptions(max_samples=20), repair=RepairOptions(replanner="none"))`` builds
them part by part; :meth:`NeuralPlannerOptions.from_fields` and :meth:`NeuralPlannerOptions.updated` take the
fields by their own names (``sigma_scale=2.0, replanner="none"``), each routed to its part, as a model
profile, the command line and ``with_options`` give them.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, fields, replace


class Replanner(str, enum.Enum):
    """How the colliding segments of a path are repaired after PathSimplify."""

    NONE = "none"
    """No repair: an infeasible path is reported as ``INFEASIBLE_PATH`` (MNP(Origin), MPNet without
    replanning)."""
    RRT = "rrt"
    """OMPL's RRT for each colliding segment (MNP(RRT); complete)."""
    RRT_CONNECT = "rrtconnect"
    """OMPL's RRT-Connect for each colliding segment (complete)."""
    NEURAL = "neural"
    """The network's bidirectional planner again, between the segment's ends (MPNet(NR))."""
    HYBRID = "hybrid"
    """Neural replanning first, then RRT for what is left (MPNet(HR))."""
    BKPIECE = "bkpiece"
    """OMPL's bidirectional KPIECE for each colliding segment (complete)."""
    LBKPIECE = "lbkpiece"
    """OMPL's lazy bidirectional KPIECE for each colliding segment (complete)."""

    @property
    def label(self) -> str:
        """The repair's name in a planner's label, as in MNP(RRT): Origin for none, NR and HR for the neural
        ones."""
        return {"none": "Origin", "rrtconnect": "RRTConnect", "neural": "NR", "hybrid": "HR"}.get(
            self.value, self.value.upper()
        )


def _positive(owner: object, *names: str) -> None:
    for name in names:
        if getattr(owner, name) < 1:
            raise ValueError(f"{name}: expected a positive integer, got {getattr(owner, name)}")


@dataclass(frozen=True)
class StepOptions:
    """The bidirectional steps (the paper's Algorithms 1 and 2).

    Attributes:
        max_iterations: N_iter, steps of one bidirectional pass (each extends one side); the paper: 20.
        max_samples: N_col, candidates a step samples; the paper: 40.
        check_batch: candidates edge-checked in one call of the world's edge check (the rest only if these all
            collide).
        shortest_of: candidates the screen predicts connect that are checked in one call; where a call finds
            several free, the step keeps the one with the shortest current -> candidate -> other tree's end.
            1: the first free candidate (the paper's rule).
        sampled_passes: bidirectional passes in sampled order, each with fresh trees, until one gives a free
            path after PathSimplify, while the budget lasts (after the ranked pass where the sampling ranks).
    """

    max_iterations: int = 20
    max_samples: int = 40
    check_batch: int = 4
    shortest_of: int = 1
    sampled_passes: int = 1

    def __post_init__(self) -> None:
        _positive(self, "max_iterations", "max_samples", "check_batch", "shortest_of", "sampled_passes")


@dataclass(frozen=True)
class SamplingOptions:
    """How a sampler draws and orders a step's candidates, and how the screen judges them.

    Attributes:
        sigma_scale: multiplies the sampler's spread (every mixture component's sigma, the Gaussian's sigma);
            1 samples as learned or fitted.
        weight_temperature: MNP: a candidate picks component k with probability proportional to
            ``w_k ** (1 / weight_temperature)``; ``math.inf`` gives every component the same share.
        rank_candidates: where the sampler can rank and ``sigma_scale`` is not 1, the first pass tries each
            step's candidates most likely first (under the unwidened sampler), the later passes as sampled.
        clipped_last: candidates sampled outside the joint limits (clipped onto them) are tried after those
            inside, each group in its own order.
        screen_candidates: MNP with a configuration-space head: each step edge-checks first the candidates the
            head predicts free (:func:`mnp_drake.samplers.screen_tiers`); False ignores the head.
        screen_edge_points: configurations of each segment at which the screen asks the head (0: only the
            candidates themselves).
    """

    sigma_scale: float = 1.0
    weight_temperature: float = 1.0
    rank_candidates: bool = True
    clipped_last: bool = False
    screen_candidates: bool = True
    screen_edge_points: int = 8

    def __post_init__(self) -> None:
        for name in ("sigma_scale", "weight_temperature"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name}: expected a positive number, got {getattr(self, name)}")
        if self.screen_edge_points < 0:
            raise ValueError(
                f"screen_edge_points: expected a non-negative integer, got {self.screen_edge_points}"
            )


@dataclass(frozen=True)
class RepairOptions:
    """What happens after PathSimplify: the repair of colliding segments (Algorithm 3) and the shortcutting.

    Attributes:
        replanner: how colliding segments are repaired (:class:`Replanner`).
        neural_replan_attempts: rounds of neural replanning (``NEURAL`` and ``HYBRID``).
        shortcut_steps: attempts of OMPL's shortcutting on the found path (one edge check each), the result
            kept only where it re-checks free; 0: PathSimplify alone (the paper).
    """

    replanner: Replanner = Replanner.RRT
    neural_replan_attempts: int = 10
    shortcut_steps: int = 0

    def __post_init__(self) -> None:
        object.__setattr__(self, "replanner", Replanner(self.replanner))
        if self.neural_replan_attempts < 0 or self.shortcut_steps < 0:
            raise ValueError(
                "neural_replan_attempts, shortcut_steps: expected non-negative integers, got "
                f"{self.neural_replan_attempts}, {self.shortcut_steps}"
            )


_PARTS = {"steps": StepOptions, "sampling": SamplingOptions, "repair": RepairOptions}
FIELD_PARTS: dict[str, str] = {f.name: part for part, cls in _PARTS.items() for f in fields(cls)}
"""Each part's field name -> the part that holds it (``sigma_scale`` -> ``sampling``)."""


@dataclass(frozen=True)
class NeuralPlannerOptions:
    """The options of a learned planner (MNP, MPNet, the network-free ablation).

    Attributes:
        time_limit: default budget of a query (s); it bounds the steps, PathSimplify and the repair.
        steps: the bidirectional steps.
        sampling: how candidates are drawn, ordered and screened.
        repair: the repair after PathSimplify and the shortcutting.
        num_points: cloud size sampled from the obstacles when the caller gives none (None: the robot's).
        seed: seeds the sampler and the cloud.
        torch_threads: torch CPU threads while planning.
    """

    time_limit: float = 1.0
    steps: StepOptions = StepOptions()
    sampling: SamplingOptions = SamplingOptions()
    repair: RepairOptions = RepairOptions()
    num_points: int | None = None
    seed: int = 0
    torch_threads: int = 1

    def __post_init__(self) -> None:
        for part, cls in _PARTS.items():
            if not isinstance(getattr(self, part), cls):
                raise ValueError(f"{part}: expected a {cls.__name__}, got {getattr(self, part)!r}")
        _positive(self, "torch_threads")

    @classmethod
    def from_fields(cls, **values: object) -> NeuralPlannerOptions:
        """Options from fields named as in their parts (``sigma_scale=2.0, replanner="none",
        time_limit=5``)."""
        return cls().updated(**values)

    def updated(self, **changes: object) -> NeuralPlannerOptions:
        """These options with ``changes`` applied, each field by its own name (``max_samples=20``) or a whole
        part (``steps=StepOptions(...)``). ValueError for a name no part has."""
        top = {k: v for k, v in changes.items() if k not in FIELD_PARTS}
        unknown = sorted(set(top) - {f.name for f in fields(self)})
        if unknown:
            raise ValueError(f"{', '.join(unknown)}: not an option of NeuralPlannerOptions or its parts")
        parts = {}
        for part in _PARTS:
            mine = {k: v for k, v in changes.items() if FIELD_PARTS.get(k) == part}
            if mine:
                parts[part] = replace(top.pop(part, getattr(self, part)), **mine)
        return replace(self, **top, **parts)

    def flat(self) -> dict[str, object]:
        """Every field of the parts and the top level by its own name (what :meth:`from_fields` takes)."""
        out = {f.name: getattr(self, f.name) for f in fields(self) if f.name not in _PARTS}
        for part in _PARTS:
            out.update({f.name: getattr(getattr(self, part), f.name) for f in fields(getattr(self, part))})
        return out
