"""Planning queries: a user's JSON file, validated against the scene, or a seeded held-out set."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from pnmp.errors import PnmpError, short_repr
from pnmp.files import read_json
from pnmp.scenes import Scene


def _coordinates(point: object, dim: int, where: str) -> np.ndarray:
    """A JSON point as floats: a list of numbers (no booleans), none too large for a float."""
    if isinstance(point, list) and all(type(c) in (int, float) for c in point):
        try:
            return np.asarray(point, float)
        except OverflowError:
            pass
    raise PnmpError(f"{where}: expected a list of {dim} numbers, got {short_repr(point)}")


def load_queries(path: str | Path, scene: Scene) -> dict[str, np.ndarray]:
    """``{"starts": [[...]], "goals": [[...]], "env": [...] (optional, default 0)}``; every point checked."""
    path = Path(path)
    data = read_json(path, "queries file")
    if not isinstance(data, dict):
        raise PnmpError(f"{path}: expected an object with 'starts' and 'goals'")
    unknown = sorted(set(data) - {"starts", "goals", "env"})
    if unknown:
        raise PnmpError(f"{path}: {unknown[0]}: unknown key (expected starts, goals, env)")
    for key in ("starts", "goals"):
        if not isinstance(data.get(key), list) or not data[key]:
            raise PnmpError(f"{path}: {key}: expected a non-empty list of points, got {short_repr(data.get(key))}")
    if len(data["starts"]) != len(data["goals"]):
        raise PnmpError(f"{path}: goals: {len(data['goals'])} goals for {len(data['starts'])} starts")
    n = len(data["starts"])
    env = data.get("env", [0] * n)
    if not isinstance(env, list) or len(env) != n or any(type(e) is not int or not 0 <= e < len(scene.envs) for e in env):
        raise PnmpError(f"{path}: env: expected {n} environment indices in 0..{len(scene.envs) - 1}, got {short_repr(env)}")
    for key in ("starts", "goals"):
        for i, (point, e) in enumerate(zip(data[key], env)):
            where = f"{path}: {key}.{i}"
            scene.check_point(e, _coordinates(point, scene.dim, where), where)
    return {"starts": np.asarray(data["starts"], float), "goals": np.asarray(data["goals"], float),
            "env": np.asarray(env, dtype=np.int64)}
