"""Fast marching (scikit-fmm) on a grid, with the same speed model S*(q) as the learned methods.

The travel time T from the goal solves |grad T| = 1 / S* on an n^dim grid over [-0.5, 0.5]^dim; the path
follows q <- q - h grad T / |grad T| from the start (h = step_fraction x grid spacing, T and grad T
interpolated linearly) until it is within two cells of the goal, then joins the goal. A query's time
includes computing its field.
"""

from __future__ import annotations

import time

import numpy as np
from pydantic import Field

from pnmp.bars import track
from pnmp.baselines import BaselineResult, register
from pnmp.grid import Grid
from pnmp.scenes import Scene
from pnmp.scenes.speed import speed_grid
from pnmp.schema import Strict


def descend(grid: Grid, t: np.ndarray, start: np.ndarray, goal: np.ndarray, step_fraction: float,
            max_steps: int) -> np.ndarray | None:
    """Follow -grad T from ``start`` to ``goal``; None when it does not arrive within ``max_steps``."""
    dx = float(grid.spacing.max())
    grad = np.gradient(t, *grid.spacing)
    h = step_fraction * dx
    q = np.array(start, dtype=np.float64)
    path = [q.copy()]
    for _ in range(max_steps):
        if np.linalg.norm(q - goal) < 2 * dx:
            path.append(np.asarray(goal, dtype=np.float64))
            return np.array(path)
        g = np.array([grid.read(component, q[None])[0] for component in grad])
        norm = np.linalg.norm(g)
        if not np.isfinite(norm) or norm < 1e-12:
            return None
        q = np.clip(q - h * g / norm, grid.lower, grid.upper)
        path.append(q.copy())
    return None


@register("fmm")
class FastMarching:
    class Params(Strict):
        grid_2d: int = Field(257, ge=9)
        grid_3d: int = Field(97, ge=9)
        step_fraction: float = Field(0.5, gt=0, le=1)

    def supports(self, scene: Scene) -> str | None:
        return None if scene.dim in (2, 3) else f"FMM needs a 2-D or 3-D grid, {scene.name} has dimension {scene.dim}"

    @staticmethod
    def grid_size(scene: Scene, params: Params) -> int:
        return params.grid_2d if scene.dim == 2 else params.grid_3d

    def solve(self, scene: Scene, queries: dict[str, np.ndarray], params: Params, progress: bool) -> BaselineResult:
        n = self.grid_size(scene, params)
        grid = Grid.cube(n, scene.dim)
        speeds = {int(e): speed_grid(scene, int(e), grid) for e in np.unique(queries["env"])}
        max_steps = int(np.ceil(4 * np.sqrt(scene.dim) * (n - 1) / params.step_fraction))
        paths, times = [], []
        items = list(zip(queries["starts"], queries["goals"], queries["env"]))
        for s, g, e in track(items, description=f"FMM on a {n}^{scene.dim} grid", disable=not progress):
            t0 = time.perf_counter()
            paths.append(descend(grid, grid.travel_time(speeds[int(e)], g), s, g, params.step_fraction, max_steps))
            times.append(time.perf_counter() - t0)
        return BaselineResult(paths, np.array(times), {"grid": float(n)})
