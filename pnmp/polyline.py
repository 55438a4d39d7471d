"""Points along a polyline, as the success check and the OMPL motion validator test them."""

from __future__ import annotations

import numpy as np


def densify(path: np.ndarray, resolution: float, norm: float = 2) -> np.ndarray:
    """Points along the polyline so that consecutive points are at most ``resolution`` apart in the
    ``norm`` (an order of ``numpy.linalg.norm``: 2 Euclidean, inf the largest coordinate)."""
    seg = np.diff(path, axis=0)
    n = np.maximum(1, np.ceil(np.linalg.norm(seg, ord=norm, axis=1) / resolution).astype(int))
    parts = [path[i] + np.linspace(0, 1, k, endpoint=False)[:, None] * seg[i] for i, k in enumerate(n)]
    return np.concatenate([*parts, path[-1:]])
