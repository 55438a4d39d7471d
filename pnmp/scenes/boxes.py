"""Exact signed distance to a union of axis-aligned boxes."""

from __future__ import annotations

import numpy as np


def box_signed_distance(points: np.ndarray, centers: np.ndarray, halves: np.ndarray) -> np.ndarray:
    """Signed distance from ``points`` (N, d) to the union of boxes (M, d), negative inside.

    Per box, with q = |p - c| - h: sdf = |max(q, 0)| + min(max_i q_i, 0). The union takes the minimum,
    which is exact outside every box and has the right sign inside.
    """
    points = np.asarray(points, dtype=np.float64)
    if len(centers) == 0:
        return np.full(len(points), np.inf)
    out = np.empty(len(points))
    chunk = max(1, 4_000_000 // max(1, centers.size))
    for i in range(0, len(points), chunk):
        q = np.abs(points[i : i + chunk, None, :] - centers[None]) - halves[None]
        outside = np.linalg.norm(np.maximum(q, 0.0), axis=-1)
        inside = np.minimum(q.max(axis=-1), 0.0)
        out[i : i + chunk] = (outside + inside).min(axis=1)
    return out
