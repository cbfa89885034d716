"""Obstacle scenes and seeded scene families.

A :class:`Scene` is a tuple of primitive :class:`Obstacle` s in the world frame. A :class:`SceneFamily` makes
environment ``index`` of its family from a seed derived from (family name, index), so every environment is
reproducible and has a name, and it splits indices into *seen* (training) and *unseen* (held-out) ranges.
"""

from __future__ import annotations

import enum
import logging
import math
import zlib
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from mnp_drake.robot import RobotSpec


logger = logging.getLogger(__name__)


class ShapeKind(str, enum.Enum):
    """Primitive shapes. Sizes: box (x, y, z) full extents; sphere (radius,); cylinder and capsule (radius,
    length), the length along the shape's z axis (for a capsule, of its cylindrical part). All in metres."""

    BOX = "box"
    SPHERE = "sphere"
    CYLINDER = "cylinder"
    CAPSULE = "capsule"


_SIZE_LEN = {ShapeKind.BOX: 3, ShapeKind.SPHERE: 1, ShapeKind.CYLINDER: 2, ShapeKind.CAPSULE: 2}


@dataclass(frozen=True)
class Obstacle:
    """One primitive obstacle fixed in the world.

    Attributes:
        kind: the shape.
        size: see :class:`ShapeKind` (m).
        position: centre in the world frame (m), 3 numbers.
        quaternion: orientation as (w, x, y, z), normalised on construction.
        name: unique within its scene.
    """

    kind: ShapeKind
    size: tuple[float, ...]
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    quaternion: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)
    name: str = "obstacle"

    def __post_init__(self) -> None:
        kind = ShapeKind(self.kind)
        object.__setattr__(self, "kind", kind)
        size = tuple(float(s) for s in self.size)
        if len(size) != _SIZE_LEN[kind] or not all(math.isfinite(s) and s > 0 for s in size):
            raise ValueError(
                f"obstacle {self.name!r}: size of a {kind.value} must be {_SIZE_LEN[kind]} positive numbers, "
                f"got {self.size}"
            )
        pos = tuple(float(p) for p in self.position)
        if len(pos) != 3 or not all(math.isfinite(p) for p in pos):
            raise ValueError(
                f"obstacle {self.name!r}: position must be 3 finite numbers, got {self.position}"
            )
        quat = np.asarray(self.quaternion, dtype=float)
        if quat.shape != (4,) or not np.all(np.isfinite(quat)) or np.linalg.norm(quat) < 1e-9:
            raise ValueError(
                f"obstacle {self.name!r}: quaternion must be 4 finite numbers (w, x, y, z), not all zero"
            )
        quat = quat / np.linalg.norm(quat)
        object.__setattr__(self, "size", size)
        object.__setattr__(self, "position", pos)
        object.__setattr__(self, "quaternion", tuple(float(v) for v in quat))

    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "type": self.kind.value,
            "size": list(self.size),
            "position": list(self.position),
            "quaternion_wxyz": list(self.quaternion),
        }


@dataclass(frozen=True)
class Scene:
    """A set of obstacles, optionally named by its family and index."""

    obstacles: tuple[Obstacle, ...]
    family: str | None = None
    index: int | None = None
    seed: int | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "obstacles", tuple(self.obstacles))
        names = [o.name for o in self.obstacles]
        if len(set(names)) != len(names):
            raise ValueError(f"scene obstacles: names must be unique, got {names}")

    @property
    def name(self) -> str:
        return f"{self.family}/{self.index}" if self.family is not None else "custom"


def box_obstacle(
    name: str, center: tuple[float, float, float], size: tuple[float, float, float], yaw: float = 0.0
) -> Obstacle:
    """A box with full extents ``size`` (m) rotated by ``yaw`` (rad) about the world z axis."""
    return Obstacle(ShapeKind.BOX, size, center, (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)), name)


