"""Ground-truth speed labels S*(q) = clip(d(q), d_min, d_max) / d_max at both ends of every pair."""

from __future__ import annotations

import itertools

import numpy as np
import torch
from torch import Tensor

from pnmp.baselines.fmm import speed_grid
from pnmp.errors import PnmpError
from pnmp.scenes import Scene


def speeds(scene: Scene, points: np.ndarray, env: np.ndarray) -> np.ndarray:
    """S* of ``points`` (N, dim), each in its environment ``env`` (N,), as float32."""
    out = np.empty(len(points), np.float32)
    for e in np.unique(env):
        sel = env == e
        out[sel] = scene.speed(int(e), points[sel])
    return out


def label_pairs(scene: Scene, starts: np.ndarray, goals: np.ndarray, env: np.ndarray) -> dict[str, np.ndarray]:
    return {"speed_start": speeds(scene, starts, env), "speed_goal": speeds(scene, goals, env)}


class SpeedOracle:
    """S* on tensors, for losses that need the speed at points chosen during training (the Bellman term).

    With ``grid_nodes`` (a point robot in 2-D or 3-D), S* is sampled once per environment at n^dim <=
    grid_nodes nodes over [-0.5, 0.5]^dim and read back by multilinear interpolation, a convex combination
    of corner values: S* is 1/d_max-Lipschitz, so the error is at most sqrt(dim) h / d_max, h = 1 / (n - 1)."""

    def __init__(self, scene: Scene, grid_nodes: int | None = None):
        self.scene = scene
        self.grid = None
        if grid_nodes is not None:
            if scene.robot is not None or scene.dim not in (2, 3):
                raise PnmpError(f"scene {scene.name}: bellman.speed_grid ({grid_nodes}) needs a point robot in "
                                f"2-D or 3-D, this one is {scene.dim}-D{' with a robot' if scene.robot else ''}")
            n = int(np.floor(grid_nodes ** (1 / scene.dim) + 1e-9))
            self.grid = torch.from_numpy(np.stack([speed_grid(scene, e, n) for e in range(len(scene.envs))]))

    def __call__(self, points: Tensor, env: Tensor) -> Tensor:
        if self.grid is not None:
            return self._interpolate(points.detach(), env).to(dtype=points.dtype)
        s = speeds(self.scene, points.detach().cpu().double().numpy(), env.cpu().numpy())
        return torch.from_numpy(s).to(device=points.device, dtype=points.dtype)

    def _interpolate(self, points: Tensor, env: Tensor) -> Tensor:
        """sum over the 2^dim corners of each point's cell of (corner weight) x S*(corner)."""
        self.grid = self.grid.to(points.device)
        n, d = self.grid.shape[1], points.shape[1]
        u = (points.clamp(-0.5, 0.5) + 0.5) * (n - 1)
        base = u.floor().clamp(max=n - 2).long()
        frac = u - base
        flat = self.grid.reshape(-1)
        out = torch.zeros(len(points), device=points.device, dtype=flat.dtype)
        first = env.to(points.device) * n**d   # the environment's block of the flattened grids
        for corner in itertools.product((0, 1), repeat=d):
            index = first
            weight = torch.ones_like(out)
            for axis, c in enumerate(corner):
                index = index + (base[:, axis] + c) * n ** (d - 1 - axis)
                weight = weight * (frac[:, axis] if c else 1 - frac[:, axis])
            out = out + weight * flat[index]
        return out
