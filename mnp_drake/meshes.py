"""Meshes in the formats robot descriptions ship, for Drake: Drake reads OBJ, glTF and VTK; STL and DAE
(Collada) meshes are converted once to OBJ with trimesh (:mod:`mnp_drake.descriptions` rewrites the model to
use them).

Converted models, sphere models and distance tables go to one cache folder (``$MNP_DRAKE_CACHE``, else
``$XDG_CACHE_HOME/mnp_drake``, else ``~/.cache/mnp_drake``), so each is made once, the original files are
never written, and nothing is fetched from a network.
"""

from __future__ import annotations

import logging
import os
from pathlib import Path

from mnp_drake.files import atomic_write_text

logger = logging.getLogger(__name__)

CONVERTED_SUFFIXES = (".stl", ".dae")
"""Mesh formats converted to OBJ (Drake reads .obj, .gltf and .vtk itself)."""


def cache_dir() -> Path:
    """The folder converted models, sphere models and distance tables are kept in."""
    if os.environ.get("MNP_DRAKE_CACHE"):
        return Path(os.environ["MNP_DRAKE_CACHE"])
    base = Path(os.environ["XDG_CACHE_HOME"]) if os.environ.get("XDG_CACHE_HOME") else Path.home() / ".cache"
    return base / "mnp_drake"


def convert_mesh(source: Path, target: Path) -> None:
    """Write mesh ``source`` (STL, DAE, or any format trimesh reads) to ``target`` as OBJ, atomically."""
    import trimesh

    try:
        mesh = trimesh.load(source, force="mesh")
    except Exception as exc:  # trimesh raises many types for unreadable files
        raise ValueError(f"model: cannot read mesh {source}: {exc}") from None
    if mesh.is_empty:
        raise ValueError(f"model: mesh {source} has no triangles")
    text = trimesh.exchange.obj.export_obj(mesh, include_normals=False, include_texture=False)
    atomic_write_text(target, text)
