"""Planning queries from a user's JSON file, validated against the scene: points of the C-space, or MoveIt
motion-plan requests (``pnmp.planning.moveit_requests``), whose ends may be invalid (outside the joint
limits or in collision): such a query is reported, not planned."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from pnmp.errors import PnmpError, short_repr
from pnmp.files import read_json
from pnmp.scenes import Scene


@dataclass(frozen=True)
class UserQueries:
    """The valid queries of a file (``starts``, ``goals``, ``env``) and one line per invalid one."""

    queries: dict[str, np.ndarray]
    invalid: list[str]


def _coordinates(point: object, dim: int, where: str) -> np.ndarray:
    """A JSON point as floats: a list of numbers (no booleans), none too large for a float."""
    if isinstance(point, list) and all(type(c) in (int, float) for c in point):
        try:
            return np.asarray(point, float)
        except OverflowError:
            pass
    raise PnmpError(f"{where}: expected a list of {dim} numbers, got {short_repr(point)}")


def _environments(data: dict[str, Any], n: int, scene: Scene, path: Path) -> list[int]:
    env = data.get("env", [0] * n)
    if not isinstance(env, list) or len(env) != n or any(type(e) is not int or not 0 <= e < len(scene.envs) for e in env):
        raise PnmpError(f"{path}: env: expected {n} environment indices in 0..{len(scene.envs) - 1}, got {short_repr(env)}")
    return env


def _points(path: Path, data: dict[str, Any], scene: Scene) -> UserQueries:
    """``{"starts": [[...]], "goals": [[...]], "env": [...] (optional, default 0)}``; every point checked."""
    unknown = sorted(set(data) - {"starts", "goals", "env"})
    if unknown:
        raise PnmpError(f"{path}: {unknown[0]}: unknown key (expected starts, goals, env; or moveit_requests, env)")
    for key in ("starts", "goals"):
        if not isinstance(data.get(key), list) or not data[key]:
            raise PnmpError(f"{path}: {key}: expected a non-empty list of points, got {short_repr(data.get(key))}")
    if len(data["starts"]) != len(data["goals"]):
        raise PnmpError(f"{path}: goals: {len(data['goals'])} goals for {len(data['starts'])} starts")
    env = _environments(data, len(data["starts"]), scene, path)
    for key in ("starts", "goals"):
        for i, (point, e) in enumerate(zip(data[key], env)):
            where = f"{path}: {key}.{i}"
            scene.check_point(e, _coordinates(point, scene.dim, where), where)
    return UserQueries({"starts": np.asarray(data["starts"], float), "goals": np.asarray(data["goals"], float),
                        "env": np.asarray(env, dtype=np.int64)}, [])


def _requests(path: Path, data: dict[str, Any], scene: Scene) -> UserQueries:
    """``{"moveit_requests": ["a.yaml", ...] (relative to the file), "env": [...] (optional)}``: each
    request's ends normalised; a query whose end is outside the joint limits or in collision is invalid."""
    from pnmp.planning.moveit_requests import read_request   # the robot stack (trimesh, fcl) for arms only

    unknown = sorted(set(data) - {"moveit_requests", "env"})
    if unknown:
        raise PnmpError(f"{path}: {unknown[0]}: unknown key (expected moveit_requests, env)")
    if scene.robot is None:
        raise PnmpError(f"{path}: moveit_requests: scene {scene.name} has no robot")
    files = data["moveit_requests"]
    if not isinstance(files, list) or not files or not all(isinstance(f, str) for f in files):
        raise PnmpError(f"{path}: moveit_requests: expected a non-empty list of file names, got {short_repr(files)}")
    env = _environments(data, len(files), scene, path)
    arm, keep, invalid, ends = scene.robot, [], [], {"starts": [], "goals": []}
    for i, (name, e) in enumerate(zip(files, env)):
        start, goal = (arm.normalised(theta) for theta in read_request(path.parent / name, arm))
        free = scene.is_free(e, np.stack([start, goal]))
        limits = scene.in_workspace(np.stack([start, goal]))
        reasons = [f"{end} {'in collision' if ok else 'outside the joint limits'}"
                   for end, ok, good in zip(("start", "goal"), limits, free) if not good]
        if reasons:
            invalid.append(f"query {i} ({name}, env {e}): {' and '.join(reasons)}")
            continue
        keep.append(i)
        ends["starts"].append(start)
        ends["goals"].append(goal)
    if not keep:
        raise PnmpError(f"{path}: no valid query: {'; '.join(invalid)}")
    return UserQueries({"starts": np.array(ends["starts"]), "goals": np.array(ends["goals"]),
                        "env": np.asarray(env, dtype=np.int64)[keep]}, invalid)


def load_queries(path: str | Path, scene: Scene) -> UserQueries:
    """The queries of a JSON file: points (``starts``, ``goals``) or ``moveit_requests``, with ``env``."""
    path = Path(path)
    data = read_json(path, "queries file")
    if not isinstance(data, dict):
        raise PnmpError(f"{path}: expected an object with 'starts' and 'goals' (or 'moveit_requests')")
    return _requests(path, data, scene) if "moveit_requests" in data else _points(path, data, scene)
