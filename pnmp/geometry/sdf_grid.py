"""The signed distance of a box scene sampled on a regular grid, read back by trilinear interpolation.

The grid reaches ``margin`` beyond every box and its outermost layer holds ``margin`` itself, so a point
outside reads ``margin``, a lower bound there. Inside, the read of the 1-Lipschitz distance errs by at most
sqrt(3) h / 2 (h the grid step, ``Grid.error_bound``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from pnmp.grid import Grid


def box_sdf_on_grid(axes: list[np.ndarray], centers: np.ndarray, halves: np.ndarray) -> np.ndarray:
    """The union-of-boxes signed distance of ``pnmp.scenes.boxes`` on the grid axes[0] x axes[1] x axes[2],
    shape (nx, ny, nz), evaluated separably: q_i = |x_i - c_i| - h_i is one vector per axis and box."""
    out = np.full([len(a) for a in axes], np.inf, dtype=np.float32)
    for c, h in zip(centers, halves):
        qx, qy, qz = (np.abs(a - ci) - hi for a, ci, hi in zip(axes, c, h))
        qx, qy, qz = qx[:, None, None], qy[None, :, None], qz[None, None, :]
        outside = np.sqrt(np.maximum(qx, 0) ** 2 + np.maximum(qy, 0) ** 2 + np.maximum(qz, 0) ** 2)
        inside = np.minimum(np.maximum(np.maximum(qx, qy), qz), 0)
        np.minimum(out, outside + inside, out=out)
    return out


@dataclass(frozen=True)
class SdfGrid:
    grid: Grid              # world frame, step ``sdf_resolution`` on every axis
    values: torch.Tensor    # (nx, ny, nz) float32
    margin: float

    @classmethod
    def from_boxes(cls, centers: np.ndarray, halves: np.ndarray, step: float, margin: float) -> SdfGrid:
        lower = (centers - halves).min(0) - margin
        n = np.ceil(((centers + halves).max(0) + margin - lower) / step).astype(int) + 1
        grid = Grid(tuple(lower.tolist()), tuple((lower + (n - 1) * step).tolist()), tuple(n.tolist()))
        values = np.minimum(box_sdf_on_grid(grid.axes, centers, halves), margin)
        values[[0, -1]] = values[:, [0, -1]] = values[:, :, [0, -1]] = margin
        return cls(grid, torch.as_tensor(values), float(margin))

    @property
    def error_bound(self) -> float:
        """Largest interpolation error of a 1-Lipschitz function: sqrt(3) h / 2."""
        return self.grid.error_bound(1.0)

    def __call__(self, points: torch.Tensor) -> torch.Tensor:
        """Distance at world points (N, P, 3) -> (N, P)."""
        return self.grid.read_torch(self.values, points)
