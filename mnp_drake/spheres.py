"""A conservative sphere model of a robot, derived from its Drake collision geometry.

Every collision shape of a robot body is covered by *outer* spheres: every point of the shape lies inside one
of them (a proof, not a fit: each sphere encloses the vertices of a convex polytope that contains its part of
the shape). Each shape also gets *inner* spheres, which lie wholly inside the shape. The compiled checker
(:mod:`mnp_drake.fastcheck`) calls a configuration free when every outer sphere is clear of everything by the
padding, in collision when an inner sphere is not, and asks Drake about everything in between.

How a convex shape is covered: its outer polytope (the shape itself for a box or a convex mesh; a
circumscribed prism or polytope for a cylinder or an ellipsoid) is cut by a grid of cells along its principal
axes, each cell clipped exactly (a half-space intersection) and enclosed by one ball around the clipped
vertices. The cell size is the largest that keeps the number of cells within
:attr:`SphereFit.max_spheres_per_shape`. Spheres and capsules are covered exactly. A non-convex mesh is
covered through its convex hull, the geometry Drake's distance and collision queries use for it.

The cover of each shape is cached on disk (``$MNP_DRAKE_CACHE/spheres``, see
:func:`mnp_drake.meshes.cache_dir`) under the hash of the shape and of the fit's parameters.
"""

from __future__ import annotations

import hashlib
import io
import logging
from dataclasses import dataclass

import numba
import numpy as np
from pydrake.geometry import Box, Capsule, Convex, Cylinder, Ellipsoid, Mesh, Sphere
from scipy.spatial import ConvexHull, QhullError

from mnp_drake.files import atomic_write
from mnp_drake.meshes import cache_dir

logger = logging.getLogger(__name__)

_CACHE_VERSION = 2
_TIGHT = 1e-9
"""Slack (m) added to every outer radius and taken off every inner one, for rounding."""


@dataclass(frozen=True)
class SphereFit:
    """How finely shapes are covered.

    Attributes:
        max_spheres_per_shape: the most root spheres one shape gets.
        levels: depth of each shape's sphere tree: every sphere below the roots covers one part of its
            parent's cell (the cell halved along its long sides); the leaves fit tightest, and only where a
            parent is not clear are its children checked.
        prism_sides: sides of the polygon a cylinder's cross-section (and the polytope of an ellipsoid's) is
            bounded by; the outer one circumscribes it, the inner one is inscribed.
    """

    max_spheres_per_shape: int = 8
    levels: int = 3
    prism_sides: int = 16

    def __post_init__(self) -> None:
        if self.max_spheres_per_shape < 1:
            raise ValueError(f"max_spheres_per_shape: expected >= 1, got {self.max_spheres_per_shape}")
        if not 1 <= self.levels <= 5:
            raise ValueError(f"levels: expected 1 to 5, got {self.levels}")
        if self.prism_sides < 6:
            raise ValueError(f"prism_sides: expected >= 6, got {self.prism_sides}")


@dataclass(frozen=True)
class ShapeCover:
    """The sphere tree of one shape, in the shape's own frame.

    Attributes:
        spheres: (N, 8) rows: the outer sphere (x, y, z, radius), which contains the node's part of the shape,
            and the node's inner sphere (x, y, z, radius), which lies inside the shape (radius < 0: none).
        children: (N, 2) int rows (first child, number of children); leaves have no children. Children follow
            their parent; the roots are the nodes no other node names.
        roots: the number of roots (the first rows).
    """

    spheres: np.ndarray
    children: np.ndarray
    roots: int

    @property
    def leaves(self) -> np.ndarray:
        """The leaves' outer spheres (L, 4): together they cover the shape."""
        return self.spheres[self.children[:, 1] == 0, :4]

    def transformed(self, rotation: np.ndarray, translation: np.ndarray) -> ShapeCover:
        """The same tree in another frame, X = (rotation (3, 3), translation (3,))."""
        s = self.spheres.copy()
        s[:, 0:3] = s[:, 0:3] @ rotation.T + translation
        s[:, 4:7] = s[:, 4:7] @ rotation.T + translation
        return ShapeCover(s, self.children, self.roots)


