"""Robot descriptions as people have them (ROS packages, xacro, meshes in any case and format), made readable
by Drake's parser.

:func:`drake_readable_description` returns the model file itself when Drake reads it as it is, else a repaired
copy in the cache (see :func:`mnp_drake.meshes.cache_dir`), keyed by the content of the file, its meshes and
the options. Each repair logs one line (logger ``mnp_drake.descriptions``, level WARNING):

- ``.xacro`` files are expanded (xacrodoc, no ROS needed) with the given ``xacro_args``;
- ``package://NAME/...`` and ``model://NAME/...`` URIs are resolved through a Drake ``PackageMap``: the
  explicit ``package_paths`` first, then every ``package.xml`` above the model file, then
  ``ROS_PACKAGE_PATH``; a missing package is one error naming the URI and the folders searched;
- meshes in STL or DAE (any case of extension) are converted once to OBJ (:mod:`mnp_drake.meshes`), other mesh
  references made absolute;
- a ``<material name>`` used but never defined gets a grey colour; a material defined twice keeps its first
  definition;
- ``<gazebo>`` and ``<ros2_control>`` elements, transmissions other than simple ones and ``<mimic>`` on fixed
  joints are dropped (Drake has no use for them and refuses some);
- links without collision geometry get their visual geometry as collision, only with
  ``collision_from_visual``.
"""

from __future__ import annotations

import hashlib
import logging
import os
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from mnp_drake.files import atomic_write
from mnp_drake.meshes import CONVERTED_SUFFIXES, cache_dir, convert_mesh

logger = logging.getLogger(__name__)

_VERSION = 1
_GREY = "0.6 0.6 0.6 1"
_DROPPED = ("gazebo", "ros2_control")
_SIMPLE_TRANSMISSIONS = ("transmission_interface/SimpleTransmission", "SimpleTransmission")


@dataclass(frozen=True)
class DescriptionOptions:
    """How a description is read.

    Attributes:
        package_paths: package name → folder, searched before anything else.
        xacro_args: values of a xacro file's ``<xacro:arg>`` (name → value).
        collision_from_visual: give a link that has no collision geometry its visual geometry as collision.
    """

    package_paths: Mapping[str, str] = field(default_factory=dict)
    xacro_args: Mapping[str, str] = field(default_factory=dict)
    collision_from_visual: bool = False


NOTHING_SEARCHED = "nothing (no package.xml above the file, no ROS_PACKAGE_PATH)"


def package_map(model_path: Path, package_paths: Mapping[str, str]):
    """The Drake ``PackageMap`` a model file's URIs resolve in, and the folders it was built from (for
    errors)."""
    from pydrake.multibody.parsing import PackageMap

    packages = PackageMap.MakeEmpty()
    searched = []
    for name, folder in package_paths.items():
        folder = Path(folder).expanduser().resolve()
        if not folder.is_dir():
            raise ValueError(f"package_paths.{name}: no such folder {folder}")
        packages.Add(str(name), str(folder))
        searched.append(f"{name}={folder}")
    for parent in Path(model_path).resolve().parents:
        xml = parent / "package.xml"
        if xml.is_file():
            try:
                packages.AddPackageXml(str(xml))
            except RuntimeError as exc:
                logger.warning("%s: ignored (%s)", xml, str(exc).splitlines()[0])
            # installed packages often sit in a folder named otherwise than their package.xml says, and their
            # URIs use the folder's name (as Pinocchio and ROS 1 tools resolve them)
            if not packages.Contains(parent.name):
                packages.Add(parent.name, str(parent))
            searched.append(str(xml))
    if os.environ.get("ROS_PACKAGE_PATH"):
        packages.PopulateFromRosPackagePath()
        searched.append(f"ROS_PACKAGE_PATH={os.environ['ROS_PACKAGE_PATH']}")
    return packages, searched


def resolve_uri(uri: str, model_path: Path, packages, searched: list[str]) -> Path:
    """A mesh reference of a model file as a path: relative (to the model), absolute, ``file://``,
    ``package://`` or ``model://``."""
    if uri.startswith("file://"):
        return Path(uri[len("file://") :])
    for scheme in ("package://", "model://"):
        if uri.startswith(scheme):
            package, _, rest = uri[len(scheme) :].partition("/")
            if not packages.Contains(package):
                raise ValueError(
                    f"model: {model_path.name}: {uri!r}: no package {package!r}; searched "
                    f"{', '.join(searched) or NOTHING_SEARCHED}; "
                    f"give --package-path {package}=FOLDER"
                )
            return Path(packages.GetPath(package)) / rest
    path = Path(uri)
    return path if path.is_absolute() else Path(model_path).parent / path


