"""Meshes in the formats robot descriptions ship, for Drake: Drake reads OBJ, glTF and VTK; STL and DAE (Collada)
meshes are converted once to OBJ with trimesh, and the model file is rewritten to use them.

The converted model and its meshes go to a cache folder keyed by the content of the model and its meshes
(``$MNP_DRAKE_CACHE``, else ``$XDG_CACHE_HOME/mnp_drake``, else ``~/.cache/mnp_drake``), so a robot is converted
once, the original files are never written, and nothing is fetched from a network.
"""

from __future__ import annotations

import hashlib
import logging
import os
import xml.etree.ElementTree as ET
from pathlib import Path

from mnp_drake.files import atomic_write, atomic_write_text

logger = logging.getLogger(__name__)

CONVERTED_SUFFIXES = (".stl", ".dae")
"""Mesh formats converted to OBJ (Drake reads .obj, .gltf and .vtk itself)."""


def cache_dir() -> Path:
    """The folder converted models are kept in."""
    if os.environ.get("MNP_DRAKE_CACHE"):
        return Path(os.environ["MNP_DRAKE_CACHE"])
    base = Path(os.environ["XDG_CACHE_HOME"]) if os.environ.get("XDG_CACHE_HOME") else Path.home() / ".cache"
    return base / "mnp_drake"


def _resolve_uri(uri: str, model_path: Path) -> Path:
    """A mesh reference of a model file as a path: relative (to the model), absolute, file:// or package://."""
    if uri.startswith("file://"):
        return Path(uri[len("file://") :])
    if uri.startswith("package://"):
        from pydrake.multibody.parsing import PackageMap

        package, _, rest = uri[len("package://") :].partition("/")
        packages = PackageMap()
        packages.PopulateUpstreamToDirectory(str(model_path.parent))
        if not packages.Contains(package):
            raise ValueError(f"model: {model_path.name}: mesh {uri!r}: no package.xml of package {package!r} above the model file")
        return Path(packages.GetPath(package)) / rest
    path = Path(uri)
    return path if path.is_absolute() else model_path.parent / path


def _mesh_elements(root: ET.Element) -> list[tuple[ET.Element, str]]:
    """(element, attribute or "" for text) of every mesh reference: URDF ``<mesh filename>``, SDF ``<mesh><uri>``."""
    out = []
    for mesh in root.iter("mesh"):
        if mesh.get("filename") is not None:
            out.append((mesh, "filename"))
        uri = mesh.find("uri")
        if uri is not None and uri.text:
            out.append((uri, ""))
    return out


def _convert(source: Path, target: Path) -> None:
    import trimesh

    try:
        mesh = trimesh.load(source, force="mesh")
    except Exception as exc:  # trimesh raises many types for unreadable files
        raise ValueError(f"model: cannot read mesh {source}: {exc}") from None
    if mesh.is_empty:
        raise ValueError(f"model: mesh {source} has no triangles")
    text = trimesh.exchange.obj.export_obj(mesh, include_normals=False, include_texture=False)
    atomic_write_text(target, text)


def drake_readable_model(model_path: Path) -> Path:
    """``model_path`` itself when Drake reads all its meshes; else a copy in the cache whose STL/DAE meshes are
    converted to OBJ and whose other mesh references are made absolute."""
    try:
        tree = ET.parse(model_path)
    except ET.ParseError as exc:
        raise ValueError(f"model: {model_path} is not valid XML: {exc}") from None
    refs = _mesh_elements(tree.getroot())
    values = [(el, attr, el.get(attr) if attr else el.text.strip()) for el, attr in refs]
    if not any(Path(v.split("?")[0]).suffix.lower() in CONVERTED_SUFFIXES for _, _, v in values):
        return model_path
    digest = hashlib.sha256(model_path.read_bytes())
    sources = []
    for _, _, value in values:
        path = _resolve_uri(value, model_path)
        if not path.is_file():
            raise ValueError(f"model: {model_path.name}: mesh {value!r} not found ({path})")
        sources.append(path)
        digest.update(path.read_bytes())
    folder = cache_dir() / "models" / f"{model_path.stem}-{digest.hexdigest()[:16]}"
    converted = folder / model_path.name
    if converted.is_file():
        return converted
    for (element, attr, value), source in zip(values, sources):
        if source.suffix.lower() in CONVERTED_SUFFIXES:
            target = folder / "meshes" / f"{hashlib.sha256(str(source).encode()).hexdigest()[:12]}_{source.stem}.obj"
            if not target.is_file():
                logger.info("converting %s to %s", source, target)
                _convert(source, target)
            new = str(target)
        else:
            new = str(source.resolve())
        if attr:
            element.set(attr, new)
        else:
            element.text = new
    atomic_write(converted, lambda f: tree.write(f, encoding="utf-8", xml_declaration=True))
    return converted