class SceneFamily(ABC):
    """A seeded family of environments; environment ``index`` is the same on every machine.

    Indices ``[0, num_seen)`` are the *seen* split (training), ``[num_seen, num_seen + num_unseen)`` the
    *unseen* split (held out for evaluation).
    """

    name: str
    robots: tuple[str, ...]
    """The shipped robots it is meant for; empty: any robot whose workspace has ``workspace_dim``."""
    workspace_dim: int = 3
    num_seen: int = 900
    num_unseen: int = 100

    def check_robot(self, robot: RobotSpec) -> None:
        """ValueError unless ``robot`` may plan in this family: a shipped robot must be one the family names
        (a family of any robot takes every one), a user's robot must share its workspace dimension."""
        if robot.is_shipped and self.robots and robot.name not in self.robots:
            raise ValueError(
                f"robot: family {self.name} is meant for {', '.join(self.robots)}, not {robot.name}"
            )
        if not robot.is_shipped and self.robots:
            logger.warning(
                "family %s was made for %s; your robot %s plans among its obstacles as they are (a family "
                "file "
                "places obstacles for your own robot)",
                self.name,
                ", ".join(self.robots),
                robot.name,
            )
        if robot.workspace_dim != self.workspace_dim:
            raise ValueError(
                f"robot: family {self.name} is {self.workspace_dim}-D, robot {robot.name} plans in "
                f"{robot.workspace_dim}-D"
            )

    def default_robot(self) -> str:
        """The robot a command uses when none is named: the family's first; ValueError for a family of any
        robot."""
        if not self.robots:
            raise ValueError(f"robot: family {self.name} names no robot; give --robot or --robot-model")
        return self.robots[0]

    def seed_for(self, index: int) -> int:
        """The seed of environment ``index``: CRC32 of the family name, then the index."""
        return int(np.random.SeedSequence([zlib.crc32(self.name.encode()), index]).generate_state(1)[0])

    def split(self, index: int) -> str:
        """``"seen"`` or ``"unseen"``."""
        self._check_index(index)
        return "seen" if index < self.num_seen else "unseen"

    def indices(self, split: str) -> range:
        if split == "seen":
            return range(0, self.num_seen)
        if split == "unseen":
            return range(self.num_seen, self.num_seen + self.num_unseen)
        raise ValueError(f"split: expected 'seen' or 'unseen', got {split!r}")

    def _check_index(self, index: int) -> None:
        if not (0 <= index < self.num_seen + self.num_unseen):
            raise ValueError(
                f"index: {self.name} has environments 0..{self.num_seen + self.num_unseen - 1}, got {index}"
            )

    def make(self, index: int) -> Scene:
        """Environment ``index`` of this family."""
        self._check_index(index)
        seed = self.seed_for(index)
        return Scene(tuple(self._generate(np.random.default_rng(seed))), self.name, index, seed)

    @abstractmethod
    def _generate(self, rng: np.random.Generator) -> list[Obstacle]: ...


class Simple2D(SceneFamily):
    """The paper's Simple 2D (after MPNet): 7 axis-aligned 5 x 5 blocks, centres uniform in [-15, 15]²."""

    name = "simple2d"
    robots = ("point2d", "rigid2d", "link2", "link3")
    workspace_dim = 2
    num_blocks = 7
    block_size = 5.0
    centre_range = 15.0
    height = 2.0

    def _generate(self, rng: np.random.Generator) -> list[Obstacle]:
        centres = rng.uniform(-self.centre_range, self.centre_range, size=(self.num_blocks, 2))
        s = self.block_size
        return [
            box_obstacle(f"block{i}", (float(c[0]), float(c[1]), 0.0), (s, s, self.height))
            for i, c in enumerate(centres)
        ]