def _expand_xacro(model_path: Path, options: DescriptionOptions) -> ET.ElementTree:
    from xacrodoc import XacroDoc, packages

    if options.package_paths:
        packages.update_package_cache({k: str(Path(v).resolve()) for k, v in options.package_paths.items()})
    try:
        doc = XacroDoc.from_file(str(model_path), subargs=dict(options.xacro_args), resolve_packages=False)
        text = doc.to_urdf_string()
    except Exception as exc:  # xacro raises many types for a bad file or a missing argument
        raise ValueError(f"model: {model_path.name}: cannot expand the xacro file: {exc}") from None
    logger.warning(
        "%s: xacro expanded%s",
        model_path.name,
        f" with {', '.join(f'{k}:={v}' for k, v in options.xacro_args.items())}"
        if options.xacro_args
        else "",
    )
    return ET.ElementTree(ET.fromstring(text))


def _mesh_elements(root: ET.Element) -> list[tuple[ET.Element, str]]:
    """(element, attribute or "" for text) of every mesh reference: URDF ``<mesh filename>``, SDF
    ``<mesh><uri>``."""
    out = []
    for mesh in root.iter("mesh"):
        if mesh.get("filename") is not None:
            out.append((mesh, "filename"))
        uri = mesh.find("uri")
        if uri is not None and uri.text:
            out.append((uri, ""))
    return out


def _repair_materials(root: ET.Element, name: str) -> bool:
    """Undefined named materials get a grey colour; a material defined again (at the top level or inside a
    visual) is a reference to its first definition where the colours agree, else renamed."""
    changed = False
    defined: dict[str, str | None] = {}
    for material in list(root.findall("material")):
        key = material.get("name", "")
        if key in defined:
            root.remove(material)
            logger.warning(
                "%s: material %r defined twice at the top level; the first definition is kept", name, key
            )
            changed = True
        else:
            defined[key] = _rgba(material)
    renamed = 0
    for visual in root.iter("visual"):
        for material in visual.findall("material"):
            key = material.get("name", "")
            own = material.find("color") is not None or material.find("texture") is not None
            if not own:
                if key not in defined:
                    ET.SubElement(material, "color", rgba=_GREY)
                    defined[key] = _GREY
                    logger.warning("%s: material %r is used but never defined; it is drawn grey", name, key)
                    changed = True
                continue
            if key not in defined:
                defined[key] = _rgba(material)
            elif defined[key] == _rgba(material):
                for child in list(material):
                    material.remove(child)
                changed = True
            else:
                renamed += 1
                material.set("name", f"{key}__{renamed}")
                defined[material.get("name")] = _rgba(material)
                changed = True
    if renamed:
        logger.warning("%s: %d material(s) defined again with other colours were renamed", name, renamed)
    return changed


def _rgba(material: ET.Element) -> str | None:
    color = material.find("color")
    return " ".join(color.get("rgba", "").split()) if color is not None else None


def _drop_unused(root: ET.Element, name: str) -> bool:
    changed = False
    for tag in _DROPPED:
        found = root.findall(tag)
        for element in found:
            root.remove(element)
        if found:
            logger.warning("%s: %d <%s> element(s) dropped (Drake does not use them)", name, len(found), tag)
            changed = True
    dropped: dict[str, int] = {}
    joints = {j.get("name") for j in root.findall("joint")}
    for transmission in list(root.findall("transmission")):
        kind = (transmission.findtext("type") or transmission.get("type") or "").strip()
        named = {j.get("name") for j in transmission.findall("joint")}
        if not named <= joints:
            root.remove(transmission)
            dropped["for a joint the file does not have"] = (
                dropped.get("for a joint the file does not have", 0) + 1
            )
        elif kind not in _SIMPLE_TRANSMISSIONS:
            root.remove(transmission)
            dropped[kind] = dropped.get(kind, 0) + 1
    for kind, count in dropped.items():
        logger.warning(
            "%s: %d transmission(s) %s dropped (Drake reads simple transmissions of the file's joints)",
            name,
            count,
            kind if kind.startswith("for ") else f"of type {kind!r}",
        )
    return changed or bool(dropped)


