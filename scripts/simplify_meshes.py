"""Simplify OBJ visual meshes (each material's triangles apart, so the colours stay) with fast-simplification.

    pip install fast-simplification
    python scripts/simplify_meshes.py SOURCE_DIR robots/panda/meshes/visual --keep 0.15

How the shipped Panda visual meshes were made from Franka's (robots/panda/meshes/NOTICE.md). Meshcat drops an
OBJ of more than about 1.5 MB from a static HTML replay, and the package stays small. Texture coordinates and
normals are remade (area-weighted vertex normals: Drake's VTK renderer needs them); the .mtl files are copied
as they are.
"""

from __future__ import annotations

import argparse
import shutil
from pathlib import Path

import numpy as np


def read_obj(path: Path) -> tuple[str | None, np.ndarray, list[tuple[str | None, np.ndarray]]]:
    """(mtllib, vertices (V, 3), [(material, triangles (F, 3) zero-based)]) of an OBJ file; polygons are
    fanned."""
    mtllib, verts, groups = None, [], [(None, [])]
    for line in path.read_text().splitlines():
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "mtllib":
            mtllib = parts[1]
        elif parts[0] == "v":
            verts.append([float(x) for x in parts[1:4]])
        elif parts[0] == "usemtl":
            groups.append((parts[1], []))
        elif parts[0] == "f":
            idx = [int(p.split("/")[0]) for p in parts[1:]]
            idx = [i - 1 if i > 0 else len(verts) + i for i in idx]
            groups[-1][1].extend([idx[0], idx[k], idx[k + 1]] for k in range(1, len(idx) - 1))
    return mtllib, np.asarray(verts), [(m, np.asarray(f, dtype=np.int64)) for m, f in groups if f]


def vertex_normals(verts: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Unit area-weighted vertex normals (V, 3) of a triangle mesh."""
    face_normals = np.cross(verts[faces[:, 1]] - verts[faces[:, 0]], verts[faces[:, 2]] - verts[faces[:, 0]])
    normals = np.zeros_like(verts)
    for k in range(3):
        np.add.at(normals, faces[:, k], face_normals)
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    return np.where(length > 1e-12, normals / np.maximum(length, 1e-12), np.array([0.0, 0.0, 1.0]))


def simplify_obj(source: Path, target: Path, keep: float) -> tuple[int, int]:
    """Write ``source`` simplified to about ``keep`` of its triangles; returns (triangles before, after)."""
    import fast_simplification

    mtllib, verts, groups = read_obj(source)
    lines = [f"# simplified from {source.name} by scripts/simplify_meshes.py (keep {keep:g})"]
    if mtllib:
        lines.append(f"mtllib {mtllib}")
    offset, before, after = 0, 0, 0
    for material, faces in groups:
        used = np.unique(faces)
        local = np.searchsorted(used, faces)
        v, f = verts[used], local
        if len(f) > 50:
            v, f = fast_simplification.simplify(
                v.astype(np.float64), f.astype(np.int64), target_reduction=1.0 - keep
            )
        before, after = before + len(faces), after + len(f)
        if material:
            lines.append(f"usemtl {material}")
        lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in v]
        lines += [f"vn {x:.4f} {y:.4f} {z:.4f}" for x, y, z in vertex_normals(v, f)]
        lines += [
            f"f {a + o}//{a + o} {b + o}//{b + o} {c + o}//{c + o}" for a, b, c in f for o in (1 + offset,)
        ]
        offset += len(v)
    target.write_text("\n".join(lines) + "\n")
    return before, after


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("source", type=Path, help="folder of .obj (+ .mtl) files")
    parser.add_argument("target", type=Path, help="output folder")
    parser.add_argument("--keep", type=float, default=0.15, help="share of the triangles to keep")
    args = parser.parse_args()
    args.target.mkdir(parents=True, exist_ok=True)
    for obj in sorted(args.source.glob("*.obj")):
        before, after = simplify_obj(obj, args.target / obj.name, args.keep)
        mtl = obj.with_suffix(".mtl")
        if mtl.is_file() and mtl.resolve() != (args.target / mtl.name).resolve():
            shutil.copyfile(mtl, args.target / mtl.name)
        print(
            f"{obj.name}: {before} -> {after} triangles, {obj.stat().st_size / 1e6:.2f} -> "
            f"{(args.target / obj.name).stat().st_size / 1e6:.2f} MB"
        )


if __name__ == "__main__":
    main()
