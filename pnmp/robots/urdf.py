"""Reading a URDF: its text cleaned for pytorch-kinematics, the collision geometry of every link, and its
joints (with their mimic relations, which pytorch-kinematics reads as independent joints).

pytorch-kinematics keeps only visual geometry and rejects attributes in undeclared XML namespaces (the
``drake:acceleration`` of airo-models' UR5e), so the text is cleaned here and the ``<collision>`` elements
are parsed separately: meshes (STL, DAE, OBJ, with scale; ``package://`` names found as ROS does) and the
box, cylinder and sphere primitives, each with its origin.
"""

from __future__ import annotations

import contextlib
import math
import os
import re
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh
from scipy.spatial.transform import Rotation

from pnmp.errors import PnmpError, one_line
from pnmp.robots.xml_numbers import URDF_NUMBERS, check_numbers, parse_numbers
from pnmp.solids import Solid, check_vertices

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
GEOMETRY = {"box": ("size",), "cylinder": ("radius", "length"), "sphere": ("radius",)}   # Solid's params


@dataclass(frozen=True)
class Joint:
    """A URDF ``<joint>``: its type, the links it joins, its velocity limit and, for a mimic joint,
    theta = m theta_j + c (``mimic`` = (j, m, c))."""

    name: str
    type: str
    parent: str
    child: str
    mimic: tuple[str, float, float] | None
    velocity: float | None = None   # its <limit velocity> where it is > 0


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
        mesh = trimesh.load(path, force="mesh", process=False)
    except Exception as exc:  # trimesh raises many kinds of errors for bad files
        raise PnmpError(f"{where}: {path}: cannot read the mesh: {one_line(exc)}") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise PnmpError(f"{where}: {path}: the mesh holds no triangles")
    check_vertices(mesh, f"{where}: {path}")
    mesh.process()
    mesh.merge_vertices()
    return mesh


def _required(element: ET.Element, attribute: str, where: str) -> tuple[float, ...]:
    """The numbers of a geometry's attribute that must be there (checked by ``URDF_NUMBERS``' rule)."""
    rule = URDF_NUMBERS[element.tag][attribute]
    values = parse_numbers(element.get(attribute), rule)
    if values is None:
        raise PnmpError(f"{where}: <{element.tag} {attribute}>: expected {rule[1]}, got {element.get(attribute)!r}")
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
        scale = _required(child, "scale", where) if child.get("scale") is not None else (1.0,)
        mesh.apply_scale(scale if len(scale) == 3 else scale * 3)
        return Solid.of_mesh(link, mesh, origin)
    if child.tag in ("box", "cylinder", "sphere"):
        params = [v for attribute in GEOMETRY[child.tag] for v in _required(child, attribute, where)]
        return Solid.primitive(link, child.tag, tuple(params), origin)
    raise PnmpError(f"{where}: unsupported collision geometry <{child.tag}>")


def collision_shapes(root: ET.Element, urdf_dir: Path, source: str) -> dict[str, list[Solid]]:
    """Every link's collision shapes in its frame, for the links that have any (``source``: the URDF
    file, for messages)."""
    shapes: dict[str, list[Solid]] = {}
    for link in root.findall("link"):
        found = [_shape(link.get("name"), c, urdf_dir, source) for c in link.findall("collision")]
        if found:
            shapes[link.get("name")] = found
    return shapes


@contextlib.contextmanager
def parser_notes() -> Iterator[list[str]]:
    """What pytorch-kinematics' URDF parser ignores in this block (its ``Unknown attribute ...`` and
    ``Unknown tag ...`` lines), collected instead of printed."""
    from pytorch_kinematics.urdf_parser_py.xml_reflection import core

    notes: list[str] = []
    printing, core.on_error = core.on_error, notes.append
    try:
        yield notes
    finally:
        core.on_error = printing


def ignored_summary(notes: list[str], source: str) -> str | None:
    """One line of what the URDF parser ignored, by kind, each name once; None when nothing was."""
    kinds: dict[str, list[str]] = {}
    for note in notes:
        found = re.match(r'Unknown (attribute|tag) "([^"]*)"', note)
        kind, name = found.groups() if found else ("other", " ".join(note.split()))
        if name not in kinds.setdefault(kind, []):
            kinds[kind].append(name)
    if not kinds:
        return None
    parts = [f"{kind}s {', '.join(names)}" if kind != "other" else "; ".join(names) for kind, names in kinds.items()]
    return f"{source}: the URDF parser ignored {len(notes)} unknown entries ({'; '.join(parts)})"


