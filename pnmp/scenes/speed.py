"""The ground-truth speed S*(q) = clip(d(q), d_min, d_max) / d_max of a scene: at points of several
environments and on a grid's nodes (on tensors: ``pnmp.scenes.speed_oracle``)."""

from __future__ import annotations

import numpy as np

from pnmp.grid import Grid
from pnmp.scenes.arm_environment import signed_distances
from pnmp.scenes.rows import rows_by_environment
from pnmp.scenes.scene import Scene


def speeds(scene: Scene, points: np.ndarray, env: np.ndarray) -> np.ndarray:
    """S* of ``points`` (N, dim), each in its environment ``env`` (N,), as float32; box environments' in one
    call (``Scene.boxes``), an arm's environments in one kinematics pass (``signed_distances``)."""
    if scene.boxes is not None:
        return scene.speed_of(scene.boxes.signed_distance(points, env)).astype(np.float32)
    if scene.robot is not None:
        return scene.speed_of(signed_distances(scene.envs, points, env)).astype(np.float32)
    out = np.empty(len(points), np.float32)
    for e, rows in rows_by_environment(env):
        out[rows] = scene.speed(e, points[rows])
    return out


def speed_grid(scene: Scene, env: int, grid: Grid) -> np.ndarray:
    """S* of environment ``env`` at the grid's nodes, float64 of the grid's shape."""
    return grid.sample(lambda q: scene.speed(env, q))
