"""Fast marching (scikit-fmm) on a grid, with the same speed model S*(q) as the learned methods.

The travel time T from the goal solves |grad T| = 1 / S* on an n^dim grid over [-0.5, 0.5]^dim; the path
follows q <- q - h grad T / |grad T| from the start (h = step_fraction x grid spacing, T and grad T
interpolated linearly) until it is within two cells of the goal, then joins the goal. A query's time
includes computing its field.
"""

from __future__ import annotations

import time

import numpy as np
import skfmm
from pydantic import BaseModel, ConfigDict, Field
from rich.progress import track
from scipy.interpolate import RegularGridInterpolator

from pnmp.baselines import BaselineResult, register
from pnmp.scenes import Scene


def grid_axes(n: int, dim: int) -> list[np.ndarray]:
    return [np.linspace(-0.5, 0.5, n)] * dim


def grid_points(n: int, dim: int) -> np.ndarray:
    """All grid nodes, shape (n^dim, dim), in C order."""
    return np.stack(np.meshgrid(*grid_axes(n, dim), indexing="ij"), -1).reshape(-1, dim)


def speed_grid(scene: Scene, env: int, n: int) -> np.ndarray:
    return scene.speed(env, grid_points(n, scene.dim)).reshape((n,) * scene.dim)


def travel_time(speed: np.ndarray, source: np.ndarray) -> np.ndarray:
    """T(source, node) for every grid node: skfmm from the zero level set of |x - source| - spacing."""
    n, dim = speed.shape[0], speed.ndim
    dx = 1.0 / (n - 1)
    nodes = grid_points(n, dim).reshape(*speed.shape, dim)
    phi = np.linalg.norm(nodes - source, axis=-1) - dx
    t = np.asarray(skfmm.travel_time(phi, speed, dx=dx))
    inside = phi < 0
    t[inside] = (np.linalg.norm(nodes - source, axis=-1) / speed)[inside]
    return t


def descend(t: np.ndarray, start: np.ndarray, goal: np.ndarray, step_fraction: float, max_steps: int) -> np.ndarray | None:
    """Follow -grad T from ``start`` to ``goal``; None when it does not arrive within ``max_steps``."""
    n, dim = t.shape[0], t.ndim
    dx = 1.0 / (n - 1)
    axes = grid_axes(n, dim)
    grad = RegularGridInterpolator(axes, np.stack(np.gradient(t, dx), -1), bounds_error=False, fill_value=None)
    h = step_fraction * dx
    q = np.array(start, dtype=np.float64)
    path = [q.copy()]
    for _ in range(max_steps):
        if np.linalg.norm(q - goal) < 2 * dx:
            path.append(np.asarray(goal, dtype=np.float64))
            return np.array(path)
        g = grad(q[None])[0]
        norm = np.linalg.norm(g)
        if not np.isfinite(norm) or norm < 1e-12:
            return None
        q = np.clip(q - h * g / norm, -0.5, 0.5)
        path.append(q.copy())
    return None


@register("fmm")
class FastMarching:
    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")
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
        speeds = {int(e): speed_grid(scene, int(e), n) for e in np.unique(queries["env"])}
        max_steps = int(np.ceil(4 * np.sqrt(scene.dim) * (n - 1) / params.step_fraction))
        paths, times = [], []
        items = list(zip(queries["starts"], queries["goals"], queries["env"]))
        for s, g, e in track(items, description=f"FMM on a {n}^{scene.dim} grid", disable=not progress):
            t0 = time.perf_counter()
            paths.append(descend(travel_time(speeds[int(e)], g), s, g, params.step_fraction, max_steps))
            times.append(time.perf_counter() - t0)
        return BaselineResult(paths, np.array(times), {"grid": float(n)})