class Complex3D(SceneFamily):
    """The paper's Complex 3D: 10 boxes of varied sizes (2 to 8 per side) with centres in [-15, 15]³ (the
    robot lives in [-20, 20]³)."""

    name = "complex3d"
    robots = ("point3d",)
    num_blocks = 10

    def _generate(self, rng: np.random.Generator) -> list[Obstacle]:
        centres = rng.uniform(-15.0, 15.0, size=(self.num_blocks, 3))
        sizes = rng.uniform(2.0, 8.0, size=(self.num_blocks, 3))
        return [
            box_obstacle(f"box{i}", tuple(map(float, c)), tuple(map(float, s)))
            for i, (c, s) in enumerate(zip(centres, sizes))
        ]


def _table(top_z: float = 0.0) -> Obstacle:
    return box_obstacle("table", (0.3, 0.0, top_z - 0.02), (1.6, 1.6, 0.04))


class PandaCubes(SceneFamily):
    """The paper's Panda scenes: a table plane under the robot and 8 cubes of about 7.5 cm, one in each octant
    of the reachable region (x, y in [-0.7, 0.7] m, z in [0.05, 0.85] m), kept 0.25 m from the robot's column.
    The paper's 10 environments are the seen split; 30 unseen ones (indices 10-39) for a benchmark of 30 x
    10."""

    name = "panda_cubes"
    robots = ("panda",)
    num_seen = 10
    num_unseen = 30

    def _generate(self, rng: np.random.Generator) -> list[Obstacle]:
        obstacles = [_table()]
        octant = 0
        for sx in (-1, 1):
            for sy in (-1, 1):
                for z_lo, z_hi in ((0.05, 0.45), (0.45, 0.85)):
                    while True:
                        x, y = sx * rng.uniform(0.0, 0.7), sy * rng.uniform(0.0, 0.7)
                        if math.hypot(x, y) > 0.25:
                            break
                    z = rng.uniform(z_lo, z_hi)
                    side = rng.uniform(0.07, 0.08)
                    obstacles.append(
                        box_obstacle(
                            f"cube{octant}",
                            (x, y, z),
                            (side, side, side),
                            yaw=float(rng.uniform(-math.pi, math.pi)),
                        )
                    )
                    octant += 1
        return obstacles


