"""A signed distance sampled on a regular grid over [-0.5, 0.5]^3 and read back by trilinear interpolation."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from rich.progress import track
from scipy.ndimage import map_coordinates


@dataclass(frozen=True)
class DistanceGrid:
    """``values[i, j, k]`` is the distance at node (x_i, y_j, z_k), x_i = -0.5 + i / (n - 1)."""

    values: np.ndarray   # (n, n, n) float32

    @property
    def resolution(self) -> int:
        return self.values.shape[0]

    @property
    def spacing(self) -> float:
        return 1.0 / (self.resolution - 1)

    @staticmethod
    def nodes(n: int) -> np.ndarray:
        axis = np.linspace(-0.5, 0.5, n)
        return np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), -1).reshape(-1, 3)

    @classmethod
    def build(cls, fn: Callable[[np.ndarray], np.ndarray], n: int, chunk: int = 262_144,
              progress: bool = True) -> DistanceGrid:
        nodes = cls.nodes(n)
        values = np.empty(len(nodes), np.float32)
        for i in track(range(0, len(nodes), chunk), description=f"distance grid {n}^3", disable=not progress):
            values[i : i + chunk] = fn(nodes[i : i + chunk])
        return cls(values.reshape(n, n, n))

    def __call__(self, q: np.ndarray) -> np.ndarray:
        """Trilinear interpolation at ``q`` (N, 3); points outside the cube take the nearest boundary value.
        For a distance (1-Lipschitz) the error is at most about spacing / 2 (a kink between nodes) and
        O(spacing^2 x curvature) where the distance is smooth."""
        idx = ((np.asarray(q, np.float64) + 0.5) * (self.resolution - 1)).T
        return map_coordinates(self.values, idx, order=1, mode="nearest").astype(np.float64)
