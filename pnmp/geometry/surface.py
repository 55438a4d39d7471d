"""Distance to a surface given as triangles or points, and inside tests for triangle meshes.

Unsigned distance: a k-d tree over dense surface samples (every triangle's centre plus even samples at
``spacing``) gives the nearest samples; within ``refine`` of the surface the exact point-triangle distance to
the triangles of the ``k`` nearest samples replaces it. Far from the surface the sample distance
overestimates the true one by at most the samples' covering radius (about ``spacing``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh
from scipy.spatial import cKDTree

MAX_SAMPLES = 3_000_000


@dataclass(frozen=True)
class SurfaceDistance:
    tree: cKDTree
    sample_face: np.ndarray | None   # triangle of each sample; None for a point cloud (samples are exact)
    triangles: np.ndarray | None     # (T, 3, 3)
    refine: float
    k: int = 10

    @classmethod
    def of_mesh(cls, mesh: trimesh.Trimesh, spacing: float, refine: float) -> SurfaceDistance:
        count = int(min(MAX_SAMPLES, mesh.area / spacing**2))
        samples, faces = trimesh.sample.sample_surface_even(mesh, count, radius=spacing / 2, seed=0)
        points = np.concatenate([mesh.triangles_center, samples])
        faces = np.concatenate([np.arange(len(mesh.faces)), faces])
        return cls(cKDTree(points), faces, np.asarray(mesh.triangles), refine)

    @classmethod
    def of_points(cls, points: np.ndarray) -> SurfaceDistance:
        return cls(cKDTree(points), None, None, 0.0)

    def __call__(self, q: np.ndarray, chunk: int = 200_000) -> np.ndarray:
        """Unsigned distance from ``q`` (N, 3) to the surface."""
        out = np.empty(len(q))
        for i in range(0, len(q), chunk):
            out[i : i + chunk] = self._chunk(q[i : i + chunk])
        return out

    def _chunk(self, q: np.ndarray) -> np.ndarray:
        if self.sample_face is None:
            return self.tree.query(q, workers=-1)[0]
        k = min(self.k, self.tree.n)
        dist, idx = self.tree.query(q, k=k, workers=-1)
        dist, idx = dist.reshape(len(q), k), idx.reshape(len(q), k)
        out = dist[:, 0].copy()
        near = np.flatnonzero(out < self.refine)
        if len(near):
            tri = self.triangles[self.sample_face[idx[near]].ravel()]
            p = np.repeat(q[near], k, axis=0)
            closest = trimesh.triangles.closest_point(tri, p)
            out[near] = np.linalg.norm(closest - p, axis=1).reshape(-1, k).min(axis=1)
        return out


def winding_number(triangles: np.ndarray, q: np.ndarray, chunk: int = 2_000_000) -> np.ndarray:
    """Generalised winding number w(q) = sum over triangles of the solid angle / (4 pi), with
    tan(Omega / 2) = a . (b x c) / (|a||b||c| + (a.b)|c| + (b.c)|a| + (c.a)|b|), a, b, c the corners minus q
    (van Oosterom and Strackee). 1 inside a closed surface, 0 outside, in between near an open one's holes.
    Costs O(points x triangles)."""
    out = np.zeros(len(q))
    per = max(1, chunk // len(triangles))
    for i in range(0, len(q), per):
        a, b, c = (triangles[None, :, j, :] - q[i : i + per, None, :] for j in range(3))
        la, lb, lc = (np.linalg.norm(v, axis=-1) for v in (a, b, c))
        det = np.einsum("ptk,ptk->pt", a, np.cross(b, c))
        den = (la * lb * lc + np.einsum("ptk,ptk->pt", a, b) * lc + np.einsum("ptk,ptk->pt", b, c) * la
               + np.einsum("ptk,ptk->pt", c, a) * lb)
        out[i : i + per] = np.arctan2(det, den).sum(axis=1) / (2 * np.pi)
    return out


def inside_test(mesh: trimesh.Trimesh, method: str):
    """A function q -> bool (N,): ``winding`` (winding number > 1/2) or ``parity`` (odd number of ray
    crossings, trimesh with embree)."""
    if method == "winding":
        triangles = np.asarray(mesh.triangles)
        return lambda q: winding_number(triangles, q) > 0.5
    return lambda q: mesh.ray.contains_points(q)
