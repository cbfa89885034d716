"""Seeded sampling of valid, non-trivial (start, goal) queries, as the paper does: both ends collision-free
and the straight segment between them not."""

from __future__ import annotations

import logging

import numpy as np

from mnp_drake.collision import CollisionWorld
from mnp_drake.problems import Query
from mnp_drake.scenes import ShapeKind

logger = logging.getLogger(__name__)


def sample_free_configurations(
    world: CollisionWorld, n: int, rng: np.random.Generator, *, batch: int = 256, max_batches: int = 1000
) -> np.ndarray:
    """``n`` collision-free configurations uniform in the joint limits, shape (n, d); batch-checked in Drake.

    Raises ValueError if ``max_batches`` batches did not give ``n`` (the scene is almost fully blocked).
    """
    found: list[np.ndarray] = []
    total = 0
    for _ in range(max_batches):
        if total >= n:
            break
        cand = world.robot.sample_uniform(rng, batch)
        free = cand[world.are_free(cand)]
        found.append(free)
        total += len(free)
    if total < n:
        raise ValueError(
            f"world: found only {total} of {n} free configurations in {max_batches * batch} samples"
        )
    return np.concatenate(found)[:n]


def sample_queries(
    world: CollisionWorld,
    num_queries: int,
    seed: int | np.random.Generator = 0,
    *,
    reject_trivial: bool = True,
    min_distance: float = 0.0,
    max_attempts: int = 100_000,
) -> list[Query]:
    """Seeded (start, goal) pairs with both ends free.

    Args:
        world: robot and obstacles.
        num_queries: how many queries.
        seed: a seed or numpy Generator.
        reject_trivial: drop pairs whose straight segment is collision-free.
        min_distance: minimum start–goal distance in configuration units.
        max_attempts: candidate pairs tried before giving up (ValueError).
    """
    rng = np.random.default_rng(seed)
    queries: list[Query] = []
    attempts = 0
    batch = max(16, 4 * num_queries)
    while len(queries) < num_queries:
        if attempts >= max_attempts:
            raise ValueError(
                f"world: found {len(queries)} of {num_queries} non-trivial queries in {max_attempts} attempts"
            )
        ends = sample_free_configurations(world, 2 * batch, rng)
        starts, goals = ends[:batch], ends[batch:]
        attempts += batch
        keep = np.linalg.norm(goals - starts, axis=1) >= min_distance
        if reject_trivial:
            keep &= ~world.edges_are_free(starts, goals)
        for s, g in zip(starts[keep], goals[keep]):
            if len(queries) < num_queries:
                queries.append(Query(s, g))
    return queries


READY = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
"""The Panda's ready configuration, MotionBenchMaker's start state (rad)."""

TCP_OFFSET = 0.1034
"""Distance (m) from the Panda's hand frame to the point between its fingertips, along the hand's z axis."""


GRASP_APPROACHES = ("side", "above", "diagonal")
"""How a hand may approach a vertical object: horizontally along the line from the robot's base (``side``),
from above (``above``), or halfway between (``diagonal``)."""

SIDE_GRASP_BELOW_TOP = 0.02
"""A side grasp holds the object this far (m) below its top (no lower than its centre), as MotionBenchMaker's
shelf goals hold their 0.14 m cans: the point between the fingertips 0.045-0.056 m above the can's centre."""

SIDE_GRASP_STANDOFF = 0.016
"""A side grasp's point between the fingertips stops this far (m) short of the object's axis
(MotionBenchMaker's shelf and table goals: a median 0.016-0.017 m)."""

APPROACH_TOLERANCE = {"side": 0.35, "above": 0.15, "diagonal": 0.15}
"""How far (rad) the hand's approach may turn from each approach's direction. MotionBenchMaker's side grasps
are horizontal (see :data:`SIDE_GRASP_TILT`) and turn about the vertical from the radial line by a median 7-18
and at most about 26 degrees; its box goals point straight down."""

SIDE_GRASP_TILT = 0.03
"""How far (rad) a side grasp's approach may tilt from the horizontal (MotionBenchMaker's shelf goals:
0.013)."""


