"""An environment's signed distance sampled once on a regular grid: what an environment-conditioned field
(``pnmp.model.conditioned_network``) reads of a world.

The grid is ``pnmp.grid.Grid.cube(n, d)``: n nodes per axis over [-0.5, 0.5]^d, spacing h = 1 / (n - 1), read
by ``Grid.read_torch`` with its gradient: at a point p, with u = (p + 0.5) / h, cell i = floor(u) and f = u - i,
d(p) = sum over the 2^d corners c of w_c D[i + c], w_c = prod_k (f_k if c_k else 1 - f_k), and d d / d p_k =
(1 / h) sum_c D[i + c] (+-1) prod_{j != k} w_{c,j} (+ for c_k = 1). Multilinear in each cell, so each pure
second derivative, hence the Laplacian, is zero inside a cell. Outside the grid the read is the nearest
face's (its gradient across the face is zero).
"""

from __future__ import annotations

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
