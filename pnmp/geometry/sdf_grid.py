"""The signed distance of a box scene sampled on a regular grid, read back as a lower bound.

The grid holds m(x) = min(sdf(x), margin), which is 1-Lipschitz; it reaches ``margin`` beyond every box,
so m = margin outside it. The read at a point x takes the nearest node g (clamped into the grid) and
returns m(g) - |x - g*| <= m(x), with g* the unclamped nearest node (outside the grid m(g) = margin and
|x - g*| <= sqrt(3) h / 2): conservative, and at most 2 |x - g*| <= sqrt(3) h (``error_bound``) too low.
One random memory read per point (the values are float16, rounded down, to halve the memory it touches),
about 40-65 ns per point on one core of the 2-core machine. Obstacles of any shape (rotated boxes,
cylinders, spheres, meshes: ``pnmp.solids``) only change how the grid is filled.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
import torch

from pnmp.atomic import write_npz
from pnmp.errors import PnmpError
from pnmp.geometry.surface import SurfaceDistance, inside_test
from pnmp.grid import Grid
from pnmp.solids import Obstacles, Solid


def box_sdf_on_grid(axes: list[np.ndarray], centers: np.ndarray, halves: np.ndarray, cap: float = np.inf) -> np.ndarray:
    """min(cap, the union-of-boxes signed distance of ``pnmp.boxes``) on the grid axes[0] x axes[1] x
    axes[2], shape (nx, ny, nz), evaluated separably (q_i = |x_i - c_i| - h_i is one vector per axis and
    box) over the block of nodes within ``cap`` of each box, in float32."""
    out = np.full([len(a) for a in axes], cap, dtype=np.float32)
    for c, h in zip(centers, halves):
        q = [np.abs(a.astype(np.float32) - np.float32(ci)) - np.float32(hi) for a, ci, hi in zip(axes, c, h)]
        if not all((v < cap).any() for v in q):
            continue
        block = tuple(slice(int(np.argmax(v < cap)), len(v) - int(np.argmax(v[::-1] < cap))) for v in q)
        qx, qy, qz = (v[b] for v, b in zip(q, block))
        qx, qy, qz = qx[:, None, None], qy[None, :, None], qz[None, None, :]
        outside = np.sqrt(np.maximum(qx, 0) ** 2 + np.maximum(qy, 0) ** 2 + np.maximum(qz, 0) ** 2)
        inside = np.minimum(np.maximum(np.maximum(qx, qy), qz), 0)
        np.minimum(out[block], outside + inside, out=out[block])
    return out


def fill_grid(solid: Solid, axes: list[np.ndarray], out: np.ndarray, cap: float) -> None:
    """out = min(out, the solid's signed distance) on the block of grid nodes within ``cap`` of its
    bounds (the others are at least ``cap`` away). A primitive's is exact; a mesh's is its surface
    distance, exact within ``cap`` of it, negated inside (ray parity when watertight, else winding)."""
    lo, hi = solid.bounds
    block = tuple(slice(int(np.searchsorted(a, l - cap)), int(np.searchsorted(a, h + cap, side="right")))
                  for a, l, h in zip(axes, lo, hi))
    if any(b.stop <= b.start for b in block):
        return
    nodes = np.stack(np.meshgrid(*[a[b] for a, b in zip(axes, block)], indexing="ij"), -1).reshape(-1, 3)
    if solid.kind == "mesh":
        spacing = float(min(a[1] - a[0] for a in axes))
        surface = SurfaceDistance.of_mesh(solid.mesh, spacing, refine=cap + spacing)
        inside = inside_test(solid.mesh, "parity" if solid.mesh.is_watertight else "winding")
        d = surface(nodes)
        values = np.where(inside(nodes), -d, d)
    else:
        values = solid.signed_distance(nodes)
    shape = tuple(b.stop - b.start for b in block)
    np.minimum(out[block], values.reshape(shape).astype(np.float32), out=out[block])


CACHE_VERSION = 1   # part of a cached grid's key: raise it when the way grids are filled changes


@dataclass(frozen=True)
class SdfGrid:
    grid: Grid              # world frame, step ``sdf_resolution`` on every axis
    values: torch.Tensor    # (nx, ny, nz) float16 (half the memory, so faster random reads), rounded down
    margin: float

    @classmethod
    def from_obstacles(cls, obstacles: Obstacles, step: float, margin: float, cache_dir: Path | None = None) -> SdfGrid:
        """The grid over the obstacles' bounds widened by ``margin``: the axis-aligned boxes filled
        separably (:func:`box_sdf_on_grid`), every other solid by its own distance (:func:`fill_grid`).
        With solids other than axis-aligned boxes (seconds to fill at 5 mm, a mesh more: docs/results.md)
        and a ``cache_dir``, its values are cached there under a hash of the obstacles, the step, the margin
        and CACHE_VERSION."""
        bounds = obstacles.bounds
        lower = bounds[0] - margin
        n = np.ceil((bounds[1] + margin - lower) / step).astype(int) + 1
        grid = Grid(tuple(lower.tolist()), tuple((lower + (n - 1) * step).tolist()), tuple(n.tolist()))
        if grid.size >= 2**24:
            raise PnmpError(f"robot.sdf_resolution: {step} m gives a grid of {grid.size} nodes around the "
                            f"obstacles, over 2^24: choose a coarser one")
        path = None
        if cache_dir is not None and obstacles.solids:
            key = hashlib.sha256(f"{CACHE_VERSION} {step!r} {margin!r}".encode())
            for array in obstacles.fingerprint():
                key.update(np.ascontiguousarray(array).tobytes())
            path = cache_dir / f"arm-grid-{key.hexdigest()[:16]}.npz"
            if path.is_file():
                with np.load(path) as cached:
                    return cls(grid, torch.as_tensor(cached["values"]), float(margin))
        values = box_sdf_on_grid(grid.axes, obstacles.centers, obstacles.halves, margin)
        for solid in obstacles.solids:
            fill_grid(solid, grid.axes, values, margin)
        values[[0, -1]] = values[:, [0, -1]] = values[:, :, [0, -1]] = margin
        half = torch.as_tensor(values).half()   # rounded down: the read stays a lower bound
        half = torch.where(half.float() > torch.as_tensor(values), half.nextafter(torch.tensor(-np.inf).half()), half)
        if path is not None:
            write_npz(path, values=half.numpy())
        return cls(grid, half, float(margin))

    @property
    def error_bound(self) -> float:
        """Largest amount by which a read is below m(x): 2 |x - g*| <= sqrt(3) h."""
        return 2 * self.grid.error_bound(1.0)

    @cached_property
    def _flat16(self) -> np.ndarray:
        """The values, flat, as a numpy array (float16)."""
        return self.values.reshape(-1).numpy()

    def __call__(self, points: torch.Tensor | np.ndarray) -> torch.Tensor | np.ndarray:
        """m(g) - |x - g*| at world points (..., 3, N) (coordinates on the second-last axis) -> (..., N), a
        numpy array for numpy points (no torch cost per operation at small batches). The node index is kept
        in float32 (exact below 2^24 nodes), one product with the strides."""
        nx, ny, nz = self.grid.shape
        if isinstance(points, np.ndarray):
            like = points.dtype
            u = (points - np.asarray(self.grid.lower, like)[:, None]) / np.asarray(self.grid.spacing, like)[:, None]
            node = np.rint(u)
            w = np.square(u - node)
            offset = np.sqrt(w[..., 0, :] + w[..., 1, :] + w[..., 2, :]) * like.type(self.grid.spacing[0])
            np.clip(node, 0, np.array(self.grid.shape, like)[:, None] - 1, out=node)
            flat = (np.array([ny * nz, nz, 1], like) @ node).astype(np.int64)
            return self._flat16[flat] - offset
        like = points.dtype
        scale = torch.tensor(1 / self.grid.spacing, dtype=like)[:, None]
        shift = torch.tensor(-np.array(self.grid.lower) / self.grid.spacing, dtype=like)[:, None]
        u = torch.addcmul(shift, points, scale)            # (x - lower) / h, node units
        node = u.round()
        w = (u - node).square_()
        offset = (w[..., 0, :] + w[..., 1, :]).add_(w[..., 2, :]).sqrt_().mul_(float(self.grid.spacing[0]))
        for axis, n in enumerate(self.grid.shape):
            node[..., axis, :].clamp_(0, n - 1)
        strides = torch.tensor([ny * nz, nz, 1], dtype=like)
        flat = (strides @ node).to(torch.int32).reshape(-1)
        return self.values.reshape(-1).index_select(0, flat).reshape(offset.shape).to(like).sub_(offset)