def _drop_fixed_mimics(root: ET.Element, name: str) -> bool:
    """Drake refuses a ``<mimic>`` on a joint that cannot move; it means nothing there."""
    fixed = [j for j in root.findall("joint") if j.get("type") == "fixed" and j.find("mimic") is not None]
    for joint in fixed:
        joint.remove(joint.find("mimic"))
    if fixed:
        logger.warning("%s: <mimic> dropped from %d fixed joint(s)", name, len(fixed))
    return bool(fixed)


def _collision_from_visual(root: ET.Element, name: str) -> bool:
    changed = False
    for link in root.findall("link"):
        if link.find("collision") is None and link.find("visual") is not None:
            for visual in link.findall("visual"):
                collision = ET.SubElement(link, "collision")
                for child in visual:
                    if child.tag in ("origin", "geometry"):
                        collision.append(child)
            logger.warning(
                "%s: link %r has no collision geometry; its visual geometry is used", name, link.get("name")
            )
            changed = True
    return changed


def drake_readable_description(
    model_path: str | os.PathLike, options: DescriptionOptions = DescriptionOptions()
) -> Path:
    """``model_path`` itself when Drake reads it as it is; else its repaired copy in the cache (see the module
    docstring). Raises ValueError naming the file and what is wrong (invalid XML, a missing package or
    mesh)."""
    model_path = Path(model_path)
    is_xacro = model_path.suffix.lower() == ".xacro"
    if is_xacro:
        tree = _expand_xacro(model_path, options)
    else:
        try:
            tree = ET.parse(model_path)
        except ET.ParseError as exc:
            raise ValueError(f"model: {model_path} is not valid XML: {exc}") from None
    root = tree.getroot()
    name = model_path.name
    changed = is_xacro
    if root.tag == "robot":
        changed |= _repair_materials(root, name)
        changed |= _drop_fixed_mimics(root, name)
        changed |= _drop_unused(root, name)
        if options.collision_from_visual:
            changed |= _collision_from_visual(root, name)
    refs = _mesh_elements(root)
    values = [(el, attr, (el.get(attr) if attr else el.text).strip()) for el, attr in refs]
    needs_paths = changed or any(
        v.startswith(("package://", "model://"))
        or Path(v.split("?")[0]).suffix.lower() in CONVERTED_SUFFIXES
        or Path(v).suffix != Path(v).suffix.lower()
        for _, _, v in values
    )
    if not needs_paths:
        return model_path
    packages, searched = package_map(model_path, options.package_paths)
    digest = hashlib.sha256(
        f"v{_VERSION}|{options.collision_from_visual}|{sorted(options.xacro_args.items())}".encode()
    )
    digest.update(ET.tostring(root))
    sources = []
    for _, _, value in values:
        path = resolve_uri(value, model_path, packages, searched)
        if not path.is_file():
            raise ValueError(f"model: {name}: mesh {value!r} not found ({path})")
        sources.append(path)
        digest.update(path.read_bytes())
    folder = cache_dir() / "models" / f"{model_path.name.split('.')[0]}-{digest.hexdigest()[:16]}"
    target_name = model_path.name[: -len(".xacro")] if is_xacro else model_path.name
    if not target_name.lower().endswith((".urdf", ".sdf", ".xml")):
        target_name += ".urdf"
    converted = folder / target_name
    if converted.is_file():
        return converted
    for (element, attr, _), source in zip(values, sources):
        if source.suffix.lower() in CONVERTED_SUFFIXES or source.suffix != source.suffix.lower():
            target = (
                folder
                / "meshes"
                / f"{hashlib.sha256(str(source).encode()).hexdigest()[:12]}_{source.stem}.obj"
            )
            if not target.is_file():
                if source.suffix.lower() == ".obj":
                    atomic_write(target, lambda f, s=source: f.write(s.read_bytes()))
                else:
                    logger.info("converting %s to %s", source, target)
                    convert_mesh(source, target)
            new = str(target)
        else:
            new = str(source.resolve())
        if attr:
            element.set(attr, new)
        else:
            element.text = new
    atomic_write(converted, lambda f: tree.write(f, encoding="utf-8", xml_declaration=True))
    return converted
