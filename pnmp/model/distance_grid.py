"""An environment's signed distance sampled once on a regular grid, and its multilinear interpolation with
the gradient: what an environment-conditioned field (``pnmp.model.conditioned_network``) reads of a world.

The grid is ``pnmp.grid.Grid.cube(n, d)``: n nodes per axis over [-0.5, 0.5]^d, spacing h = 1 / (n - 1);
:func:`read_grid` is ``Grid.read_torch``'s multilinear read with its gradient beside it. At a point p, with u = (p + 0.5)
/ h, cell i = floor(u) and f = u - i, the read is d(p) = sum over the 2^d corners c of w_c D[i + c],
w_c = prod_k (f_k if c_k else 1 - f_k), and d d / d p_k = (1 / h) sum_c D[i + c] (+-1) prod_{j != k} w_{c,j}
(+ for c_k = 1). Multilinear in each cell, so each pure second derivative, hence the Laplacian, is zero
inside a cell. Outside the grid the read is the nearest face's (its gradient across the face is zero).
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from typing import Protocol

import numpy as np
import torch
from torch import Tensor

from pnmp.grid import Grid


class HasDistance(Protocol):
    def signed_distance(self, q: np.ndarray) -> np.ndarray: ...


def distance_grids(envs: Sequence[HasDistance], dim: int, n: int) -> Tensor:
    """Each environment's signed distance at the nodes of ``Grid.cube(n, dim)`` (C order), (len(envs), n^dim)
    float32."""
    grid = Grid.cube(n, dim)
    return torch.as_tensor(np.stack([grid.sample(e.signed_distance, np.float32).reshape(-1) for e in envs]))


def read_grid(grids: Tensor, n: int, env: Tensor, points: Tensor, gradient: bool) -> tuple[Tensor, Tensor | None]:
    """d at ``points`` (N, K, d) in environment env_i (N,) of ``grids`` (E, n^d): values (N, K) and, with
    ``gradient``, d d / d p (N, K, d) by the formula above (differentiable in ``points`` by autograd too)."""
    dim = points.shape[-1]
    u = ((points + 0.5) * (n - 1)).clamp(0, n - 1)
    cell = u.detach().floor().clamp(max=n - 2)
    f = u - cell
    cell = cell.long()
    strides = torch.tensor([n ** (dim - 1 - k) for k in range(dim)], device=points.device)
    base = env[:, None] * n ** dim + (cell * strides).sum(-1)                      # (N, K)
    corners = torch.tensor(list(itertools.product((0, 1), repeat=dim)), device=points.device)   # (C, d)
    values = grids.reshape(-1)[base[..., None] + (corners * strides).sum(-1)]     # (N, K, C)
    on = corners.bool()
    w = torch.where(on, f[..., None, :], 1 - f[..., None, :])                      # (N, K, C, d)
    value = (values * w.prod(-1)).sum(-1)
    if not gradient:
        return value, None
    inside = ((points + 0.5) * (n - 1) > 0) & ((points + 0.5) * (n - 1) < n - 1)  # (N, K, d)
    sign = torch.where(on, 1.0, -1.0).to(points.dtype)
    parts = []
    for k in range(dim):
        others = torch.cat([w[..., :k], w[..., k + 1:]], -1).prod(-1)              # (N, K, C)
        parts.append((values * sign[:, k] * others).sum(-1))
    return value, torch.stack(parts, -1) * (n - 1) * inside
