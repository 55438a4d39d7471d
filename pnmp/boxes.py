"""Exact signed distance to a union of axis-aligned boxes."""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def _point_distance(p, centers, halves, lo, hi):
    """min over boxes lo..hi-1 of |max(q, 0)| + min(max_k q_k, 0), q = |p - c| - h, for one point p (d,)."""
    best = math.inf
    for b in range(lo, hi):
        outside, inside = 0.0, -math.inf
        for k in range(p.shape[0]):
            q = abs(p[k] - centers[b, k]) - halves[b, k]
            if q > 0:
                outside += q * q
            inside = max(inside, q)
        best = min(best, math.sqrt(outside) + min(inside, 0.0))
    return best


@njit(cache=True)
def _union_distance(points, env, offsets, centers, halves, out):
    for i in range(points.shape[0]):
        out[i] = _point_distance(points[i], centers, halves, offsets[env[i]], offsets[env[i] + 1])


def _packed(points: np.ndarray, centers: np.ndarray, halves: np.ndarray, env: np.ndarray | None,
            offsets: np.ndarray | None) -> tuple[np.ndarray, ...]:
    """The kernels' arrays: float64 contiguous points and boxes (M, d), each row's environment (N,) and the
    environments' box ranges (E + 1,); without ``env``, one environment of all the boxes."""
    d = points.shape[1]
    centers = np.ascontiguousarray(centers, dtype=np.float64).reshape(-1, d)
    if env is None:
        env, offsets = np.zeros(len(points), np.int64), np.array([0, len(centers)], np.int64)
    return (np.ascontiguousarray(env, np.int64), np.ascontiguousarray(offsets, np.int64), centers,
            np.ascontiguousarray(halves, dtype=np.float64).reshape(-1, d))


def box_signed_distance(points: np.ndarray, centers: np.ndarray, halves: np.ndarray, env: np.ndarray | None = None,
                        offsets: np.ndarray | None = None) -> np.ndarray:
    """Signed distance from ``points`` (N, d) to the union of boxes (M, d), negative inside; with ``env``
    (N,) and ``offsets`` (E + 1,), point i to the union of boxes offsets[env_i] .. offsets[env_i + 1] - 1
    (several environments' boxes in one array, ``pnmp.scenes.environment.BoxEnvironments``).

    Per box, with q = |p - c| - h: sdf = |max(q, 0)| + min(max_i q_i, 0). The union takes the minimum,
    which is exact outside every box and has the right sign inside. A compiled loop over points and boxes
    (the success check tests hundreds of thousands of points per evaluation).
    """
    points = np.ascontiguousarray(points, dtype=np.float64)
    out = np.empty(len(points))
    _union_distance(points, *_packed(points, centers, halves, env, offsets), out)
    return out


@njit(cache=True)
def _advance_free(a, b, resolution, bound, env, offsets, centers, halves, free):
    """Per segment i, among the boxes offsets[env_i] .. offsets[env_i + 1] - 1: whether both ends lie in the
    box |q| <= bound and every one of its check points t_k = k / (n - 1), n = max(1, ceil(L / resolution)) + 1,
    has positive distance to the boxes, visited by conservative advancement: from point k the next one tested
    is k + max(1, ceil(c / step)), step = L / (n - 1), c the distance at k shrunk for rounding (the distance is
    1-Lipschitz, so the skipped points are free). The distance is :func:`_point_distance`, as for
    :func:`box_signed_distance`."""
    dim = a.shape[1]
    p = np.empty(dim)
    for i in range(a.shape[0]):
        length, inside_bound = 0.0, True
        for d in range(dim):
            length += (b[i, d] - a[i, d]) ** 2
            inside_bound = inside_bound and abs(a[i, d]) <= bound and abs(b[i, d]) <= bound
        length = math.sqrt(length)
        free[i] = inside_bound
        if not inside_bound:
            continue
        lo, hi = offsets[env[i]], offsets[env[i] + 1]
        last = max(1.0, math.ceil(length / resolution))
        per_length = last / length if length > 0 else 1.0
        k = 0.0
        while k <= last:
            t = k / last
            for d in range(dim):
                p[d] = a[i, d] + t * (b[i, d] - a[i, d])
            best = _point_distance(p, centers, halves, lo, hi)
            if best <= 0:
                free[i] = False
                break
            safe = max(best * (1 - 1e-9) - 1e-12, 0.0)   # rounding of |t_j - t_k| L
            k += max(1.0, math.ceil(safe * per_length))


def boxes_segments_free(a: np.ndarray, b: np.ndarray, resolution: float, bound: float, centers: np.ndarray,
                        halves: np.ndarray, env: np.ndarray | None = None,
                        offsets: np.ndarray | None = None) -> np.ndarray:
    """Whether each segment a_i -> b_i (N, d) stays in |q| <= bound with its check points, ``resolution``
    apart at most, out of the union of boxes (with ``env`` and ``offsets``, of its environment's boxes, as
    :func:`box_signed_distance`): :func:`_advance_free`'s compiled walk."""
    free = np.empty(len(a), np.bool_)
    _advance_free(np.ascontiguousarray(a, np.float64), np.ascontiguousarray(b, np.float64), float(resolution),
                  float(bound), *_packed(a, centers, halves, env, offsets), free)
    return free
