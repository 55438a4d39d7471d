"""S* on tensors, for the points a loss chooses during training (the Bellman term)."""

from __future__ import annotations

import numpy as np
import torch
from torch import Tensor

from pnmp.errors import PnmpError
from pnmp.grid import Grid
from pnmp.scenes.scene import Scene
from pnmp.scenes.speed import speed_grid, speeds


class SpeedOracle:
    """S* on tensors, for losses that need the speed at points chosen during training (the Bellman term).

    With ``grid_nodes`` (a point robot in 2-D or 3-D), S* is sampled once per environment at n^dim <=
    grid_nodes nodes over [-0.5, 0.5]^dim and read back multilinearly (``Grid.read_torch``): S* is
    1/d_max-Lipschitz, so the error is at most sqrt(dim) h / (2 d_max), h = 1 / (n - 1). Environments
    with a torch distance (``signed_distance_torch``: an arm's) are asked on tensors, without numpy."""

    def __init__(self, scene: Scene, grid_nodes: int | None = None):
        self.scene = scene
        self.grid = self.values = None
        if grid_nodes is not None:
            if scene.robot is not None or scene.dim not in (2, 3):
                raise PnmpError(f"scene {scene.name}: bellman.speed_grid ({grid_nodes}) needs a point robot in "
                                f"2-D or 3-D, this one is {scene.dim}-D{' with a robot' if scene.robot else ''}")
            self.grid = Grid.cube(int(np.floor(grid_nodes ** (1 / scene.dim) + 1e-9)), scene.dim)
            self.values = torch.from_numpy(np.stack([speed_grid(scene, e, self.grid) for e in range(len(scene.envs))]))

    def __call__(self, points: Tensor, env: Tensor) -> Tensor:
        if self.grid is not None:
            self.values = self.values.to(points.device)
            return self.grid.read_torch(self.values, points.detach(), env).to(dtype=points.dtype)
        if all(hasattr(e, "signed_distance_torch") for e in self.scene.envs):
            d = torch.empty(len(points), dtype=torch.float32)
            flat, env = points.detach().cpu(), env.cpu()
            for e in env.unique().tolist():
                sel = env == e
                d[sel] = self.scene.envs[e].signed_distance_torch(flat[sel])
            return self.scene.speed_of(d).to(device=points.device, dtype=points.dtype)
        s = speeds(self.scene, points.detach().cpu().double().numpy(), env.cpu().numpy())
        return torch.from_numpy(s).to(device=points.device, dtype=points.dtype)