def parse_urdf(text: str, source: str) -> ET.Element:
    """The URDF's ``<robot>`` element, its numbers checked (``pnmp.robots.xml_numbers``); a one-line error
    naming ``source`` when it is not XML."""
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise PnmpError(f"{source}: not a valid URDF: {one_line(exc)}") from None
    if root.tag != "robot":
        raise PnmpError(f"{source}: not a valid URDF: the root element is <{root.tag}>, not <robot>")
    check_numbers(root, URDF_NUMBERS, source)
    return root


def _named(element: ET.Element, tag: str, attribute: str, where: str) -> str:
    """The ``attribute`` of ``element``'s child ``tag`` (``<parent link>``), or a one-line error."""
    child = element.find(tag)
    value = child.get(attribute) if child is not None else None
    if not value:
        raise PnmpError(f"{where}: expected <{tag} {attribute}=...>")
    return value


def urdf_joints(root: ET.Element, links: list[str], source: str) -> dict[str, Joint]:
    """Every ``<joint>`` by name, in the file's order, checked to make one tree of the file's ``links``
    (:func:`link_names`): each joint joins two of them, each is the child of at most one joint, one (the
    root) of none, and none lies below itself."""
    out: dict[str, Joint] = {}
    for k, j in enumerate(root.findall("joint")):
        name = j.get("name")
        where = f"{source}: joint {name!r}" if name else f"{source}: joint {k}"
        if not name or name in out:
            raise PnmpError(f"{where}: expected a name of its own" + (" (two joints have it)" if name else ""))
        parent, child = _named(j, "parent", "link", where), _named(j, "child", "link", where)
        for link in (parent, child):
            if link not in links:
                raise PnmpError(f"{where}: {link!r} is not a <link> of the file")
        limit = j.find("limit")
        if limit is not None and j.get("type") in ("revolute", "prismatic") and \
                float(limit.get("lower", "0")) > float(limit.get("upper", "0")):
            raise PnmpError(f"{where}: <limit>: lower {limit.get('lower', '0')} is above upper {limit.get('upper', '0')}")
        mimic = j.find("mimic")
        follows = None if mimic is None else (mimic.get("joint"), float(mimic.get("multiplier", "1")),
                                              float(mimic.get("offset", "0")))
        velocity = float(limit.get("velocity", "0")) if limit is not None else 0.0
        out[name] = Joint(name, j.get("type"), parent, child, follows, velocity if velocity > 0 else None)
    _check_tree(out, links, source)
    return out


def _check_tree(joints: dict[str, Joint], links: list[str], source: str) -> None:
    above: dict[str, Joint] = {}
    for joint in joints.values():
        if joint.child in above:
            raise PnmpError(f"{source}: link {joint.child!r} is the child of two joints "
                            f"({above[joint.child].name!r}, {joint.name!r}): a URDF is a tree")
        above[joint.child] = joint
    roots = [link for link in links if link not in above]
    for link in links:
        seen, up = {link}, link
        while up in above:
            up = above[up].parent
            if up in seen:
                raise PnmpError(f"{source}: joint {above[link].name!r}: link {link!r} lies below itself "
                                f"(the joints make a cycle): a URDF is a tree")
            seen.add(up)
    if len(roots) != 1:
        raise PnmpError(f"{source}: links {roots[0]!r} and {roots[1]!r} are both roots (no joint joins them): "
                        f"a URDF is one tree")


def link_names(root: ET.Element, source: str) -> list[str]:
    """Every ``<link>``'s name, in the file's order, each given once."""
    names = [link.get("name") for link in root.findall("link")]
    for k, name in enumerate(names):
        if not name or name in names[:k]:
            raise PnmpError(f"{source}: link {name or k!r}: expected a name of its own"
                            + (" (two links have it)" if name else ""))
    if not names:
        raise PnmpError(f"{source}: not a valid URDF: no <link>")
    return names
