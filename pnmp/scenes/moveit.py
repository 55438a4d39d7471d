"""Obstacles from a MoveIt planning scene (``moveit_msgs/PlanningScene`` as YAML, as MoveIt writes it).

Read: ``world.collision_objects[]``, each with ``id``, ``header.frame_id`` (empty, the robot's root link or
the SRDF's virtual joint's parent frame, taken as the root frame), an optional ``pose``, ``primitives`` with
``primitive_poses`` and ``meshes`` with ``mesh_poses``. A shape's world pose is B P_object P_shape, B the
root's pose in the world (``robot.base_xyz``/``base_rpy``). Primitives (``shape_msgs/SolidPrimitive``):
box ``dimensions: [x, y, z]``, sphere ``[radius]``, cylinder ``[height, radius]`` (axis z, centred), by
name or by number (1, 2, 3). Meshes (``shape_msgs/Mesh``): ``vertices`` and ``triangles``
(``vertex_indices``). Positions are ``[x, y, z]`` or ``{x, y, z}``, orientations quaternions
``[x, y, z, w]`` or ``{x, y, z, w}`` (normalised). Refused with a one-line error: other frames, cones,
planes, octomaps, attached objects, operations other than ADD, link padding other than 0 and link scale
other than 1. Ignored: the allowed collision matrix (every pair is checked: conservative), colours, names.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import trimesh
from scipy.spatial.transform import Rotation

from pnmp.bounds import MAX_COORDINATE
from pnmp.errors import PnmpError, short_repr
from pnmp.files import read_yaml
from pnmp.scenes.scene_config import MAX_BOXES
from pnmp.solids import Obstacles, Solid

PRIMITIVE_TYPES = {1: "box", 2: "sphere", 3: "cylinder", 4: "cone"}   # shape_msgs/SolidPrimitive
DIMENSIONS = {"box": 3, "sphere": 1, "cylinder": 2}
ADD = (0, "0", "ADD", "add", "\x00", b"\x00")


def _numbers(value: Any, keys: str, where: str, bound: float = np.inf) -> np.ndarray:
    """``[a, b, ...]`` or ``{x: a, y: b, ...}`` with the given ``keys`` as finite floats of at most
    ``bound`` in size."""
    if isinstance(value, dict):
        if set(value) - set(keys) or not set(keys[:3]) <= set(value):
            raise PnmpError(f"{where}: expected the keys {', '.join(keys)}, got {short_repr(value)}")
        value = [value.get(k, 1.0) for k in keys]   # a quaternion without w: w = 1
    if not (isinstance(value, list) and len(value) == len(keys)
            and all(type(v) in (int, float) and np.isfinite(v) and abs(v) <= bound for v in value)):
        limit = "" if bound == np.inf else f" of at most {bound:g} m"
        raise PnmpError(f"{where}: expected {len(keys)} finite numbers{limit}, got {short_repr(value)}")
    return np.asarray(value, float)


def _rotation(q: np.ndarray, where: str) -> np.ndarray:
    """The rotation matrix of the quaternion ``q`` ([x, y, z, w], any non-zero length: scaled by its
    largest entry first, so that its norm neither overflows nor underflows)."""
    largest = np.abs(q).max()
    if largest == 0:
        raise PnmpError(f"{where}: a zero quaternion")
    q = q / largest
    return Rotation.from_quat(q / np.linalg.norm(q)).as_matrix()


def pose_of(value: Any, where: str) -> np.ndarray:
    """A ``geometry_msgs/Pose`` as a 4x4 matrix (identity when absent)."""
    pose = np.eye(4)
    if value is None:
        return pose
    if not isinstance(value, dict) or set(value) - {"position", "orientation"}:
        raise PnmpError(f"{where}: expected a pose with position and orientation, got {short_repr(value)}")
    if value.get("position") is not None:
        pose[:3, 3] = _numbers(value["position"], "xyz", f"{where}.position", MAX_COORDINATE)
    if value.get("orientation") is not None:
        pose[:3, :3] = _rotation(_numbers(value["orientation"], "xyzw", f"{where}.orientation"), f"{where}.orientation")
    return pose


def _mapping(value: Any, where: str) -> dict:
    if value is None:
        return {}
    if not isinstance(value, dict):
        raise PnmpError(f"{where}: expected a mapping, got {short_repr(value)}")
    return value


def _list(value: Any, where: str) -> list:
    if value is None:
        return []
    if not isinstance(value, list):
        raise PnmpError(f"{where}: expected a list, got {short_repr(value)}")
    return value


def _poses(obj: dict, key: str, count: int, where: str) -> list[np.ndarray]:
    poses = _list(obj.get(key), f"{where}.{key}")
    if len(poses) != count:
        raise PnmpError(f"{where}.{key}: {len(poses)} poses for {count} shapes")
    return [pose_of(p, f"{where}.{key}.{k}") for k, p in enumerate(poses)]


def _primitive(value: Any, where: str) -> tuple[str, tuple[float, ...]]:
    """(kind, params in ``Solid``'s convention) of a ``SolidPrimitive``."""
    if not isinstance(value, dict):
        raise PnmpError(f"{where}: expected a primitive with type and dimensions, got {short_repr(value)}")
    raw = value.get("type")
    kind = PRIMITIVE_TYPES.get(raw) if type(raw) is int else str(raw).lower()
    if kind not in DIMENSIONS:
        raise PnmpError(f"{where}.type: unsupported primitive {short_repr(raw)} (supported: box, sphere, cylinder)")
    dims = value.get("dimensions")
    if not (isinstance(dims, list) and len(dims) == DIMENSIONS[kind]
            and all(type(v) in (int, float) and 0 < v <= MAX_COORDINATE for v in dims)):
        raise PnmpError(f"{where}.dimensions: a {kind} needs {DIMENSIONS[kind]} numbers > 0 and at most "
                        f"{MAX_COORDINATE:g} m, got {short_repr(dims)}")
    if kind == "cylinder":   # MoveIt: [height, radius]; Solid: (radius, length)
        return kind, (float(dims[1]), float(dims[0]))
    return kind, tuple(float(v) for v in dims)


def _mesh(value: Any, where: str) -> trimesh.Trimesh:
    if not isinstance(value, dict):
        raise PnmpError(f"{where}: expected a mesh with vertices and triangles, got {short_repr(value)}")
    vertices = np.array([_numbers(v, "xyz", f"{where}.vertices.{k}", MAX_COORDINATE)
                         for k, v in enumerate(_list(value.get("vertices"), f"{where}.vertices"))]).reshape(-1, 3)
    triangles = []
    for k, t in enumerate(_list(value.get("triangles"), f"{where}.triangles")):
        index = t.get("vertex_indices") if isinstance(t, dict) else t
        if not (isinstance(index, list) and len(index) == 3
                and all(type(i) is int and 0 <= i < len(vertices) for i in index)):
            raise PnmpError(f"{where}.triangles.{k}: expected 3 vertex indices below {len(vertices)}, got {short_repr(t)}")
        triangles.append(index)
    if not triangles:
        raise PnmpError(f"{where}: the mesh has no triangles")
    return trimesh.Trimesh(vertices, np.asarray(triangles), process=True)


def _object(obj: Any, i: int, frames: frozenset[str], base: np.ndarray, where: str) -> list[Solid]:
    if not isinstance(obj, dict):
        raise PnmpError(f"{where}: expected a collision object, got {short_repr(obj)}")
    name = str(obj.get("id", i))
    where = f"{where} ({name!r})"
    frame = _mapping(obj.get("header"), f"{where}.header").get("frame_id") or ""
    if not isinstance(frame, str) or frame.lstrip("/") not in ("", *frames):   # ROS 1 names may start with /
        raise PnmpError(f"{where}.header.frame_id: {short_repr(frame)} is not the robot's root frame "
                        f"({', '.join(sorted(frames))}); other frames are not supported")
    if obj.get("operation", 0) not in ADD:
        raise PnmpError(f"{where}.operation: only ADD is supported, got {short_repr(obj.get('operation'))}")
    if _list(obj.get("planes"), f"{where}.planes"):
        raise PnmpError(f"{where}.planes: planes are not supported")
    placed = base @ pose_of(obj.get("pose"), f"{where}.pose")
    primitives = _list(obj.get("primitives"), f"{where}.primitives")
    meshes = _list(obj.get("meshes"), f"{where}.meshes")
    solids = [Solid.primitive(f"{name}/{k}", *_primitive(p, f"{where}.primitives.{k}"), placed @ pose)
              for k, (p, pose) in enumerate(zip(primitives, _poses(obj, "primitive_poses", len(primitives), where)))]
    solids += [Solid.of_mesh(f"{name}/mesh{k}", _mesh(m, f"{where}.meshes.{k}"), placed @ pose)
               for k, (m, pose) in enumerate(zip(meshes, _poses(obj, "mesh_poses", len(meshes), where)))]
    return solids


def planning_scene_obstacles(path: Path, frames: frozenset[str], base: np.ndarray) -> Obstacles:
    """The collision objects of the planning scene file ``path`` in the world (module docstring);
    ``frames`` are the names of the robot's root frame, ``base`` its pose in the world."""
    scene = read_yaml(path)
    if _mapping(scene.get("robot_state"), f"{path}: robot_state").get("attached_collision_objects"):
        raise PnmpError(f"{path}: robot_state.attached_collision_objects: attached objects are not supported")
    world = _mapping(scene.get("world"), f"{path}: world")
    for key, field, neutral in (("link_padding", "padding", 0.0), ("link_scale", "scale", 1.0)):
        changed = [e for e in _list(scene.get(key), f"{path}: {key}")
                   if not (isinstance(e, dict) and e.get(field) == neutral)]
        if changed:
            raise PnmpError(f"{path}: {key}: {short_repr(changed[0])}: a link {field} other than {neutral:g} is not supported")
    octomap = _mapping(_mapping(world.get("octomap"), f"{path}: world.octomap").get("octomap"), f"{path}: world.octomap.octomap")
    if octomap.get("data"):
        raise PnmpError(f"{path}: world.octomap: octomaps are not supported")
    objects = _list(world.get("collision_objects"), f"{path}: world.collision_objects")
    solids = [s for i, obj in enumerate(objects)
              for s in _object(obj, i, frames, base, f"{path}: world.collision_objects.{i}")]
    if len(solids) > MAX_BOXES:
        raise PnmpError(f"{path}: {len(solids)} shapes, at most {MAX_BOXES} per environment")
    return Obstacles.of(solids)
