"""The shared success check, path length and safety margin that every planning method is judged by."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

from pnmp.polyline import densify
from pnmp.scenes import Scene
from pnmp.scenes.rows import rows_by_environment
from pnmp.scenes.scene import WORKSPACE_HALF


def segments_free(scene: Scene, env: np.ndarray, a: np.ndarray, b: np.ndarray, coarse: int = 16) -> np.ndarray:
    """Whether each straight segment a_i -> b_i (in environment env_i) would pass the success check: every
    point at the scene's path resolution free. Where the scene's clearance is a Euclidean distance
    (``Scene.clearance_is_distance``) or the scene is an arm's, by :func:`_advance`; else collisions are
    first looked for ``coarse`` times more sparsely, so a blocked segment usually costs few tests."""
    if scene.clearance_is_distance or scene.robot is not None:
        return _advance(scene, env, np.asarray(a, np.float64), np.asarray(b, np.float64))
    free = np.ones(len(a), bool)
    for resolution in (coarse * scene.path_resolution, scene.path_resolution):
        idx = np.flatnonzero(free)
        if not len(idx):
            break
        seg = b[idx] - a[idx]
        n = np.maximum(1, np.ceil(np.linalg.norm(seg, ord=scene.path_norm, axis=1) / resolution)).astype(int) + 1
        owner = np.repeat(np.arange(len(idx)), n)
        first = np.cumsum(n) - n
        t = (np.arange(len(owner)) - first[owner]) / (n[owner] - 1)
        pts = a[idx][owner] + t[:, None] * seg[owner]
        ok = np.empty(len(pts), bool)
        for e in np.unique(env[idx]):
            sel = env[idx][owner] == e
            ok[sel] = scene.is_free(int(e), pts[sel])
        free[idx] = np.bincount(owner, weights=~ok, minlength=len(idx)) == 0
    return free


def _advance(scene: Scene, env: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The check's points t_k = k / (n - 1) of each segment, n = ceil(L / resolution) + 1, visited by
    conservative advancement in the environment's own walk (its ``segments_free``): where the clearance is
    a distance, a point of clearance c > 0 frees every point closer than c (the clearance is 1-Lipschitz),
    so from point k the next one tested is k + ceil(c / step), step = L / (n - 1) (a compiled walk); an arm
    frees the points that its covering balls cannot reach from a tested one
    (``pnmp.scenes.arm_segments``). The same verdicts as testing every point, in a few tests per segment
    away from obstacles. Both ends in the workspace put the whole segment in it (the workspace is convex).
    Box environments: all rows in one call (``Scene.boxes``)."""
    bound = WORKSPACE_HALF + 1e-9   # Scene.in_workspace's tolerance
    if scene.boxes is not None:
        return scene.boxes.segments_free(a, b, env, scene.path_resolution, bound)
    free = np.empty(len(a), bool)
    for e, rows in rows_by_environment(env):
        free[rows] = scene.envs[e].segments_free(a[rows], b[rows], scene.path_resolution, bound)
    return free


@contextmanager
def remembering(scene: Scene) -> Iterator[None]:
    """Within it, :func:`segments_free` tests a segment of an arm's environment once (its verdict kept
    until the end): one query's planning and smoothing, whose first step tests the path that the planner's
    joins have just tested. A scene without a robot tests as before."""
    memos = [e.verdicts for e in scene.envs if hasattr(e, "verdicts")]
    for memo in memos:
        memo.open()
    try:
        yield
    finally:
        for memo in memos:
            memo.close()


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
    margin = scene.min_clearance(env, dense)
    if margin <= 0:
        return PathCheck(False, length, margin, "collides")
    return PathCheck(True, length, margin, "ok")