def grasp_approach(name: str) -> tuple[str, ...]:
    """The approaches :func:`grasp_queries` uses for the obstacle ``name``: from above for ``can_top*`` (a can
    in an open box), else from the side, as MotionBenchMaker's Panda sets grasp (every box goal's hand points
    down, every shelf and table goal's is horizontal)."""
    return ("above",) if name.startswith("can_top") else ("side",)


def grasp_configuration(
    world: CollisionWorld,
    target: np.ndarray,
    rng: np.random.Generator,
    *,
    attempts: int = 20,
    position_tolerance: float = 0.01,
    angle_tolerance: float = 0.15,
    approaches: tuple[str, ...] = GRASP_APPROACHES,
    height: float = 0.0,
) -> np.ndarray | None:
    """A collision-free Panda configuration with the hand around a vertical object of ``height`` (m) centred
    at ``target`` (3,) (m): the fingers closing horizontally (within ``angle_tolerance`` rad), the hand
    approaching as each of ``approaches`` (see :data:`GRASP_APPROACHES`) in turn, within
    :data:`APPROACH_TOLERANCE` of its direction. The point between the fingertips is near the object's top
    from the side (see :data:`SIDE_GRASP_BELOW_TOP`, :data:`SIDE_GRASP_STANDOFF`), at its top from above
    (where the palm clears it, as MotionBenchMaker's box goals hold their cans) and halfway up on the
    diagonal. By inverse kinematics (Drake, from random initial guesses); None where no attempt gives a free
    configuration."""
    from pydrake.multibody.inverse_kinematics import InverseKinematics
    from pydrake.solvers import Solve

    plant = world.plant
    hand = plant.GetBodyByName("panda_hand", world.model_instance).body_frame()
    unknown = set(approaches) - set(GRASP_APPROACHES)
    if not approaches or unknown:
        raise ValueError(f"approaches: expected some of {GRASP_APPROACHES}, got {approaches}")
    up = np.array([0.0, 0.0, 1.0])
    side = np.array([target[0], target[1], 0.0])
    side /= max(np.linalg.norm(side), 1e-9)
    directions = {"side": side, "above": -up, "diagonal": (side - up) / np.sqrt(2.0)}
    centre = np.asarray(target, dtype=float)
    aims = {
        "side": centre + max(height / 2 - SIDE_GRASP_BELOW_TOP, 0.0) * up - SIDE_GRASP_STANDOFF * side,
        "above": centre + height / 2 * up,
        "diagonal": centre + height / 4 * up,
    }
    spec = world.robot
    for attempt in range(attempts):
        name = approaches[attempt % len(approaches)]
        approach, aim = directions[name], aims[name]
        context = plant.CreateDefaultContext()
        ik = InverseKinematics(plant, context, with_joint_limits=True)
        tol = np.full(3, position_tolerance)
        ik.AddPositionConstraint(hand, [0.0, 0.0, TCP_OFFSET], plant.world_frame(), aim - tol, aim + tol)
        ik.AddAngleBetweenVectorsConstraint(
            plant.world_frame(), approach, hand, [0.0, 0.0, 1.0], 0.0, APPROACH_TOLERANCE[name]
        )
        if name == "side":  # it may turn about the vertical, not tilt
            ik.AddAngleBetweenVectorsConstraint(
                plant.world_frame(),
                up,
                hand,
                [0.0, 0.0, 1.0],
                np.pi / 2 - SIDE_GRASP_TILT,
                np.pi / 2 + SIDE_GRASP_TILT,
            )
        ik.AddAngleBetweenVectorsConstraint(
            plant.world_frame(),
            up,
            hand,
            [0.0, 1.0, 0.0],
            np.pi / 2 - angle_tolerance,
            np.pi / 2 + angle_tolerance,
        )
        guess = spec.sample_uniform(rng, 1)[0]
        result = Solve(ik.prog(), guess)
        if not result.is_success():
            continue
        q = np.clip(result.GetSolution(ik.q()), spec.lower_array, spec.upper_array)
        if world.is_free(q):
            return q
    return None