class PandaShelves(SceneFamily):
    """Our procedural tabletop family, so that a model trained on it can meet MotionBenchMaker-like scenes
    (bookshelves, tables with objects, open boxes, cubbies) without training on them.

    Each environment: a table below the robot, then one of a bookshelf (2 to 4 boards), an open box, or a
    cubby (a grid of cells), placed 0.45 to 0.8 m in front of the robot at a random yaw, plus 1 to 4 objects
    (boxes and cylinders) on a surface.
    """

    name = "panda_shelves"
    robots = ("panda",)
    num_seen = 400
    num_unseen = 100

    def _generate(self, rng: np.random.Generator) -> list[Obstacle]:
        table_z = float(rng.uniform(-0.45, -0.05))
        obstacles = [box_obstacle("table", (0.5, 0.0, table_z - 0.02), (1.2, 1.6, 0.04))]
        heading = float(rng.uniform(-0.9, 0.9))
        dist = float(rng.uniform(0.55, 0.8))
        cx, cy = dist * math.cos(heading), dist * math.sin(heading)
        yaw = heading + float(rng.uniform(-0.2, 0.2))
        kind = int(rng.integers(3))
        width = float(rng.uniform(0.5, 0.9))
        depth = float(rng.uniform(0.25, 0.4))
        surfaces: list[tuple[float, float]] = []  # (top z, max half-depth for objects)

        def local(dx: float, dy: float) -> tuple[float, float]:
            c, s = math.cos(yaw), math.sin(yaw)
            return cx + c * dx - s * dy, cy + s * dx + c * dy

        t = 0.02
        if kind == 0:  # bookshelf
            height = float(rng.uniform(0.8, 1.4))
            boards = int(rng.integers(2, 5))
            for side, dy in (("left", -width / 2), ("right", width / 2)):
                x, y = local(0.0, dy)
                obstacles.append(
                    box_obstacle(f"shelf_{side}", (x, y, table_z + height / 2), (depth, t, height), yaw)
                )
            x, y = local(depth / 2, 0.0)
            obstacles.append(
                box_obstacle("shelf_back", (x, y, table_z + height / 2), (t, width, height), yaw)
            )
            for b in range(boards):
                z = table_z + height * (b + 1) / (boards + 1) if b < boards - 1 else table_z + height
                x, y = local(0.0, 0.0)
                obstacles.append(box_obstacle(f"shelf_board{b}", (x, y, z), (depth, width, t), yaw))
                surfaces.append((z + t / 2, depth / 2))
        elif kind == 1:  # open box on the table
            height = float(rng.uniform(0.15, 0.35))
            z = table_z + height / 2
            for name, (dx, dy), size in (
                ("box_front", (-depth / 2, 0.0), (t, width, height)),
                ("box_back", (depth / 2, 0.0), (t, width, height)),
                ("box_left", (0.0, -width / 2), (depth, t, height)),
                ("box_right", (0.0, width / 2), (depth, t, height)),
            ):
                x, y = local(dx, dy)
                obstacles.append(box_obstacle(name, (x, y, z), size, yaw))
            surfaces.append((table_z, depth / 2 - 0.05))
        else:  # cubby: a grid of cells
            rows, cols = int(rng.integers(1, 3)), int(rng.integers(2, 4))
            cell_h = float(rng.uniform(0.25, 0.4))
            base = table_z + float(rng.uniform(0.0, 0.3))
            height = rows * cell_h
            x, y = local(depth / 2, 0.0)
            obstacles.append(box_obstacle("cubby_back", (x, y, base + height / 2), (t, width, height), yaw))
            for c in range(cols + 1):
                x, y = local(0.0, -width / 2 + width * c / cols)
                obstacles.append(
                    box_obstacle(f"cubby_wall{c}", (x, y, base + height / 2), (depth, t, height), yaw)
                )
            for r in range(rows + 1):
                x, y = local(0.0, 0.0)
                z = base + r * cell_h
                obstacles.append(box_obstacle(f"cubby_board{r}", (x, y, z), (depth, width, t), yaw))
                if r < rows:
                    surfaces.append((z + t / 2, depth / 2))
        for i in range(int(rng.integers(1, 5))):
            top, half_depth = surfaces[int(rng.integers(len(surfaces)))]
            x, y = local(
                float(rng.uniform(-half_depth, half_depth) * 0.6), float(rng.uniform(-0.35, 0.35) * width)
            )
            if rng.random() < 0.5:
                r, h = float(rng.uniform(0.02, 0.04)), float(rng.uniform(0.08, 0.2))
                obstacles.append(Obstacle(ShapeKind.CYLINDER, (r, h), (x, y, top + h / 2), name=f"object{i}"))
            else:
                s = rng.uniform(0.04, 0.1, size=3)
                obstacles.append(
                    box_obstacle(
                        f"object{i}",
                        (x, y, top + s[2] / 2),
                        tuple(map(float, s)),
                        float(rng.uniform(-math.pi, math.pi)),
                    )
                )
        return obstacles


