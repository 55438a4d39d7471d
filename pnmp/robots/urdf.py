"""Reading a URDF: its text cleaned for pytorch-kinematics, and the collision geometry of every link.

pytorch-kinematics keeps only visual geometry and rejects attributes in undeclared XML namespaces (the
``drake:acceleration`` of airo-models' UR5e), so the text is cleaned here and the ``<collision>`` elements
are parsed separately: meshes (with scale) and the box, cylinder and sphere primitives, each with its origin.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh
from scipy.spatial.transform import Rotation

from pnmp.errors import PnmpError, one_line

PACKAGED = {"airo-models": "airo_models"}


def resolve_urdf(spec: str) -> Path:
    """``airo-models:ur5e`` (a model shipped inside a PyPI package) or a path to a URDF file."""
    prefix, _, name = spec.partition(":")
    if prefix in PACKAGED and name:
        import airo_models

        try:
            return Path(airo_models.get_urdf_path(name))
        except Exception as exc:  # airo-models raises a bare Exception for unknown names
            raise PnmpError(f"robot.urdf: airo-models has no model {name!r} ({exc})") from None
    path = Path(spec)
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


@dataclass(frozen=True)
class CollisionShape:
    """One ``<collision>`` element: its primitive kind and parameters, its origin in the link frame, and
    its surface as a triangle mesh in the link frame (for surface points, fcl meshes and pictures)."""

    link: str
    kind: str                 # "mesh" | "box" | "cylinder" | "sphere"
    params: tuple[float, ...]  # box: side lengths; cylinder: radius, length; sphere: radius; mesh: ()
    origin: np.ndarray        # (4, 4) in the link frame
    mesh: trimesh.Trimesh     # in the link frame (origin applied)


def _mesh_path(filename: str, urdf_dir: Path) -> Path:
    """``package://pkg/sub/file`` and plain relative names resolve against the URDF's directory."""
    if filename.startswith("package://"):
        rest = Path(filename[len("package://"):])
        candidates = [urdf_dir / Path(*rest.parts[i:]) for i in range(len(rest.parts))]
        for parent in urdf_dir.parents:
            candidates.append(parent / rest)
    elif filename.startswith("file://"):
        candidates = [Path(filename[len("file://"):])]
    else:
        candidates = [urdf_dir / filename]
    for path in candidates:
        if path.is_file():
            return path
    raise PnmpError(f"robot.urdf: collision mesh {filename!r} not found beside {urdf_dir}")


def _shape(link: str, element: ET.Element, urdf_dir: Path) -> CollisionShape:
    origin = origin_matrix(element.find("origin"))
    geometry = element.find("geometry")
    child = geometry[0] if geometry is not None and len(geometry) else None
    if child is None:
        raise PnmpError(f"robot.urdf: link {link!r} has a <collision> without geometry")
    if child.tag == "mesh":
        mesh_file = _mesh_path(child.get("filename", ""), urdf_dir)
        try:
            mesh = trimesh.load(mesh_file, force="mesh")
        except Exception as exc:  # trimesh raises many kinds of errors for bad files
            raise PnmpError(f"robot.urdf: link {link!r}: {mesh_file}: cannot read the collision mesh: {one_line(exc)}") from None
        if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
            raise PnmpError(f"robot.urdf: link {link!r}: {mesh_file}: the collision mesh holds no triangles")
        mesh.merge_vertices()
        scale = [float(v) for v in child.get("scale", "1 1 1").split()]
        mesh.apply_scale(scale if len(scale) == 3 else scale * 3)
        kind, params = "mesh", ()
    elif child.tag == "box":
        params = tuple(float(v) for v in child.get("size").split())
        kind, mesh = "box", trimesh.creation.box(extents=params)
    elif child.tag == "cylinder":
        params = (float(child.get("radius")), float(child.get("length")))
        kind, mesh = "cylinder", trimesh.creation.cylinder(radius=params[0], height=params[1], sections=24)
    elif child.tag == "sphere":
        params = (float(child.get("radius")),)
        kind, mesh = "sphere", trimesh.creation.icosphere(subdivisions=2, radius=params[0])
    else:
        raise PnmpError(f"robot.urdf: link {link!r}: unsupported collision geometry <{child.tag}>")
    mesh.apply_transform(origin)
    return CollisionShape(link=link, kind=kind, params=params, origin=origin, mesh=mesh)


def collision_shapes(text: str, urdf_dir: Path) -> dict[str, list[CollisionShape]]:
    """Every link's collision shapes, for the links that have any."""
    root = ET.fromstring(text)
    shapes: dict[str, list[CollisionShape]] = {}
    for link in root.findall("link"):
        found = [_shape(link.get("name"), c, urdf_dir) for c in link.findall("collision")]
        if found:
            shapes[link.get("name")] = found
    return shapes


def joint_parents(text: str) -> dict[str, str]:
    """child link -> parent link, over all joints."""
    root = ET.fromstring(text)
    return {j.find("child").get("link"): j.find("parent").get("link") for j in root.findall("joint")}
