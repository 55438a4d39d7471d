"""Balls that contain an arm's links, and the arm's fast clearance from them.

Fit (per collision shape, in the link frame): a mesh is subdivided until no edge is longer than ``edge``;
its k centres c_k are k-means centres of points sampled inside it; each triangle goes to the centre whose
farthest vertex of the triangle is nearest, and r_k is the distance to the farthest vertex of its
triangles. A ball is convex, so it contains every triangle whose three vertices it contains: the balls
cover the whole surface. Sphere primitives of the URDF are their own balls.

Robot-scene: d~(q) = min_k (sdf~(c_k(q)) - r_k) <= d(q), the exact distance, for any lower bound sdf~ of
the scene's signed distance (``pnmp.geometry.sdf_grid``; sdf is 1-Lipschitz, and an obstacle reaches the
link's surface before its inside). The balls reach at most e_k = r_k - rho_k beyond the link (rho_k the
distance from c_k to the surface: the link contains the ball of radius rho_k), so
d(q) <= d~(q) + max_k e_k (``excess``, per link) + the grid's error.

Self: d_self(q) = min over balls i, j of non-adjacent links of |c_i - c_j| - s_i - s_j, with a second,
smaller fit (``self_count`` centres per shape) and radii s_k = rho_k + ``self_tolerance``: the covering
balls of neighbouring UR5e links overlap in every configuration. No bound holds;
benchmarks/arm_labelling.py measures the agreement with fcl. All ball pairs are evaluated, as one dense
pass (faster here than skipping link pairs whose enclosing balls are far apart).

Proofs of freedom (``pnmp.scenes.arm_environment``'s ``is_free``), per link and per pair of non-adjacent links: the
link's covering balls all clear of the scene (min_k sdf~(c_k) - r_k > 0) prove the link clear of it, and
the two links' covering balls all apart (|c_i - c_j| - r_i - r_j > 0) prove that they do not touch: the
balls contain the links' surfaces.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import torch
import trimesh
from scipy.cluster.vq import kmeans2

from pnmp.geometry.surface import parity_inside
from pnmp.solids import Solid


@dataclass(frozen=True)
class Balls:
    centers: np.ndarray   # (K, 3) link frame, metres
    radii: np.ndarray     # (K,) covering radii r_k
    inner: np.ndarray     # (K,) rho_k, the distance from c_k to the surface (0 when c_k is outside)


def interior_centers(mesh: trimesh.Trimesh, count: int, rng: np.random.Generator,
                     samples: int = 3000) -> tuple[np.ndarray, np.ndarray]:
    """At most ``count`` k-means centres of points sampled inside the closed ``mesh``, and rho, each
    centre's distance to the surface (0 for a centre outside), inside by :func:`parity_inside` (the same
    balls in every process)."""
    triangles = np.asarray(mesh.triangles)
    inside = rng.uniform(*mesh.bounds, size=(samples, 3))
    inside = inside[parity_inside(triangles, inside)]
    if len(inside) <= count:
        inside = np.vstack([inside, mesh.vertices.mean(0, keepdims=True)])
    centers = kmeans2(inside, min(count, len(inside)), seed=int(rng.integers(2**31)), minit="++")[0]
    distance = trimesh.proximity.closest_point(mesh, centers)[1]
    return centers, np.where(parity_inside(triangles, centers), distance, 0.0)


def fit_balls(mesh: trimesh.Trimesh, count: int, rng: np.random.Generator, edge: float = 0.015) -> Balls:
    """At most ``count`` balls covering the closed ``mesh`` (module docstring)."""
    centers, inner = interior_centers(mesh, count, rng)
    vertices, faces = trimesh.remesh.subdivide_to_size(mesh.vertices, mesh.faces, edge)
    reach = np.linalg.norm(vertices[:, None] - centers[None], axis=-1)[faces].max(1)   # (F, K)
    owner = reach.argmin(1)
    radii = np.zeros(len(centers))
    np.maximum.at(radii, owner, reach[np.arange(len(faces)), owner])
    used = np.bincount(owner, minlength=len(centers)) > 0
    return Balls(centers[used], radii[used], inner[used])


def shape_balls(shape: Solid, count: int, rng: np.random.Generator, cover: bool = True) -> Balls:
    """A sphere primitive is its own ball; other shapes get ``count`` covering balls (``cover``) or, for
    self-collision, ``count`` centres whose radii are only filled in as rho."""
    if shape.kind == "sphere":
        return Balls(shape.pose[None, :3, 3], np.array(shape.params), np.array(shape.params))
    if cover:
        return fit_balls(shape.mesh, count, rng)
    centers, inner = interior_centers(shape.mesh, count, rng)
    return Balls(centers, inner, inner)


@dataclass(frozen=True)
class ArmBalls:
    """Every collision link's balls in its frame, stacked link after link."""

    links: list[str]
    counts: list[int]               # covering balls per link
    centers: torch.Tensor           # (S, 3) link frame
    radii: torch.Tensor             # (S,) covering radii r_k
    excess: list[float]             # per link, max_k (r_k - rho_k)
    self_counts: list[int]          # self-collision balls per link
    self_centers: torch.Tensor      # (T, 3) link frame
    self_radii: torch.Tensor        # (T,) s_k = rho_k + self_tolerance
    pair_a: torch.Tensor            # (P,) indices of self balls i ...
    pair_b: torch.Tensor            # (P,) ... and j on non-adjacent links
    cover_a: torch.Tensor           # (R,) indices of covering balls i ...
    cover_b: torch.Tensor           # (R,) ... and j on non-adjacent links
    cover_pair: torch.Tensor        # (R,) the pair of links (index into ``self_pairs``) each of those joins
    owner: torch.Tensor             # (S,) the link (index into ``links``) of each covering ball
    pair_count: int                 # len(self_pairs)

    @classmethod
    def build(cls, links: list[str], shapes: dict[str, list[Solid]], self_pairs: list[tuple[str, str]],
              count: int, self_count: int, self_tolerance: float, seed: int = 0) -> ArmBalls:
        rng = np.random.default_rng(seed)

        def fit(k: int, cover: bool) -> list[list[Balls]]:
            return [[shape_balls(s, k, rng, cover) for s in shapes[link]] for link in links]

        def stack(fits: list[list[Balls]], field: str) -> list[np.ndarray]:
            return [np.concatenate([getattr(b, field) for b in f]) for f in fits]

        cover, small = fit(count, True), fit(self_count, False)
        radii, inner = stack(cover, "radii"), stack(cover, "inner")
        self_c = stack(small, "centers")
        self_r = [i + self_tolerance for i in stack(small, "inner")]
        index = {link: i for i, link in enumerate(links)}
        apart = {frozenset((index[a], index[b])): k for k, (a, b) in enumerate(self_pairs)}

        def pairs(counts: list[int]) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
            """Index pairs (i < j) of the stacked balls whose links are not adjacent, and each one's pair of
            links (its index in ``self_pairs``), grouped by that pair."""
            owner = np.repeat(np.arange(len(links)), counts)
            ijk = sorted(((i, j, apart[frozenset((owner[i], owner[j]))]) for i in range(len(owner))
                          for j in range(i + 1, len(owner)) if frozenset((owner[i], owner[j])) in apart),
                         key=lambda p: p[2])
            return tuple(torch.tensor([p[k] for p in ijk], dtype=torch.long) for k in (0, 1, 2))

        def f32(parts: list[np.ndarray]) -> torch.Tensor:
            return torch.as_tensor(np.concatenate(parts) if isinstance(parts, list) else parts, dtype=torch.float32)

        counts, self_counts = [len(r) for r in radii], [len(r) for r in self_r]
        return cls(links, counts, f32(stack(cover, "centers")), f32(radii),
                   [float((r - i).max()) for r, i in zip(radii, inner)], self_counts, f32(self_c),
                   f32(self_r), *pairs(self_counts)[:2], *pairs(counts),
                   torch.as_tensor(np.repeat(np.arange(len(links)), counts), dtype=torch.long), len(self_pairs))

    @staticmethod
    def _slices(counts: list[int]) -> list[slice]:
        ends = np.cumsum(counts)
        return [slice(int(e - c), int(e)) for c, e in zip(counts, ends)]

    @cached_property
    def arrays(self) -> BallArrays:
        """The balls as numpy float32 arrays (:meth:`world`, :meth:`ball_gaps` and :meth:`self_distance` of numpy
        poses)."""
        starts = lambda groups, count: np.searchsorted(groups, np.arange(count))  # noqa: E731
        return BallArrays(self.centers.numpy(), self.radii.numpy(), self.cover_a.numpy(),
                          self.cover_b.numpy(), starts(self.owner.numpy(), len(self.links)),
                          starts(self.cover_pair.numpy(), self.pair_count), self.self_centers.numpy(),
                          self.self_radii.numpy(), self.pair_a.numpy(), self.pair_b.numpy())

    def world(self, rotations: list, translations: list, which: str = "cover"):
        """Centres in the world, (K, 3, N): R_l c + t_l with the link poses of :meth:`ChainKinematics.poses`
        ((3, 3, N) transposed rotations, (3, N) translations), of the covering balls, the self-collision
        balls (``which``: "cover" | "self"); numpy float32 for numpy poses."""
        numeric = isinstance(rotations[0], np.ndarray)
        local, counts = {"cover": (self.arrays.centers if numeric else self.centers, self.counts),
                         "self": (self.arrays.self_centers if numeric else self.self_centers, self.self_counts)}[which]
        n = rotations[0].shape[-1]
        out = (np.empty((len(local), 3, n), np.float32) if numeric
               else torch.empty(len(local), 3, n, dtype=rotations[0].dtype))
        for part, r, t in zip(self._slices(counts), rotations, translations):
            c = local[part] if numeric else local[part].to(r.dtype)
            out[part] = (c @ r.reshape(3, -1)).reshape(len(c), 3, n) + t
        return out

    def scene_distance(self, centers: torch.Tensor, sdf) -> torch.Tensor:
        """min_k (sdf(c_k) - r_k), (N,), with ``sdf`` a lower bound of the scene's distance at points
        (S, 3, N) -> (S, N); numpy for numpy centres."""
        if isinstance(centers, np.ndarray):
            return (sdf(centers) - self.arrays.radii[:, None]).min(0)
        return (sdf(centers) - self.radii[:, None].to(centers.dtype)).amin(0)

    def self_distance(self, centers, cap: float):
        """min over the self-collision ball pairs of non-adjacent links of |c_i - c_j| - s_i - s_j at world
        ``centers`` (T, 3, N) of the self balls, (N,), capped at ``cap``; numpy for numpy centres."""
        if isinstance(centers, np.ndarray):
            b = self.arrays
            return np.minimum(self._gaps(centers, b.pair_a, b.pair_b, b.self_radii).min(0), cap)
        return self._gaps(centers, self.pair_a, self.pair_b, self.self_radii).amin(0).clamp_max(cap)

    @staticmethod
    def _gaps(centers, a, b, radii):
        """|c_a - c_b| - r_a - r_b for the ball pairs (a, b), (P, N); one coordinate at a time, so the
        temporaries are (P, N); numpy for numpy centres."""
        if isinstance(centers, np.ndarray):
            square = np.zeros((len(a), centers.shape[-1]), centers.dtype)
            for axis in range(3):
                c = centers[:, axis]
                step = np.subtract(c[a], c[b])
                square += np.square(step, out=step)
            return np.sqrt(square, out=square) - (radii[a] + radii[b])[:, None]
        square = None
        for axis in range(3):
            c = centers[:, axis]
            step = (c.index_select(0, a) - c.index_select(0, b)).square_()
            square = step if square is None else square.add_(step)
        return square.sqrt_() - (radii[a] + radii[b]).to(centers.dtype)[:, None]

    def ball_gaps(self, centers, sdf):
        """At world ``centers`` (S, 3, N) of the covering balls: each ball's sdf(c_k) - r_k (S, N), and each
        covering ball pair of non-adjacent links' |c_i - c_j| - r_i - r_j (R, N), in ``cover_a``'s order;
        numpy for numpy centres."""
        if isinstance(centers, np.ndarray):
            b = self.arrays
            return sdf(centers) - b.radii[:, None], self._gaps(centers, b.cover_a, b.cover_b, b.radii)
        return (sdf(centers) - self.radii[:, None].to(centers.dtype),
                self._gaps(centers, self.cover_a, self.cover_b, self.radii))

    def link_gaps(self, balls, pairs):
        """:meth:`ball_gaps`' per ball and per ball pair, reduced to per link (L, N) and per pair of links
        (len(self_pairs), N) by the minimum. A gap > 0 proves the link clear of the scene, or the pair apart."""
        if isinstance(balls, np.ndarray):
            return self.arrays.per_link(balls), self.arrays.per_pair(pairs)
        n = balls.shape[-1]
        scene = torch.full((len(self.links), n), torch.inf, dtype=balls.dtype)
        scene.scatter_reduce_(0, self.owner[:, None].expand(-1, n), balls, "amin")
        own = torch.full((self.pair_count, n), torch.inf, dtype=balls.dtype)
        own.scatter_reduce_(0, self.cover_pair[:, None].expand(-1, n), pairs, "amin")
        return scene, own


