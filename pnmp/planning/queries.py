"""Planning queries: a user's JSON file, validated against the scene, or a seeded held-out set."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from pnmp.errors import PnmpError
from pnmp.scenes import Scene


def load_queries(path: str | Path, scene: Scene) -> dict[str, np.ndarray]:
    """``{"starts": [[...]], "goals": [[...]], "env": [...] (optional, default 0)}``; every point checked."""
    path = Path(path)
    if not path.is_file():
        raise PnmpError(f"{path}: queries file not found")
    try:
        data = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise PnmpError(f"{path}: not valid JSON: {exc.msg} (line {exc.lineno})") from None
    if not isinstance(data, dict):
        raise PnmpError(f"{path}: expected an object with 'starts' and 'goals'")
    unknown = sorted(set(data) - {"starts", "goals", "env"})
    if unknown:
        raise PnmpError(f"{path}: {unknown[0]}: unknown key (expected starts, goals, env)")
    for key in ("starts", "goals"):
        if not isinstance(data.get(key), list) or not data[key]:
            raise PnmpError(f"{path}: {key}: expected a non-empty list of points, got {data.get(key)!r}")
    if len(data["starts"]) != len(data["goals"]):
        raise PnmpError(f"{path}: goals: {len(data['goals'])} goals for {len(data['starts'])} starts")
    n = len(data["starts"])
    env = data.get("env", [0] * n)
    if not isinstance(env, list) or len(env) != n or any(not isinstance(e, int) or not 0 <= e < len(scene.envs) for e in env):
        raise PnmpError(f"{path}: env: expected {n} environment indices in 0..{len(scene.envs) - 1}, got {env!r}")
    for key in ("starts", "goals"):
        for i, (point, e) in enumerate(zip(data[key], env)):
            if not isinstance(point, list) or not all(isinstance(c, (int, float)) for c in point):
                raise PnmpError(f"{path}: {key}.{i}: expected a list of {scene.dim} numbers, got {point!r}")
            scene.check_point(e, np.asarray(point, float), f"{path}: {key}.{i}")
    return {"starts": np.asarray(data["starts"], float), "goals": np.asarray(data["goals"], float),
            "env": np.asarray(env, dtype=np.int64)}
