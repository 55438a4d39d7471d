"""A fast batched clearance of an arm: surface points of its links against the scene's signed distance,
and spheres covering its links against each other.

Robot-scene: d~(q) = min over sampled surface points p of sdf(p). With the points covering each link's
surface to within delta (the farthest-point spacing, reported), and sdf 1-Lipschitz, the true distance d
satisfies d <= d~ <= d + delta (plus the grid's interpolation error).
Self: d_self(q) = min over spheres i, j of non-adjacent links of |c_i - c_j| - r_i - r_j, with each link
covered by up to ten spheres inscribed in it and grown by a tolerance; no bound holds (thin rims stay
uncovered, the grown spheres bulge), so benchmarks/arm_labelling.py measures how often it agrees with fcl.
Links (and link pairs) whose bounding spheres are surely farther than a cap are skipped.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
import trimesh
from scipy.spatial import cKDTree

from pnmp.geometry.sdf_grid import SdfGrid
from pnmp.robots.arm import SerialArm
from pnmp.robots.urdf import CollisionShape


def farthest_points(points: np.ndarray, count: int) -> tuple[np.ndarray, float]:
    """``count`` of ``points`` chosen greedily farthest from those already chosen, and the covering radius
    (the largest distance from any of ``points`` to its nearest chosen point)."""
    chosen = [0]
    dist = np.linalg.norm(points - points[0], axis=1)
    for _ in range(1, min(count, len(points))):
        chosen.append(int(dist.argmax()))
        dist = np.minimum(dist, np.linalg.norm(points - points[chosen[-1]], axis=1))
    return points[chosen], float(dist.max())


def shape_spheres(shape: CollisionShape, rng: np.random.Generator, tolerance: float) -> tuple[np.ndarray, np.ndarray]:
    """A sphere primitive is its own sphere; any other shape is covered by :func:`covering_spheres`."""
    if shape.kind == "sphere":
        return shape.origin[None, :3, 3], np.array(shape.params)
    return covering_spheres(shape.mesh, rng, tolerance)


def covering_spheres(mesh: trimesh.Trimesh, rng: np.random.Generator, tolerance: float, coverage: float = 0.97,
                     max_spheres: int = 10, samples: int = 1500, candidates: int = 600) -> tuple[np.ndarray, np.ndarray]:
    """Spheres inscribed in a closed mesh and grown by ``tolerance``. Candidates are random interior points
    with radius the distance to the nearest of ``samples`` surface points; a greedy set cover picks the
    candidate covering most uncovered surface points until ``coverage`` of them are covered or
    ``max_spheres`` are chosen (the thin rims left over make the self distance slightly optimistic there)."""
    surface = trimesh.sample.sample_surface(mesh, samples, seed=int(rng.integers(2**31)))[0]
    box = rng.uniform(mesh.bounds[0], mesh.bounds[1], size=(candidates, 3))
    box = box[mesh.contains(box)]
    radius = cKDTree(surface).query(box)[0]
    covers = np.linalg.norm(surface[None] - box[:, None], axis=-1) <= (radius + tolerance)[:, None]
    chosen, todo = [], np.ones(len(surface), bool)
    while todo.mean() > 1 - coverage and len(chosen) < max_spheres:
        best = int((covers & todo).sum(1).argmax())
        chosen.append(best)
        todo &= ~covers[best]
    return box[chosen], radius[chosen] + tolerance


def posed(pose: torch.Tensor, local: torch.Tensor) -> torch.Tensor:
    """Points (P, 3) of a link frame in the world at poses (N, 4, 4): x R^T + t, (N, P, 3)."""
    return torch.matmul(local, pose[:, :3, :3].transpose(1, 2)) + pose[:, None, :3, 3]


@dataclass(frozen=True)
class LinkGeometry:
    """Per link, in the link frame: surface points and covering spheres; their spacing and pair indices."""

    links: list[str]
    points: list[torch.Tensor]      # per link (P_l, 3)
    spacing: float                  # covering radius of the surface points over all links (metres)
    sphere_centers: list[torch.Tensor]  # per link (K_l, 3)
    radii: list[torch.Tensor]           # per link (K_l,)
    link_pairs: list[tuple[int, int]]   # indices of non-adjacent links
    bound_centers: torch.Tensor         # (L, 3) a sphere around each link's surface points ...
    bound_radii: torch.Tensor           # (L,) ... to skip links and pairs that are surely far

    @classmethod
    def build(cls, arm: SerialArm, n_points: int, sphere_tolerance: float, seed: int = 0,
              oversample: int = 24) -> LinkGeometry:
        """About ``n_points`` surface points shared among links by area (at least 8 each), chosen by
        farthest-point sampling from ``oversample`` times as many random ones; spheres per shape."""
        rng = np.random.default_rng(seed)

        def surface(mesh: trimesh.Trimesh, count: int) -> np.ndarray:
            return np.asarray(trimesh.sample.sample_surface(mesh, count, seed=int(rng.integers(2**31)))[0])

        meshes = [trimesh.util.concatenate([s.mesh for s in arm.shapes[link]]) for link in arm.links]
        areas = np.array([m.area for m in meshes])
        counts = np.maximum(8, np.round(n_points * areas / areas.sum()).astype(int))
        points, centers, radii, spacing = [], [], [], 0.0
        for link, mesh, count in zip(arm.links, meshes, counts):
            chosen, cover = farthest_points(surface(mesh, count * oversample), count)
            spacing = max(spacing, cover)
            spheres = [shape_spheres(shape, rng, sphere_tolerance) for shape in arm.shapes[link]]
            points.append(torch.as_tensor(chosen, dtype=torch.float32))
            centers.append(torch.as_tensor(np.concatenate([c for c, _ in spheres]), dtype=torch.float32))
            radii.append(np.concatenate([r for _, r in spheres]))
        index = {link: i for i, link in enumerate(arm.links)}
        pairs = [(index[a], index[b]) for a, b in arm.self_pairs]
        bound = torch.stack([p.mean(0) for p in points])
        bound_radii = torch.stack([(p - c).norm(dim=1).max() for p, c in zip(points, bound)])
        return cls(arm.links, points, spacing, centers, [torch.as_tensor(r, dtype=torch.float32) for r in radii],
                   pairs, bound, bound_radii)

    def bounds(self, poses: dict[str, torch.Tensor]) -> torch.Tensor:
        """World centres of the links' bounding spheres, (N, L, 3)."""
        return torch.cat([posed(poses[k], self.bound_centers[i : i + 1]) for i, k in enumerate(self.links)], 1)

    def scene_distance(self, poses: dict[str, torch.Tensor], sdf: SdfGrid, exact_sdf, cap: float) -> torch.Tensor:
        """min over links and their surface points of sdf(p), (N,), capped at ``cap``. A link whose bounding
        sphere (centre c, radius R) has exact_sdf(c) - R >= cap is at least ``cap`` away and is skipped."""
        centers = self.bounds(poses)
        lower = exact_sdf(centers.reshape(-1, 3)).reshape(centers.shape[:2]) - self.bound_radii
        out = torch.full(lower.shape[:1], cap)
        for i, link in enumerate(self.links):
            near = torch.nonzero(lower[:, i] < cap).squeeze(1)
            if len(near):
                d = sdf(posed(poses[link][near], self.points[i])).amin(1)
                out[near] = torch.minimum(out[near], d)
        return out

    def self_distance(self, poses: dict[str, torch.Tensor], cap: float) -> torch.Tensor:
        """min over non-adjacent link pairs and their spheres of |c_i - c_j| - r_i - r_j, (N,), capped at
        ``cap``; pairs whose bounding spheres are ``cap`` apart are skipped."""
        bounds = self.bounds(poses)
        centers = [posed(poses[k], c) for k, c in zip(self.links, self.sphere_centers)]
        out = torch.full(bounds.shape[:1], cap)
        for a, b in self.link_pairs:
            gap = (bounds[:, a] - bounds[:, b]).norm(dim=1) - self.bound_radii[a] - self.bound_radii[b]
            near = torch.nonzero(gap < cap).squeeze(1)
            if len(near):
                d = torch.cdist(centers[a][near], centers[b][near]) - self.radii[a][:, None] - self.radii[b][None]
                out[near] = torch.minimum(out[near], d.amin((1, 2)))
        return out