@dataclass(frozen=True)
class BallArrays:
    """:class:`ArmBalls`' covering and self-collision balls as numpy float32 arrays, and where each link's
    balls and each pair of links' ball pairs start (both are stacked group after group; every link has
    balls, a pair of links without ball pairs reads +inf)."""

    centers: np.ndarray       # (S, 3)
    radii: np.ndarray         # (S,)
    cover_a: np.ndarray       # (R,)
    cover_b: np.ndarray       # (R,)
    link_start: np.ndarray    # (L,)
    pair_start: np.ndarray    # (len(self_pairs),)
    self_centers: np.ndarray  # (T, 3), the self-collision balls
    self_radii: np.ndarray    # (T,)
    pair_a: np.ndarray        # (P,)
    pair_b: np.ndarray        # (P,)

    def per_link(self, values: np.ndarray) -> np.ndarray:
        """min over each link's balls of values (S, N) -> (L, N)."""
        return _group_min(values, self.link_start)

    def per_pair(self, values: np.ndarray) -> np.ndarray:
        """min over each pair of links' ball pairs of values (R, N) -> (len(self_pairs), N)."""
        return _group_min(values, self.pair_start)


def _group_min(values: np.ndarray, starts: np.ndarray) -> np.ndarray:
    """min over the rows of each group of values (K, N), group g being rows starts[g] to starts[g + 1] (the
    last to the end); +inf for an empty group. One contiguous block at a time: ``np.minimum.reduceat`` along
    the first axis is many times slower at thousands of columns."""
    ends = np.append(starts[1:], len(values))
    out = np.full((len(starts), values.shape[1]), np.inf, values.dtype)
    for g, (lo, hi) in enumerate(zip(starts.tolist(), ends.tolist())):
        if hi > lo:
            values[lo:hi].min(0, out=out[g])
    return out
