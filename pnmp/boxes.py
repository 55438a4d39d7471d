"""Exact signed distance to a union of axis-aligned boxes."""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def _union_distance(points, centers, halves, out):
    for i in range(points.shape[0]):
        best = math.inf
        for b in range(centers.shape[0]):
            outside, inside = 0.0, -math.inf
            for k in range(points.shape[1]):
                q = abs(points[i, k] - centers[b, k]) - halves[b, k]
                if q > 0:
                    outside += q * q
                inside = max(inside, q)
            best = min(best, math.sqrt(outside) + min(inside, 0.0))
        out[i] = best


def box_signed_distance(points: np.ndarray, centers: np.ndarray, halves: np.ndarray) -> np.ndarray:
    """Signed distance from ``points`` (N, d) to the union of boxes (M, d), negative inside.

    Per box, with q = |p - c| - h: sdf = |max(q, 0)| + min(max_i q_i, 0). The union takes the minimum,
    which is exact outside every box and has the right sign inside. A compiled loop over points and boxes
    (the success check tests hundreds of thousands of points per evaluation).
    """
    points = np.ascontiguousarray(points, dtype=np.float64)
    d = points.shape[1]
    as_boxes = lambda a: np.ascontiguousarray(a, dtype=np.float64).reshape(-1, d)  # noqa: E731
    out = np.empty(len(points))
    _union_distance(points, as_boxes(centers), as_boxes(halves), out)
    return out
