"""The shared success check, path length and safety margin that every planning method is judged by."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pnmp.scenes import Scene


def densify(path: np.ndarray, resolution: float, norm: float = 2) -> np.ndarray:
    """Points along the polyline so that consecutive points are at most ``resolution`` apart in the
    ``norm`` (an order of ``numpy.linalg.norm``: 2 Euclidean, inf the largest coordinate)."""
    seg = np.diff(path, axis=0)
    n = np.maximum(1, np.ceil(np.linalg.norm(seg, ord=norm, axis=1) / resolution).astype(int))
    parts = [path[i] + np.linspace(0, 1, k, endpoint=False)[:, None] * seg[i] for i, k in enumerate(n)]
    return np.concatenate([*parts, path[-1:]])


@dataclass
class PathCheck:
    success: bool
    length: float
    margin: float
    reason: str


def check_path(scene: Scene, env: int, path: np.ndarray | None, start: np.ndarray, goal: np.ndarray,
               resolution: float | None = None, tol: float = 1e-6) -> PathCheck:
    """Success: the path starts at ``start``, ends at ``goal``, stays in the workspace, and every point of
    it, densified to ``resolution`` (default: the scene's path resolution, in its path norm), has exact
    clearance > 0.
    Length is the sum of segment lengths; margin the minimum distance along the path."""
    if path is None or len(path) == 0:
        return PathCheck(False, float("nan"), float("nan"), "no path")
    path = np.asarray(path, dtype=np.float64)
    length = float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())
    if np.linalg.norm(path[0] - start) > tol or np.linalg.norm(path[-1] - goal) > tol:
        return PathCheck(False, length, float("nan"), "does not join start and goal")
    dense = densify(path, resolution or scene.path_resolution, scene.path_norm) if len(path) > 1 else path
    if not scene.in_workspace(dense).all():
        return PathCheck(False, length, float("nan"), "leaves the workspace")
    margin = float(scene.clearance(env, dense).min())
    if margin <= 0:
        return PathCheck(False, length, margin, "collides")
    return PathCheck(True, length, margin, "ok")
