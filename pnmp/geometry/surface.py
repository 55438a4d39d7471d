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


def _edge_side(u: np.ndarray, v: np.ndarray, p: np.ndarray) -> np.ndarray:
    """The sign of orient(u, v, p + delta) in the xy plane for an infinitesimal delta = (e, e^2): the
    cross product's sign, and where it is 0 the sign of the perturbation's term, -(v_y - u_y), then
    (v_x - u_x) (simulation of simplicity). Computed from the edge's lexicographically first end, so that
    the two triangles of an edge get exactly opposite values and a ray through it counts once."""
    swap = (u[:, 0] > v[:, 0]) | ((u[:, 0] == v[:, 0]) & (u[:, 1] > v[:, 1]))
    a, b = np.where(swap[:, None], v, u), np.where(swap[:, None], u, v)
    cross = (b[:, 0] - a[:, 0]) * (p[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (p[:, 0] - a[:, 0])
    side = np.sign(cross)
    side = np.where(side == 0, np.sign(a[:, 1] - b[:, 1]), side)
    side = np.where(side == 0, np.sign(b[:, 0] - a[:, 0]), side)
    return np.where(swap, -side, side)


def _within(counts: np.ndarray) -> np.ndarray:
    """0, 1, ..., c - 1 for each count c, concatenated: each element's place in its group."""
    return np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)


def parity_inside(triangles: np.ndarray, q: np.ndarray, cells: int = 32) -> np.ndarray:
    """Whether each point of ``q`` (N, 3) is inside the closed surface of ``triangles`` (T, 3, 3): an odd
    number of triangles crossed by the ray from it along +z, the ray perturbed as in :func:`_edge_side`.
    Exact and deterministic (embree's ray test is neither on some meshes: repeated calls differ). The
    triangles are binned by their xy bounds in a ``cells`` x ``cells`` grid, so each point tests only the
    triangles of its cell."""
    xy = triangles[:, :, :2]
    lo, hi = xy.min((0, 1)), xy.max((0, 1))
    size = np.where(hi > lo, (hi - lo) / cells, 1.0)
    first = np.clip(((xy.min(1) - lo) // size).astype(int), 0, cells - 1)
    last = np.clip(((xy.max(1) - lo) // size).astype(int), 0, cells - 1)
    spans = last - first + 1
    tri = np.repeat(np.arange(len(triangles)), spans[:, 0] * spans[:, 1])
    offset = _within(spans[:, 0] * spans[:, 1])
    cell = (first[tri, 0] + offset // spans[tri, 1]) * cells + first[tri, 1] + offset % spans[tri, 1]
    order = np.argsort(cell, kind="stable")
    tri, starts = tri[order], np.searchsorted(cell[order], np.arange(cells * cells + 1))
    inside = np.zeros(len(q), bool)
    box = ((q[:, :2] >= lo) & (q[:, :2] <= hi)).all(1)
    at = np.flatnonzero(box)
    own = np.clip(((q[at, :2] - lo) // size).astype(int), 0, cells - 1)
    own = own[:, 0] * cells + own[:, 1]
    counts = starts[own + 1] - starts[own]
    point = np.repeat(at, counts)
    cand = tri[np.repeat(starts[own], counts) + _within(counts)]
    a, b, c, p = triangles[cand, 0], triangles[cand, 1], triangles[cand, 2], q[point]
    sides = np.stack([_edge_side(a, b, p), _edge_side(b, c, p), _edge_side(c, a, p)])
    hit = (sides == sides[0]).all(0)
    # the plane's height over p: z = a_z + (n_x (a_x - p_x) + n_y (a_y - p_y)) / n_z, n the normal
    n = np.cross(b - a, c - a)
    flat = n[:, 2] != 0
    hit &= flat
    z = a[:, 2] + (n[:, 0] * (a[:, 0] - p[:, 0]) + n[:, 1] * (a[:, 1] - p[:, 1])) / np.where(flat, n[:, 2], 1.0)
    hit &= z > p[:, 2]
    np.logical_xor.at(inside, point[hit], True)
    return inside


def inside_test(mesh: trimesh.Trimesh, method: str):
    """A function q -> bool (N,): ``winding`` (winding number > 1/2) or ``parity`` (odd number of ray
    crossings, trimesh with embree)."""
    if method == "winding":
        triangles = np.asarray(mesh.triangles)
        return lambda q: winding_number(triangles, q) > 0.5
    return lambda q: mesh.ray.contains_points(q)