class PandaMBM(SceneFamily):
    """MotionBenchMaker-class scenes, so that a model trained here meets MotionBenchMaker's five Panda sets as
    unseen examples of known kinds (its ranges read off those sets; never their problems). Each environment is
    one of: a small bookshelf (two boards), a tall one (four or five boards 0.3 m apart), a thin one on legs
    (five boards 0.25 m apart), an open box with a tilted lid, or a table with objects; cans of 3 cm radius
    stand on the boards, in the box or on the table, and their names start with ``can`` (the grasp targets of
    :func:`mnp_drake.queries.grasp_queries`; a box's are ``can_top*``, grasped from above, the others from the
    side, as MotionBenchMaker's goals are). The furniture faces the robot from 0.45 to 0.7 m in front of it
    (the box: 0.2 to 0.35 m, below the robot's base), at any heading up to 1.6 rad to either side. The cans
    stand as deep as the sets' grasped cans: 0.07-0.32 m behind a bookshelf's front edge (a thin one's:
    0.07-0.16 m), and near a box's centre."""

    name = "panda_mbm"
    robots = ("panda",)
    num_seen = 400
    num_unseen = 100
    KINDS = ("bookshelf_small", "bookshelf_tall", "bookshelf_thin", "box", "table_pick")

    def _generate(self, rng: np.random.Generator) -> list[Obstacle]:
        kind = self.KINDS[int(rng.integers(len(self.KINDS)))]
        heading = float(rng.uniform(-1.6, 1.6))
        yaw = heading + float(rng.uniform(-0.15, 0.15))
        width = float(rng.uniform(0.8, 1.1))
        depth = float(rng.uniform(0.5, 0.8)) if kind == "bookshelf_thin" else float(rng.uniform(0.9, 1.3))
        if kind == "box":
            depth = width = float(rng.uniform(0.6, 0.75))
        front = float(rng.uniform(0.2, 0.35)) if kind == "box" else float(rng.uniform(0.45, 0.7))
        centre = front + depth / 2
        cx, cy = centre * math.cos(heading), centre * math.sin(heading)

        def local(dx: float, dy: float) -> tuple[float, float]:
            c, s_ = math.cos(yaw), math.sin(yaw)
            return cx + c * dx - s_ * dy, cy + s_ * dx + c * dy

        t = 0.04
        obstacles: list[Obstacle] = []
        surfaces: list[float] = []  # top z of the boards the cans stand on

        def board(name: str, z: float) -> None:
            x, y = local(0.0, 0.0)
            obstacles.append(box_obstacle(name, (x, y, z), (depth, width, t), yaw))

        def sides(z_lo: float, z_hi: float) -> None:
            for side, dy in (("left", -width / 2), ("right", width / 2)):
                x, y = local(0.0, dy)
                obstacles.append(
                    box_obstacle(f"side_{side}", (x, y, (z_lo + z_hi) / 2), (depth, t, z_hi - z_lo), yaw)
                )

        if kind in ("bookshelf_small", "bookshelf_tall", "bookshelf_thin"):
            gap = {"bookshelf_small": 0.3, "bookshelf_tall": 0.3, "bookshelf_thin": 0.25}[kind]
            boards = {"bookshelf_small": 2, "bookshelf_tall": int(rng.integers(4, 6)), "bookshelf_thin": 5}[
                kind
            ]
            z0 = (
                float(rng.uniform(0.15, 0.3)) if kind == "bookshelf_small" else float(rng.uniform(-0.3, 0.05))
            )
            for b in range(boards):
                board(f"shelf_{b}", z0 + b * gap)
                if b < boards - 1:
                    surfaces.append(z0 + b * gap + t / 2)
            if kind == "bookshelf_thin":
                for leg, (dx, dy) in enumerate(((-1, -1), (-1, 1), (1, -1), (1, 1))):
                    x, y = local(dx * (depth / 2 - 0.02), dy * (width / 2 - 0.02))
                    z_lo = min(z0, -0.6)
                    obstacles.append(
                        box_obstacle(
                            f"leg_{leg}",
                            (x, y, (z_lo + z0 + (boards - 1) * gap) / 2),
                            (0.04, 0.04, z0 + (boards - 1) * gap - z_lo),
                            yaw,
                        )
                    )
            else:
                sides(z0, z0 + (boards - 1) * gap)
        elif kind == "box":
            base = float(rng.uniform(-0.5, -0.35))
            height = float(rng.uniform(0.55, 0.7))
            board("box_base", base)
            sides(base, base + height)
            for name, dx in (("box_front", -depth / 2), ("box_back", depth / 2)):
                x, y = local(dx, 0.0)
                h = height - (0.1 if name == "box_front" else 0.0)
                obstacles.append(box_obstacle(name, (x, y, base + h / 2), (t, width, h), yaw))
            x, y = local(depth / 2 * 0.3, 0.0)
            lid_pitch = float(rng.uniform(0.5, 0.9))  # the lid leans back, open toward the robot
            qw, qy = math.cos(lid_pitch / 2), math.sin(lid_pitch / 2)
            cz, sz = math.cos(yaw / 2), math.sin(yaw / 2)
            quaternion = (cz * qw, -sz * qy, cz * qy, sz * qw)  # yaw about z, then pitch about the box's y
            obstacles.append(
                Obstacle(ShapeKind.BOX, (depth, width, t), (x, y, base + height + 0.2), quaternion, "box_lid")
            )
            surfaces.append(base + t / 2)
        else:  # table_pick
            top = float(rng.uniform(0.1, 0.25))
            board("table_top", top)
            for leg, (dx, dy) in enumerate(((-1, -1), (-1, 1), (1, -1), (1, 1))):
                x, y = local(dx * (depth / 2 - 0.05), dy * (width / 2 - 0.05))
                obstacles.append(
                    box_obstacle(f"table_leg_{leg}", (x, y, (top - 0.7) / 2), (0.05, 0.05, top + 0.7), yaw)
                )
            surfaces.append(top + t / 2)
            for i in range(int(rng.integers(2, 6))):
                x, y = local(
                    float(rng.uniform(-depth / 2 + 0.1, depth / 2 - 0.1)),
                    float(rng.uniform(-width / 2 + 0.1, width / 2 - 0.1)),
                )
                if rng.random() < 0.5:
                    r, h = float(rng.uniform(0.03, 0.06)), float(rng.uniform(0.2, 0.4))
                    obstacles.append(
                        Obstacle(ShapeKind.CYLINDER, (r, h), (x, y, top + t / 2 + h / 2), name=f"object{i}")
                    )
                else:
                    size = (
                        float(rng.uniform(0.02, 0.25)),
                        float(rng.uniform(0.02, 0.25)),
                        float(rng.uniform(0.2, 0.4)),
                    )
                    obstacles.append(
                        box_obstacle(
                            f"object{i}",
                            (x, y, top + t / 2 + size[2] / 2),
                            size,
                            float(rng.uniform(-math.pi, math.pi)),
                        )
                    )
        cans = (
            int(rng.integers(1, 4))
            if kind in ("bookshelf_small", "box", "table_pick")
            else int(rng.integers(4, 10))
        )
        for i in range(cans):
            z = surfaces[int(rng.integers(len(surfaces)))]
            # a hand's width (0.21 m) from the sides, so that it fits around the can; as deep as the sets'
            # grasped cans stand: 0.07-0.32 m behind a shelf's front edge (a thin shelf's: 0.07-0.16 m), a
            # box's at its centre
            if kind == "box":
                dx = float(rng.uniform(-0.05, 0.05))
            else:
                dx = -depth / 2 + float(rng.uniform(0.07, 0.16 if kind == "bookshelf_thin" else 0.32))
            x, y = local(dx, float(rng.uniform(-width / 2 + 0.16, width / 2 - 0.16)))
            h = float(rng.uniform(0.12, 0.14))
            name = f"can_top{i}" if kind == "box" else f"can{i}"  # a box's cans are grasped from above
            obstacles.append(Obstacle(ShapeKind.CYLINDER, (0.03, h), (x, y, z + h / 2), name=name))
        return obstacles


