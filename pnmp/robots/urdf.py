"""Reading a URDF: its text cleaned for pytorch-kinematics, the collision geometry of every link, and its
joints (with their mimic relations, which pytorch-kinematics reads as independent joints).

pytorch-kinematics keeps only visual geometry and rejects attributes in undeclared XML namespaces (the
``drake:acceleration`` of airo-models' UR5e), so the text is cleaned here and the ``<collision>`` elements
are parsed separately: meshes (STL, DAE, OBJ, with scale; ``package://`` names found as ROS does) and the
box, cylinder and sphere primitives, each with its origin.
"""

from __future__ import annotations

import math
import os
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh
from scipy.spatial.transform import Rotation

from pnmp.errors import PnmpError, one_line
from pnmp.solids import Solid

PACKAGED = {"airo-models": "airo_models"}


def resolve_urdf(spec: str, base_dir: Path) -> Path:
    """``airo-models:ur5e`` (a model shipped inside a PyPI package) or a path to a URDF file (relative to
    ``base_dir``)."""
    prefix, _, name = spec.partition(":")
    if prefix in PACKAGED and name:
        import airo_models

        try:
            return Path(airo_models.get_urdf_path(name))
        except Exception as exc:  # airo-models raises a bare Exception for unknown names
            raise PnmpError(f"robot.urdf: airo-models has no model {name!r} ({exc})") from None
    path = base_dir / spec
    if not path.is_file():
        raise PnmpError(f"robot.urdf: {spec!r} is neither a packaged model (airo-models:NAME) nor a URDF file")
    return path


def strip_undeclared_attributes(text: str) -> str:
    """Remove attributes whose namespace prefix (``drake:``, ...) has no ``xmlns:`` declaration."""
    declared = set(re.findall(r"xmlns:([\w.-]+)=", text)) | {"xmlns", "xml"}

    def keep(match: re.Match) -> str:
        return match.group(0) if match.group(1) in declared else ""

    return re.sub(r"\s+([\w.-]+):[\w.-]+\s*=\s*(?:\"[^\"]*\"|'[^']*')", keep, text)


def pose_matrix(xyz, rpy) -> np.ndarray:
    """The 4x4 transform of a translation and fixed-axis roll, pitch, yaw (URDF convention)."""
    pose = np.eye(4)
    pose[:3, :3] = Rotation.from_euler("xyz", [float(v) for v in rpy]).as_matrix()
    pose[:3, 3] = [float(v) for v in xyz]
    return pose


def origin_matrix(element: ET.Element | None) -> np.ndarray:
    """The transform of an ``<origin xyz rpy>``, identity when absent."""
    if element is None:
        return np.eye(4)
    return pose_matrix(element.get("xyz", "0 0 0").split(), element.get("rpy", "0 0 0").split())


MESH_FORMATS = (".stl", ".dae", ".obj")


@dataclass(frozen=True)
class Joint:
    """A URDF ``<joint>``: its type, the links it joins and, for a mimic joint, theta = m theta_j + c
    (``mimic`` = (j, m, c))."""

    name: str
    type: str
    parent: str
    child: str
    mimic: tuple[str, float, float] | None


def package_root(name: str, urdf_dir: Path) -> Path | None:
    """The folder of ROS package ``name``: the URDF's folder or a parent of it named ``name``, or a folder
    ``name`` inside one of them, else one in (or named by) an entry of ``ROS_PACKAGE_PATH``."""
    entries = [Path(e) for e in os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep) if e]
    for folder in [urdf_dir, *urdf_dir.parents, *entries]:
        if folder.name == name and folder.is_dir():
            return folder
        if (folder / name).is_dir():
            return folder / name
    return None