def grasp_queries(
    world: CollisionWorld, num_queries: int, seed: int | np.random.Generator = 0, *, max_attempts: int = 50
) -> list[Query]:
    """Seeded MotionBenchMaker-like queries for the Panda among scenes with cans (obstacles named ``can*``):
    the start is the ready configuration (a random free one where it collides), the goal a grasp of one of the
    cans (:func:`grasp_configuration`, approaching as :func:`grasp_approach` says); trivial pairs (straight
    segment free) are dropped. Raises ValueError when the
    scene has no can or ``max_attempts`` grasps fail (:func:`family_queries` then falls back to uniform
    goals)."""
    if world.robot.name != "panda":
        raise ValueError(f"world: grasp queries need the Panda, got {world.robot.name}")
    cans = [o for o in (world.scene.obstacles if world.scene is not None else ()) if o.name.startswith("can")]
    if not cans:
        raise ValueError("world: grasp queries need obstacles named can*, none in the scene")
    rng = np.random.default_rng(seed)
    queries: list[Query] = []
    for _ in range(max_attempts):
        if len(queries) == num_queries:
            return queries
        can = cans[int(rng.integers(len(cans)))]
        height = float(can.size[1]) if can.kind is ShapeKind.CYLINDER else 0.0
        goal = grasp_configuration(
            world,
            np.asarray(can.position, dtype=float),
            rng,
            approaches=grasp_approach(can.name),
            height=height,
        )
        if goal is None:
            continue
        start = READY if world.is_free(READY) else sample_free_configurations(world, 1, rng)[0]
        if world.edge_is_free(start, goal):
            continue
        queries.append(Query(start.copy(), goal))
    if len(queries) < num_queries:
        raise ValueError(
            f"world: found {len(queries)} of {num_queries} grasp queries in {max_attempts} attempts"
        )
    return queries


def blocked_state(
    world: CollisionWorld,
    rng: np.random.Generator,
    gap: float = 1.5,
    behind: float = 5.0,
    margin: float = 0.5,
) -> tuple[np.ndarray, np.ndarray] | None:
    """For the 2-D point robot (configuration (x, y), metres) among box obstacles: a free c_t ``gap`` in front
    of one face of a block and a free goal ``behind`` past the opposite face, both at least ``margin`` inside
    the joint limits, the straight line between them through the block (two routes around it), or None.
    Blocks, axes and faces are tried in ``rng``'s order."""
    _check_point_robot(world)
    lower, upper = world.robot.lower_array + margin, world.robot.upper_array - margin
    for obstacle in rng.permutation(list(world.scene.obstacles)):
        centre, half = np.array(obstacle.position[:2]), np.array(obstacle.size[:2]) / 2
        for axis in rng.permutation(2):
            for sign in rng.permutation([-1.0, 1.0]):
                e = np.eye(2)[axis] * sign
                start, goal = centre - e * (half[axis] + gap), centre + e * (half[axis] + behind)
                ends = np.stack([start, goal])
                if np.all((ends > lower) & (ends < upper)) and world.are_free(ends).all():
                    return start, goal
    return None


def _check_point_robot(world: CollisionWorld) -> None:
    if world.robot.joint_names != ("x", "y") or world.robot.workspace_dim != 2:
        raise ValueError(
            f"world: these queries need the 2-D point robot (joints x, y), got {world.robot.name} with "
            f"joints {world.robot.joint_names}"
        )
    if world.scene is None or not all(o.kind is ShapeKind.BOX for o in world.scene.obstacles):
        raise ValueError("world: these queries need a scene of box obstacles")


BLOCKED_GAP = (0.5, 3.0)
"""Range (m) of :func:`blocked_queries`' distance from the start to the block's face, drawn uniformly."""

BLOCKED_BEHIND = (2.0, 8.0)
"""Range (m) of :func:`blocked_queries`' distance from the block's far face to the goal, drawn uniformly."""


def blocked_queries(
    world: CollisionWorld, num_queries: int, seed: int | np.random.Generator = 0, *, max_attempts: int = 1000
) -> list[Query]:
    """Queries of the 2-D point robot straight through a block: the start in front of one face of a random
    block, the goal behind the opposite face (:func:`blocked_state`, its gap and distance behind drawn from
    :data:`BLOCKED_GAP` and :data:`BLOCKED_BEHIND`), so that two routes around the block are about as short.
    An expert that does not converge goes round either side, so these paths show a network both ways round a
    block from the same kind of state. ValueError where ``max_attempts`` draws find fewer than
    ``num_queries``."""
    rng = np.random.default_rng(seed)
    queries: list[Query] = []
    for _ in range(max_attempts):
        if len(queries) == num_queries:
            break
        state = blocked_state(
            world, rng, gap=float(rng.uniform(*BLOCKED_GAP)), behind=float(rng.uniform(*BLOCKED_BEHIND))
        )  # checks the robot
        if state is not None:
            queries.append(Query(*state))
    if len(queries) < num_queries:
        raise ValueError(
            f"world: found {len(queries)} of {num_queries} blocked queries in {max_attempts} attempts"
        )
    return queries