def clutter_clear_of(
    walls: list[Obstacle], num_blocks: int, dim: int, height: float, rng: np.random.Generator
) -> list[Obstacle]:
    """``num_blocks`` boxes 3 x 3 m across and ``height`` tall, centres uniform in [-18, 18]^dim (z = 0 in
    2-D), each drawn until it lies outside the box 4 m around ``walls`` (so no clutter narrows a mouth)."""
    corners = np.array(
        [
            np.asarray(o.position[:dim]) + sign * np.asarray(o.size[:dim]) / 2
            for o in walls
            for sign in (-1, 1)
        ]
    )
    lo, hi = corners.min(axis=0) - 4.0, corners.max(axis=0) + 4.0
    blocks: list[Obstacle] = []
    while len(blocks) < num_blocks:
        c = rng.uniform(-18.0, 18.0, size=dim)
        if np.any(c + 1.5 < lo) or np.any(c - 1.5 > hi):
            centre = (float(c[0]), float(c[1]), float(c[2]) if dim == 3 else 0.0)
            blocks.append(box_obstacle(f"block{len(blocks)}", centre, (3.0, 3.0, height)))
    return blocks


class Traps2D(SceneFamily):
    """Two traps back to back, their mouths facing away from each other and narrowed to a slot 2-3 m wide: a
    query starts at the back of one trap and ends at the back of the other, so both ends of the way lead away
    from the straight line (out through one slot, round the outside, in through the other). The traps' depth,
    width, gap, slot and axis are random (walls 1 m thick, axis-aligned), with three 3 x 3 blocks of clutter,
    in [-20, 20]².
    Queries come from :func:`mnp_drake.queries.trap_queries`."""

    name = "traps2d"
    robots = ("point2d",)
    workspace_dim = 2
    num_blocks = 3
    width = (5.0, 8.0)
    depth = (10.0, 15.0)
    gap = (2.0, 5.0)
    slot = (2.0, 3.0)
    wall = 1.0
    height = 2.0

    def _generate(self, rng: np.random.Generator) -> list[Obstacle]:
        obstacles: list[Obstacle] = []
        axis = np.array([(1.0, 0.0), (0.0, 1.0)][int(rng.integers(2))])
        side = np.array([-axis[1], axis[0]])
        centre = rng.uniform(-1.0, 1.0, size=2) + side * rng.uniform(-6.0, 6.0)
        gap = float(rng.uniform(*self.gap))
        for k, sign in enumerate((-1.0, 1.0)):  # trap0 opens toward -axis, trap1 toward +axis
            width, depth = float(rng.uniform(*self.width)), float(rng.uniform(*self.depth))
            opening = sign * axis
            back = centre + opening * (gap / 2 + self.wall / 2)
            c = back + opening * (self.wall / 2 + depth / 2)
            slot = float(rng.uniform(*self.slot))
            lip = (width - slot) / 2
            mouth = c + opening * (depth / 2 - self.wall / 2)
            walls = {
                "back": (back, width + 2 * self.wall, self.wall),
                "left": (c + side * (width / 2 + self.wall / 2), self.wall, depth),
                "right": (c - side * (width / 2 + self.wall / 2), self.wall, depth),
                "lipleft": (mouth + side * (slot / 2 + lip / 2), lip, self.wall),
                "lipright": (mouth - side * (slot / 2 + lip / 2), lip, self.wall),
            }
            for part, (position, across, along) in walls.items():
                size = np.abs(side * across + axis * along)
                xyz = (float(position[0]), float(position[1]), 0.0)
                obstacles.append(box_obstacle(f"trap{k}_{part}", xyz, (*size, self.height)))
        return obstacles + clutter_clear_of(obstacles, self.num_blocks, 2, self.height, rng)


