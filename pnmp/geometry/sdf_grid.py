"""The signed distance of a box scene sampled on a regular grid, read back by trilinear interpolation.

Interpolating a 1-Lipschitz function from the corners of its cell errs by at most sqrt(3) h (h the grid
step). The grid reaches ``margin`` beyond every box and its outermost layer holds ``margin`` itself, so a
point outside reads ``margin``, a lower bound there.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
import torch.nn.functional as F



def box_sdf_on_grid(axes: list[np.ndarray], centers: np.ndarray, halves: np.ndarray) -> np.ndarray:
    """The union-of-boxes signed distance of ``pnmp.scenes.boxes`` on the grid axes[0] x axes[1] x axes[2],
    shape (nz, ny, nx), evaluated separably: q_i = |x_i - c_i| - h_i is one vector per axis and box."""
    out = np.full([len(a) for a in reversed(axes)], np.inf, dtype=np.float32)
    for c, h in zip(centers, halves):
        qx, qy, qz = (np.abs(a - ci) - hi for a, ci, hi in zip(axes, c, h))
        qz, qy, qx = qz[:, None, None], qy[None, :, None], qx[None, None, :]
        outside = np.sqrt(np.maximum(qx, 0) ** 2 + np.maximum(qy, 0) ** 2 + np.maximum(qz, 0) ** 2)
        inside = np.minimum(np.maximum(np.maximum(qx, qy), qz), 0)
        np.minimum(out, outside + inside, out=out)
    return out


@dataclass(frozen=True)
class SdfGrid:
    values: torch.Tensor   # (1, 1, nz, ny, nx) float32
    lower: torch.Tensor    # (3,) world coordinates of the first grid point
    upper: torch.Tensor    # (3,) of the last
    margin: float
    step: float

    @classmethod
    def from_boxes(cls, centers: np.ndarray, halves: np.ndarray, step: float, margin: float) -> SdfGrid:
        lower = (centers - halves).min(0) - margin
        upper = (centers + halves).max(0) + margin
        n = np.ceil((upper - lower) / step).astype(int) + 1
        upper = lower + (n - 1) * step
        axes = [np.linspace(lower[i], upper[i], n[i]) for i in range(3)]
        values = np.minimum(box_sdf_on_grid(axes, centers, halves), margin)
        values[[0, -1]] = values[:, [0, -1]] = values[:, :, [0, -1]] = margin
        values = values[None, None]
        return cls(torch.as_tensor(values), torch.as_tensor(lower, dtype=torch.float32),
                   torch.as_tensor(upper, dtype=torch.float32), float(margin), float(step))

    @property
    def error_bound(self) -> float:
        """Largest interpolation error of a 1-Lipschitz function: sqrt(3) h."""
        return float(np.sqrt(3) * self.step)

    def __call__(self, points: torch.Tensor) -> torch.Tensor:
        """Distance at world points (N, P, 3) -> (N, P)."""
        u = (points - self.lower) * (2 / (self.upper - self.lower)) - 1
        return F.grid_sample(self.values, u.reshape(1, 1, 1, -1, 3), mode="bilinear", padding_mode="border",
                             align_corners=True).reshape(points.shape[:-1])
