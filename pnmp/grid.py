"""A regular grid over a box: its nodes, values sampled on them, multilinear reads and fast marching.

Axis i holds ``shape[i]`` nodes from ``lower[i]`` to ``upper[i]``, spacing h_i = (upper_i - lower_i) /
(shape_i - 1); node (k_0, ..., k_{d-1}) is at x_i = lower_i + k_i h_i, and values are stored in C order
(axis 0 slowest). A multilinear read is a convex combination of the 2^d corners of the point's cell,
weights prod_i (t_i or 1 - t_i) with t_i its fraction along axis i; points outside read the boundary.
For an L-Lipschitz f the read errs by at most sum_c w_c L |c - q| <= L sqrt(sum_i h_i^2 t_i (1 - t_i))
<= L |h| / 2, |h| the cell diagonal (Jensen over the corners' independent coordinates).
torch and scikit-fmm are imported by the methods that need them: loading a scene needs neither.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import DTypeLike

from pnmp.bars import track
from pnmp.errors import PnmpError

if TYPE_CHECKING:
    from torch import Tensor


@dataclass(frozen=True)
class Grid:
    """``shape[i]`` nodes from ``lower[i]`` to ``upper[i]`` on axis i."""

    lower: tuple[float, ...]
    upper: tuple[float, ...]
    shape: tuple[int, ...]

    def __post_init__(self) -> None:
        if not len(self.lower) == len(self.upper) == len(self.shape):
            raise ValueError(f"grid: lower, upper and shape differ in length: {self}")
        if min(self.shape) < 2 or any(hi <= lo for lo, hi in zip(self.lower, self.upper)):
            raise ValueError(f"grid: every axis needs two nodes and upper > lower: {self}")

    @classmethod
    def cube(cls, n: int, dim: int) -> Grid:
        """n nodes per axis over [-0.5, 0.5]^dim, spacing 1 / (n - 1)."""
        return cls((-0.5,) * dim, (0.5,) * dim, (n,) * dim)

    @property
    def dim(self) -> int:
        return len(self.shape)

    @property
    def size(self) -> int:
        """The number of nodes, prod_i shape_i."""
        return int(np.prod(self.shape))

    @property
    def axes(self) -> list[np.ndarray]:
        """The node coordinates along each axis."""
        return [np.linspace(lo, hi, n) for lo, hi, n in zip(self.lower, self.upper, self.shape)]

    @property
    def spacing(self) -> np.ndarray:
        """h_i = (upper_i - lower_i) / (shape_i - 1), (dim,)."""
        return (np.array(self.upper) - np.array(self.lower)) / (np.array(self.shape) - 1)

    def nodes(self) -> np.ndarray:
        """All nodes, (size, dim), in C order."""
        return np.stack(np.meshgrid(*self.axes, indexing="ij"), -1).reshape(-1, self.dim)

    def error_bound(self, lipschitz: float) -> float:
        """Largest multilinear read error of a ``lipschitz``-Lipschitz function: L |h| / 2."""
        return float(lipschitz * np.linalg.norm(self.spacing) / 2)

    def sample(self, fn: Callable[[np.ndarray], np.ndarray], dtype: DTypeLike = np.float64, chunk: int = 262_144,
               progress: bool = False, description: str = "grid") -> np.ndarray:
        """fn at every node, ``chunk`` nodes per call, as an array of ``shape`` (a progress bar with
        ``progress``)."""
        nodes = self.nodes()
        values = np.empty(len(nodes), dtype)
        for i in track(range(0, len(nodes), chunk), description=description, disable=not progress):
            values[i : i + chunk] = fn(nodes[i : i + chunk])
        return values.reshape(self.shape)

    def _index_scale(self) -> np.ndarray:
        """Node index per unit length along each axis, 1 / h_i."""
        return (np.array(self.shape) - 1) / (np.array(self.upper) - np.array(self.lower))

    def read(self, values: np.ndarray, points: np.ndarray) -> np.ndarray:
        """Multilinear read of ``values`` (``shape``) at ``points`` (N, dim), as float64 (N,)."""
        from scipy.ndimage import map_coordinates   # scipy.ndimage: imported where a grid is read in numpy

        index = ((np.asarray(points, np.float64) - np.array(self.lower)) * self._index_scale()).T
        return map_coordinates(values, index, order=1, mode="nearest").astype(np.float64)

    def read_torch(self, values: Tensor, points: Tensor, env: Tensor | None = None, chunk: int = 65_536,
                   gradient: bool = False) -> Tensor | tuple[Tensor, Tensor]:
        """Multilinear read at ``points`` (..., dim) -> (...), in the dtype of ``values``: of one grid of
        values (``shape``), or, with ``env`` (...), of grid env[j] of a stack (E, *shape). ``chunk``
        points at a time, so that the temporaries stay in cache (1.7 times as fast on a CPU as one pass).
        With ``gradient``, (read, its gradient (..., dim)): d read / d x_k = (1 / h_k) sum_c v_c (+-1)
        prod_{i != k} w_{c,i} (+ for the corner's upper node along k), zero across a boundary face outside
        the grid; multilinear in each cell, so its pure second derivatives are zero there. Both are
        differentiable in ``points`` by autograd too."""
        import torch

        flat = points.reshape(-1, self.dim)
        env = None if env is None else env.reshape(-1).to(points.device)
        parts = [self._read_chunk(values, flat[i : i + chunk], None if env is None else env[i : i + chunk], gradient)
                 for i in range(0, max(len(flat), 1), chunk)]
        read = torch.cat([value for value, _ in parts]).reshape(points.shape[:-1])
        return (read, torch.cat([grad for _, grad in parts]).reshape(points.shape)) if gradient else read

    def _read_chunk(self, values: Tensor, points: Tensor, env: Tensor | None,
                    gradient: bool) -> tuple[Tensor, Tensor | None]:
        """:meth:`read_torch` of points (N, dim), env (N,) or None -> (N,), and with ``gradient`` (N, dim)."""
        import torch

        by_axis = points.T.contiguous()   # (dim, N): contiguous rows are faster
        like = {"dtype": points.dtype, "device": points.device}
        top, lower, scale = (torch.tensor(x, **like)[:, None]
                             for x in (np.array(self.shape) - 1.0, self.lower, self._index_scale()))
        raw = (by_axis - lower) * scale   # the points in grid units
        u = raw.clamp(torch.zeros_like(top), top)
        base = u.floor().clamp_(max=top - 1)
        frac = u - base
        strides = [int(np.prod(self.shape[axis + 1 :])) for axis in range(self.dim)]
        origin = sum(index * stride for index, stride in zip(base.long(), strides))
        if env is not None:
            origin = origin + env * self.size
        flat = values.reshape(-1)
        offsets = [int(np.dot(corner, strides)) for corner in itertools.product((0, 1), repeat=self.dim)]
        ones = torch.ones(len(points), dtype=values.dtype, device=points.device)
        read = _combine(flat, origin, offsets, _corner_weights(ones, [(1 - t, t) for t in frac]))
        if not gradient:
            return read, None
        inside = (raw > 0) & (raw < top)   # (dim, N)
        rate = scale * inside   # d t_k / d x_k: 1 / h_k inside the grid, 0 where the read is the face's
        grad = [_combine(flat, origin, offsets, _corner_weights(ones, [(-rate[k], rate[k]) if i == k else (1 - t, t)
                                                            for i, t in enumerate(frac)]))
                for k in range(self.dim)]
        return read, torch.stack(grad, -1)

    def travel_time(self, speed: np.ndarray, source: np.ndarray, blocked: np.ndarray | None = None) -> np.ndarray:
        """T(source, node) at every node for |grad T| = 1 / speed (``speed`` of ``shape``): scikit-fmm from the
        zero level set of phi = |x - source| - max_i h_i; the nodes inside it get |x - source| / speed. Nodes
        where ``blocked`` (bool, ``shape``) holds are impassable: T is infinite there and at every node they
        cut off from the source."""
        import skfmm

        radius = np.linalg.norm(self.nodes().reshape(*self.shape, self.dim) - source, axis=-1)
        phi = radius - self.spacing.max()
        if blocked is not None:
            phi = np.ma.MaskedArray(phi, blocked)
        t = skfmm.travel_time(phi, speed, dx=self.spacing)
        t = np.ma.filled(t, np.inf) if np.ma.isMaskedArray(t) else np.asarray(t)
        inside = np.asarray(phi < 0) if blocked is None else np.ma.filled(phi < 0, False)
        t[inside] = (radius / speed)[inside]
        return t


def _corner_weights(ones: Tensor, factors: list[tuple[Tensor, Tensor]]) -> list[Tensor]:
    """prod_i (a_i or b_i) for each corner in ``itertools.product((0, 1), ...)`` order, from the factors
    (a_i, b_i) of each axis: the read's weights with (1 - t_i, t_i)."""
    weights = [ones]
    for lo, hi in factors:
        weights = [w * f for w in weights for f in (lo, hi)]
    return weights


def _combine(flat: Tensor, origin: Tensor, offsets: list[int], weights: list[Tensor]) -> Tensor:
    """sum_c weights_c flat[origin + offsets_c] (each corner's indices made as it is read: they stay in cache)."""
    import torch

    out = torch.zeros_like(weights[0])
    for weight, offset in zip(weights, offsets):
        out = out + weight * flat.index_select(0, origin + offset)
    return out


def grid_nodes_where(mask: np.ndarray, where: str, what: str) -> np.ndarray:
    """The indices of the grid nodes where ``mask`` holds; a one-line error naming ``where`` (the scene file
    and environment) and ``what`` when none does."""
    found = np.flatnonzero(mask)
    if not len(found):
        raise PnmpError(f"{where}: no grid node {what} of {len(mask)}: leave more free "
                        f"space or refine the grid (the fmm baseline's grid_2d / grid_3d)")
    return found