def trap_queries(world: CollisionWorld, num_queries: int, seed: int | np.random.Generator = 0) -> list[Query]:
    """Queries of a trap environment (``traps2d``, ``traps2d_wide``, ``traps3d``): the start in the back third
    of one trap, the goal in the back third of the other (both free, the straight line between them
    blocked), alternating which trap holds the start; for the planar rigid body (joints x, y, theta), each
    end's heading uniform in its limits.
    ValueError where no such query is found in 1000 draws."""
    wd = world.robot.workspace_dim
    rotates = world.robot.joint_names == ("x", "y", "theta") and wd == 2
    if not rotates and world.robot.joint_names != ("x", "y", "z")[:wd]:
        raise ValueError(
            "world: trap queries need a point robot (joints x, y or x, y, z) or the planar rigid body (x, y, "
            f"theta), got {world.robot.name} with joints {world.robot.joint_names}"
        )
    rng = np.random.default_rng(seed)
    lower, upper = world.robot.lower_array, world.robot.upper_array
    walls = {o.name: np.asarray(o.position[:wd]) for o in world.scene.obstacles if o.name.startswith("trap")}

    def back_third(trap: str) -> np.ndarray:
        back, left, right = (walls[f"{trap}_{part}"] for part in ("back", "left", "right"))
        centre = (left + right) / 2
        into = (centre - back) / np.linalg.norm(centre - back)
        half_width, depth = np.linalg.norm(left - right) / 2 - 1.0, 2 * np.linalg.norm(centre - back) - 1.0
        p = back + into * rng.uniform(1.0, 1.0 + depth / 3)
        across = [left - right] + ([walls[f"{trap}_top"] - walls[f"{trap}_bottom"]] if wd == 3 else [])
        for direction in across:
            p = p + direction / np.linalg.norm(direction) * rng.uniform(-0.8, 0.8) * half_width
        return np.append(p, rng.uniform(lower[2], upper[2])) if rotates else p

    queries: list[Query] = []
    for n in range(num_queries):
        ends = ("trap0", "trap1") if n % 2 == 0 else ("trap1", "trap0")
        for _ in range(1000):
            start, goal = back_third(ends[0]), back_third(ends[1])
            if world.are_free(np.stack([start, goal])).all() and not world.edge_is_free(start, goal):
                queries.append(Query(start, goal))
                break
        else:
            raise ValueError(f"{world.scene.name}: no query between the traps in 1000 draws")
    return queries


FAMILY_QUERIES = {
    "panda_mbm": grasp_queries,
    "traps2d": trap_queries,
    "traps2d_wide": trap_queries,
    "traps3d": trap_queries,
}
"""Query samplers of the scene families whose queries are not uniform (family name -> sampler)."""


def family_queries(
    world: CollisionWorld, num_queries: int, seed: int | np.random.Generator = 0
) -> list[Query]:
    """The queries of the world's scene family: its sampler in :data:`FAMILY_QUERIES` (grasp goals for
    ``panda_mbm``), else :func:`sample_queries`. Where a family sampler finds too few (an environment with no
    reachable grasp), the rest are uniform."""
    rng = np.random.default_rng(seed)
    sampler = FAMILY_QUERIES.get(world.scene.family if world.scene is not None else None)
    if sampler is None:
        return sample_queries(world, num_queries, rng)
    try:
        return sampler(world, num_queries, rng)
    except ValueError as exc:
        logger.info("%s: %s; uniform queries instead", world.scene.name, exc)
        return sample_queries(world, num_queries, rng)


QUERY_SAMPLERS = {"family": family_queries, "blocked": blocked_queries}
"""The query samplers an expert-data job may draw from, by the name its config gives
(``GenerateConfig.queries``): each takes (world, num_queries, seed) and returns that many queries."""