def mesh_path(filename: str, urdf_dir: Path, where: str) -> Path:
    """A mesh ``filename`` as a file: ``package://PKG/rest`` in the package's folder (:func:`package_root`),
    ``file://`` and absolute paths as they are, other paths relative to the URDF's folder."""
    if filename.startswith("package://"):
        package, _, rest = filename[len("package://"):].partition("/")
        root = package_root(package, urdf_dir)
        if root is None:
            raise PnmpError(f"{where}: package {package!r} of {filename!r} not found (looked for a folder {package!r} "
                            f"at and above {urdf_dir} and in ROS_PACKAGE_PATH)")
        path = root / rest
    elif filename.startswith("file://"):
        path = Path(filename[len("file://"):])
    else:
        path = urdf_dir / filename
    if not path.is_file():
        raise PnmpError(f"{where}: mesh {filename!r} not found (no file {path})")
    if path.suffix.lower() not in MESH_FORMATS:
        raise PnmpError(f"{where}: mesh {filename!r}: unsupported format {path.suffix!r} (use STL, DAE or OBJ)")
    return path


def read_mesh(path: Path, where: str) -> trimesh.Trimesh:
    """All triangles of a mesh file as one mesh, duplicate vertices merged."""
    try:
        mesh = trimesh.load(path, force="mesh")
    except Exception as exc:  # trimesh raises many kinds of errors for bad files
        raise PnmpError(f"{where}: {path}: cannot read the mesh: {one_line(exc)}") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise PnmpError(f"{where}: {path}: the mesh holds no triangles")
    mesh.merge_vertices()
    return mesh


def _floats(text: str | None, count: int, where: str) -> tuple[float, ...]:
    try:
        values = tuple(float(v) for v in (text or "").split())
    except ValueError:
        values = ()
    if len(values) != count or not all(math.isfinite(v) and v > 0 for v in values):
        raise PnmpError(f"{where}: expected {count} positive numbers, got {text!r}")
    return values


def _shape(link: str, element: ET.Element, urdf_dir: Path, source: str) -> Solid:
    where = f"{source}: link {link!r}"
    origin = origin_matrix(element.find("origin"))
    geometry = element.find("geometry")
    child = geometry[0] if geometry is not None and len(geometry) else None
    if child is None:
        raise PnmpError(f"{where}: a <collision> without geometry")
    if child.tag == "mesh":
        mesh = read_mesh(mesh_path(child.get("filename", ""), urdf_dir, where), where)
        try:
            scale = [float(v) for v in child.get("scale", "1 1 1").split()]
        except ValueError:
            scale = []
        if len(scale) not in (1, 3):
            raise PnmpError(f"{where}: <mesh scale>: expected 1 or 3 numbers, got {child.get('scale')!r}")
        mesh.apply_scale(scale if len(scale) == 3 else scale * 3)
        return Solid.of_mesh(link, mesh, origin)
    if child.tag == "box":
        return Solid.primitive(link, "box", _floats(child.get("size"), 3, f"{where}: <box size>"), origin)
    if child.tag == "cylinder":
        params = (*_floats(child.get("radius"), 1, f"{where}: <cylinder radius>"),
                  *_floats(child.get("length"), 1, f"{where}: <cylinder length>"))
        return Solid.primitive(link, "cylinder", params, origin)
    if child.tag == "sphere":
        return Solid.primitive(link, "sphere", _floats(child.get("radius"), 1, f"{where}: <sphere radius>"), origin)
    raise PnmpError(f"{where}: unsupported collision geometry <{child.tag}>")


def collision_shapes(text: str, urdf_dir: Path, source: str) -> dict[str, list[Solid]]:
    """Every link's collision shapes in its frame, for the links that have any (``source``: the URDF
    file, for messages)."""
    root = ET.fromstring(text)
    shapes: dict[str, list[Solid]] = {}
    for link in root.findall("link"):
        found = [_shape(link.get("name"), c, urdf_dir, source) for c in link.findall("collision")]
        if found:
            shapes[link.get("name")] = found
    return shapes


def urdf_joints(text: str) -> dict[str, Joint]:
    """Every ``<joint>`` by name, in the file's order."""
    out = {}
    for j in ET.fromstring(text).findall("joint"):
        mimic = j.find("mimic")
        follows = None if mimic is None else (mimic.get("joint"), float(mimic.get("multiplier", "1")),
                                              float(mimic.get("offset", "0")))
        out[j.get("name")] = Joint(j.get("name"), j.get("type"), j.find("parent").get("link"),
                                   j.find("child").get("link"), follows)
    return out


def link_names(text: str) -> list[str]:
    """Every ``<link>``'s name, in the file's order."""
    return [link.get("name") for link in ET.fromstring(text).findall("link")]