class _Tree:
    """Builds a ShapeCover breadth first, so that each node's children are contiguous."""

    def __init__(self) -> None:
        self.rows: list[list[float]] = []
        self.kids: list[list[int]] = []

    def add(self, outer: tuple, inner: tuple | None) -> int:
        self.rows.append([*outer, *(inner if inner is not None else (0.0, 0.0, 0.0, -1.0))])
        self.kids.append([0, 0])
        return len(self.rows) - 1

    def cover(self, roots: int) -> ShapeCover:
        return ShapeCover(
            np.asarray(self.rows, dtype=float).reshape(-1, 8),
            np.asarray(self.kids, dtype=np.int64).reshape(-1, 2),
            roots,
        )


def _hull_of(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(vertices (k, 3), planes (m, 4) rows n·x <= d as (n, d), n unit) of the convex hull of ``points``."""
    hull = ConvexHull(points)
    planes = np.c_[hull.equations[:, :3], -hull.equations[:, 3]]
    return points[hull.vertices], planes


def _polygon(radius: float, sides: int, circumscribed: bool) -> np.ndarray:
    angles = 2 * np.pi * (np.arange(sides) + 0.5) / sides
    r = radius / np.cos(np.pi / sides) if circumscribed else radius
    return r * np.stack([np.cos(angles), np.sin(angles)], axis=1)


def _sphere_directions(sides: int) -> np.ndarray:
    """Unit directions on a latitude/longitude grid, poles included, about ``sides`` around the equator."""
    rings = max(3, sides // 2)
    out = [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]]
    for lat in np.pi * (np.arange(1, rings) / rings - 0.5):
        for lon in 2 * np.pi * np.arange(sides) / sides:
            out.append([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)])
    return np.asarray(out)


def _shape_polytopes(shape, fit: SphereFit) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For a convex (or hulled) shape: the outer polytope's vertices and planes, a superset of the shape, and
    the inner polytope's planes, a subset of it."""
    if isinstance(shape, Box):
        half = 0.5 * np.array([shape.width(), shape.depth(), shape.height()])
        vertices, planes = _hull_of(
            np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * half
        )
        return vertices, planes, planes
    if isinstance(shape, Cylinder):
        h = 0.5 * shape.length()

        def prism(ring):
            return np.concatenate([np.c_[ring, np.full(len(ring), z)] for z in (-h, h)])

        outer_v, outer_p = _hull_of(prism(_polygon(shape.radius(), fit.prism_sides, True)))
        _, inner_p = _hull_of(prism(_polygon(shape.radius(), fit.prism_sides, False)))
        return outer_v, outer_p, inner_p
    if isinstance(shape, Ellipsoid):
        axes = np.array([shape.a(), shape.b(), shape.c()])
        surface = _sphere_directions(fit.prism_sides) * axes
        _, inner_p = _hull_of(surface)
        normals = surface / axes**2
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        tangent = np.c_[normals, np.einsum("ij,ij->i", normals, surface)]
        box = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * axes
        outer_v = _clip(box, tangent)
        return outer_v, _hull_of(outer_v)[1], inner_p
    if isinstance(shape, (Convex, Mesh)):
        hull = shape.GetConvexHull()
        points = np.array([hull.vertex(i) for i in range(hull.num_vertices())])
        vertices, planes = _hull_of(points)
        return vertices, planes, planes
    raise ValueError(f"shape: no sphere cover for a {type(shape).__name__}")


def _clip(vertices: np.ndarray, planes: np.ndarray) -> np.ndarray | None:
    """Vertices of conv(``vertices``) ∩ {x : n·x <= d for every plane row (n, d)}; None where it is empty.

    Each plane keeps the points inside it and adds the crossing of every segment from a point inside to a
    point outside: the vertices of the clipped polytope are among those (a vertex inside, or an edge's
    crossing), and every added point lies in it, so the hull is exact. Points not on the hull are dropped as
    it goes."""
    points = vertices
    for n, d in zip(planes[:, :3], planes[:, 3]):
        side = points @ n - d
        inside, outside = side <= 1e-12, side > 1e-12
        if not inside.any():
            return None
        if outside.any():
            a, b = points[inside], points[outside]
            sa, sb = side[inside][:, None], side[outside][None, :]
            t = sa / (sa - sb)
            crossings = (a[:, None, :] + t[..., None] * (b[None, :, :] - a[:, None, :])).reshape(-1, 3)
            points = np.concatenate([a, crossings])
            try:
                points = points[ConvexHull(points).vertices]
            except (QhullError, ValueError):
                points = np.unique(np.round(points, 12), axis=0)
    return points


def enclosing_ball(points: np.ndarray, iterations: int = 100) -> tuple[np.ndarray, float]:
    """A ball (centre (3,), radius) that contains every point of ``points`` (k, 3): a near-minimal one
    (Bădoiu–Clarkson iterations from the bounding box's centre); the radius is the exact largest distance."""
    points = np.ascontiguousarray(points, dtype=float)
    centre, radius = _enclosing_ball(points, 0.5 * (points.min(axis=0) + points.max(axis=0)), iterations)
    return centre, float(radius)


@numba.njit(cache=True)
def _enclosing_ball(points, centre, iterations):
    best = centre.copy()
    best_r = np.inf
    for i in range(iterations + 1):
        far, far_d = 0, -1.0
        for k in range(points.shape[0]):
            d = (
                (points[k, 0] - centre[0]) ** 2
                + (points[k, 1] - centre[1]) ** 2
                + (points[k, 2] - centre[2]) ** 2
            )
            if d > far_d:
                far, far_d = k, d
        r = np.sqrt(far_d)
        if r < best_r:
            best, best_r = centre.copy(), r
        centre = centre + (points[far] - centre) / (i + 2)
    return best, best_r


def _grid_counts(extents: np.ndarray, budget: int) -> np.ndarray:
    """Cells along each extent: the smallest cell edge whose grid has at most ``budget`` cells."""
    longest = float(extents.max())
    if longest <= 0:
        return np.ones(3, dtype=int)
    for cells_along_longest in range(budget, 0, -1):
        edge = longest / cells_along_longest
        counts = np.maximum(1, np.ceil(extents / edge - 1e-9)).astype(int)
        if counts.prod() <= budget:
            return counts
    return np.ones(3, dtype=int)


def _cover_polytope(
    vertices: np.ndarray, planes: np.ndarray, inner_planes: np.ndarray, fit: SphereFit
) -> ShapeCover:
    mean = vertices.mean(axis=0)
    _, _, axes = np.linalg.svd(vertices - mean, full_matrices=True)
    local = (vertices - mean) @ axes.T
    lo, hi = local.min(axis=0), local.max(axis=0)
    counts = _grid_counts(hi - lo, fit.max_spheres_per_shape)
    edges = [np.linspace(lo[k], hi[k], counts[k] + 1) for k in range(3)]

    def node(cell_lo: np.ndarray, cell_hi: np.ndarray, within: np.ndarray):
        """(outer sphere, inner sphere, clipped vertices) of the shape's part in a cell of the principal
        frame, ``within`` the vertices of a polytope that holds that part; None where it is empty."""
        cell = np.concatenate([np.c_[axes, cell_hi + axes @ mean], np.c_[-axes, -(cell_lo + axes @ mean)]])
        clipped = _clip(within, cell)
        if clipped is None:
            return None
        centre, radius = enclosing_ball(clipped)
        middle = clipped.mean(axis=0)
        depth = float(np.min(inner_planes[:, 3] - inner_planes[:, :3] @ middle))
        inner = (*middle, depth - _TIGHT) if depth > 2 * _TIGHT else None
        return (*centre, radius + _TIGHT), inner, clipped

    tree = _Tree()
    frontier = []
    for i in range(counts[0]):
        for j in range(counts[1]):
            for k in range(counts[2]):
                c_lo = np.array([edges[0][i], edges[1][j], edges[2][k]])
                c_hi = np.array([edges[0][i + 1], edges[1][j + 1], edges[2][k + 1]])
                made = node(c_lo, c_hi, vertices)
                if made is not None:
                    frontier.append((tree.add(*made[:2]), c_lo, c_hi, made[2]))
    roots = len(tree.rows)
    for _ in range(fit.levels - 1):
        next_frontier = []
        for parent, c_lo, c_hi, part in frontier:
            extent = c_hi - c_lo
            split = extent > 0.5 * extent.max()
            pieces = [
                [(c_lo[a], c_hi[a])]
                if not split[a]
                else [(c_lo[a], 0.5 * (c_lo[a] + c_hi[a])), (0.5 * (c_lo[a] + c_hi[a]), c_hi[a])]
                for a in range(3)
            ]
            first = len(tree.rows)
            for x in pieces[0]:
                for y in pieces[1]:
                    for z in pieces[2]:
                        s_lo, s_hi = np.array([x[0], y[0], z[0]]), np.array([x[1], y[1], z[1]])
                        made = node(s_lo, s_hi, part)
                        if made is not None:
                            next_frontier.append((tree.add(*made[:2]), s_lo, s_hi, made[2]))
            tree.kids[parent] = [first, len(tree.rows) - first]
        frontier = next_frontier
    return tree.cover(roots)


def _cover_capsule(radius: float, length: float, fit: SphereFit) -> ShapeCover:
    """The two end balls (exact: they hold the caps) and, for the cylindrical part, balls over ever shorter
    pieces of the axis: a piece of length s is covered by a ball of radius sqrt(r² + (s/2)²) at its middle."""
    h = 0.5 * length
    tree = _Tree()
    for z in (-h, h):
        tree.add((0.0, 0.0, z, radius + _TIGHT), (0.0, 0.0, z, radius - _TIGHT))
    n = max(1, fit.max_spheres_per_shape - 2)
    frontier = []
    for k in range(n):
        z0, z1 = -h + 2 * h * k / n, -h + 2 * h * (k + 1) / n
        frontier.append((tree.add(*_capsule_piece(radius, z0, z1)), z0, z1))
    roots = len(tree.rows)
    for _ in range(fit.levels - 1):
        next_frontier = []
        for parent, z0, z1 in frontier:
            first = len(tree.rows)
            for a, b in ((z0, 0.5 * (z0 + z1)), (0.5 * (z0 + z1), z1)):
                next_frontier.append((tree.add(*_capsule_piece(radius, a, b)), a, b))
            tree.kids[parent] = [first, 2]
        frontier = next_frontier
    return tree.cover(roots)


def _capsule_piece(radius: float, z0: float, z1: float) -> tuple[tuple, tuple]:
    mid = 0.5 * (z0 + z1)
    return (0.0, 0.0, mid, float(np.hypot(radius, 0.5 * (z1 - z0))) + _TIGHT), (
        0.0,
        0.0,
        mid,
        radius - _TIGHT,
    )


def _shape_key(shape, fit: SphereFit) -> str:
    digest = hashlib.sha256(f"v{_CACHE_VERSION}|{fit}|{type(shape).__name__}|".encode())
    if isinstance(shape, (Convex, Mesh)):
        hull = shape.GetConvexHull()
        digest.update(np.array([hull.vertex(i) for i in range(hull.num_vertices())]).tobytes())
    else:
        digest.update(repr(_shape_parameters(shape)).encode())
    return digest.hexdigest()[:24]


def _shape_parameters(shape) -> tuple[float, ...]:
    if isinstance(shape, Box):
        return (shape.width(), shape.depth(), shape.height())
    if isinstance(shape, Sphere):
        return (shape.radius(),)
    if isinstance(shape, (Cylinder, Capsule)):
        return (shape.radius(), shape.length())
    if isinstance(shape, Ellipsoid):
        return (shape.a(), shape.b(), shape.c())
    raise ValueError(f"shape: no sphere cover for a {type(shape).__name__}")


def _fit_shape(shape, fit: SphereFit) -> ShapeCover:
    if isinstance(shape, Sphere):
        tree = _Tree()
        r = shape.radius()
        tree.add((0.0, 0.0, 0.0, r + _TIGHT), (0.0, 0.0, 0.0, r - _TIGHT))
        return tree.cover(1)
    if isinstance(shape, Capsule):
        return _cover_capsule(shape.radius(), shape.length(), fit)
    vertices, planes, inner_planes = _shape_polytopes(shape, fit)
    return _cover_polytope(vertices, planes, inner_planes, fit)


def cover_shape(shape, fit: SphereFit = SphereFit()) -> ShapeCover:
    """The spheres of one Drake shape (Box, Sphere, Cylinder, Capsule, Ellipsoid, Convex, Mesh) in its own
    frame, from the disk cache when this shape was covered before; ValueError for a shape that cannot be
    covered (a HalfSpace, or a mesh Drake cannot hull)."""
    key = _shape_key(shape, fit)
    path = cache_dir() / "spheres" / f"{key}.npz"
    if path.is_file():
        try:
            with np.load(path) as data:
                return ShapeCover(data["spheres"], data["children"], int(data["roots"]))
        except (OSError, ValueError, KeyError):
            logger.warning("sphere cache %s is unreadable; fitting again", path.name)
    cover = _fit_shape(shape, fit)

    def write(f) -> None:
        buffer = io.BytesIO()
        np.savez(buffer, spheres=cover.spheres, children=cover.children, roots=cover.roots)
        f.write(buffer.getvalue())

    try:
        atomic_write(path, write)
    except OSError as exc:
        logger.debug("cannot cache sphere cover %s: %s", path, exc)
    return cover