class WideTraps2D(Traps2D):
    """:class:`Traps2D` for the planar rigid body (4 x 2 m): traps 7-10 m wide and 8-11 m deep, their slots
    4-5 m wide (a slot 3-4 m wide, which the body passes only turned along it, left RRT-Connect at 0.86 of the
    queries in 5 s), the pair short enough to leave the body room to turn between each mouth and the
    workspace's edge."""

    name = "traps2d_wide"
    robots = ("rigid2d",)
    width = (7.0, 10.0)
    depth = (8.0, 11.0)
    slot = (4.0, 5.0)


class Traps3D(SceneFamily):
    """:class:`Traps2D` in three dimensions, for the 3-D point: two box-shaped cups back to back along a
    random axis, their mouths facing away from each other and narrowed to a square hole 2.5-3.5 m wide (walls
    1 m thick). A query starts at the back of one cup and ends at the back of the other, so the way leaves
    through one hole, goes round the outside and enters the other. The cups' width, depth, gap and hole are
    random, with three 3 m cubes of clutter clear of them, in [-20, 20]³.
    Queries come from :func:`mnp_drake.queries.trap_queries`."""

    name = "traps3d"
    robots = ("point3d",)
    workspace_dim = 3
    num_blocks = 3
    width = (6.0, 9.0)
    depth = (10.0, 14.0)
    gap = (2.0, 5.0)
    slot = (2.5, 3.5)
    wall = 1.0

    def _generate(self, rng: np.random.Generator) -> list[Obstacle]:
        obstacles: list[Obstacle] = []
        frame = np.eye(3)[rng.permutation(3)]  # the cups' axis and the two directions across it
        axis, side, up = frame
        centre = rng.uniform(-1.0, 1.0, size=3) + side * rng.uniform(-5.0, 5.0) + up * rng.uniform(-5.0, 5.0)
        gap, w = float(rng.uniform(*self.gap)), self.wall
        for k, sign in enumerate((-1.0, 1.0)):  # cup0 opens toward -axis, cup1 toward +axis
            width, depth = float(rng.uniform(*self.width)), float(rng.uniform(*self.depth))
            opening = sign * axis
            back = centre + opening * (gap / 2 + w / 2)
            c = back + opening * (w / 2 + depth / 2)
            hole = float(rng.uniform(*self.slot))
            lip = (width - hole) / 2
            mouth = c + opening * (depth / 2 - w / 2)
            # (centre, extent along side, along up, along the axis)
            walls = {
                "back": (back, width + 2 * w, width + 2 * w, w),
                "left": (c + side * (width / 2 + w / 2), w, width + 2 * w, depth),
                "right": (c - side * (width / 2 + w / 2), w, width + 2 * w, depth),
                "top": (c + up * (width / 2 + w / 2), width, w, depth),
                "bottom": (c - up * (width / 2 + w / 2), width, w, depth),
                "lipleft": (mouth + side * (hole / 2 + lip / 2), lip, width, w),
                "lipright": (mouth - side * (hole / 2 + lip / 2), lip, width, w),
                "liptop": (mouth + up * (hole / 2 + lip / 2), hole, lip, w),
                "lipbottom": (mouth - up * (hole / 2 + lip / 2), hole, lip, w),
            }
            for part, (position, across, high, along) in walls.items():
                size = side * across + up * high + axis * along
                obstacles.append(
                    box_obstacle(f"trap{k}_{part}", tuple(map(float, position)), tuple(map(float, size)))
                )
        return obstacles + clutter_clear_of(obstacles, self.num_blocks, 3, 3.0, rng)


FAMILIES: dict[str, SceneFamily] = {
    f.name: f
    for f in (
        Simple2D(),
        Complex3D(),
        Traps2D(),
        WideTraps2D(),
        Traps3D(),
        PandaCubes(),
        PandaShelves(),
        PandaMBM(),
    )
}


def get_family(name: str) -> SceneFamily:
    """The scene family ``name``, or the family file (YAML, :mod:`mnp_drake.family_files`) at that path;
    raises ValueError listing the built-in families otherwise."""
    if name in FAMILIES:
        return FAMILIES[name]
    if str(name).endswith((".yaml", ".yml")):
        from mnp_drake.family_files import load_family  # family_files builds on this module

        return load_family(name)
    raise ValueError(
        f"family: unknown scene family {name!r}; expected one of {', '.join(FAMILIES)} or a family file "
        "(.yaml)"
    )


def make_scene(family: str, index: int) -> Scene:
    """Environment ``index`` of scene family ``family``."""
    return get_family(family).make(index)
