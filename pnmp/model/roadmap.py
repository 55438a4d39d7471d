"""Travel times over a sampled roadmap of free configurations: value iteration on a graph, solved exactly.

Per environment, ``nodes`` configurations with S > rho (outside obstacles, rho = d_min / d_max) are drawn
uniformly and each is joined to its ``neighbours`` nearest; an edge costs the segment cost
c(a, b) = |b - a| mean_j 1/S(a + t_j (b - a)) of ``pnmp.model.bellman_targets`` (pieces of at most
``piece_length``), so an edge through a wall costs what crossing it costs. Dijkstra gives the graph's
travel time D(n_i, n_j) between all nodes: the fixed point of Bellman's equation on the graph, with no
expert planner. Between any two configurations,

    R(q, g) = min_{i in N(q), j in N(g)} c(q, n_i) + D(n_i, n_j) + c(n_j, g)

over the ``connect`` nearest nodes of each end, or c(q, g) where the straight segment costs less, is the
cost of a real path, so R >= T (an upper bound), and
close to T where the graph is dense. How close is measured on the graph itself: its detour factor
D(n_i, n_j) / |n_j - n_i| over node pairs whose straight segment is free (S = 1 along it, so T is the
length) and at least four edges long; :attr:`Roadmap.stretch` is its 95th percentile (the larger the
dimension and the sparser the graph, the larger it is). :meth:`Roadmap.bracket` keeps a Bellman target
within [R / (1 + slack), R], the slack by default that stretch - 1: a young field underestimates far pairs
by whole detours, and the bracket lifts their targets to the graph's value at once instead of one horizon
per fit.
"""

from __future__ import annotations

import numpy as np
import torch
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra
from scipy.spatial import cKDTree
from torch import Tensor

from pnmp.model.bellman_targets import Speed, pieces_for, segment_cost


def _costs(a: Tensor, b: Tensor, env: Tensor, speed: Speed, piece_length: float) -> Tensor:
    """c(a, b) for rows a, b (N, d), every row cut into the pieces its longest one needs."""
    if len(a) == 0:
        return a.new_zeros(0)
    longest = float((b - a).norm(dim=1).max())
    return segment_cost(a, b, env, speed, pieces_for(longest, piece_length))


class Roadmap:
    """The graph of one scene's environments, its all-pairs travel times and its measured :attr:`stretch`,
    for :meth:`upper_times` R(q, g)."""

    STRETCH_PAIRS = 256   # free node pairs per environment that measure the stretch

    def __init__(self, speed: Speed, n_envs: int, dim: int, rho: float, nodes: int, neighbours: int,
                 connect: int, piece_length: float, seed: int = 0):
        self.speed, self.connect, self.piece_length = speed, connect, piece_length
        self.points: list[np.ndarray] = []
        self.trees: list[cKDTree] = []
        self.times: list[Tensor] = []
        rng = np.random.default_rng(seed)
        factors = []
        for e in range(n_envs):
            pts = self._free(rng, e, dim, rho, nodes)
            tree = cKDTree(pts)
            _, idx = tree.query(pts, min(neighbours + 1, len(pts)))
            rows, cols = np.repeat(np.arange(len(pts)), idx.shape[1] - 1), idx[:, 1:].ravel()
            a, b = torch.from_numpy(pts[rows]), torch.from_numpy(pts[cols])
            cost = _costs(a, b, torch.full((len(rows),), e), speed, piece_length).double().numpy()
            graph = csr_matrix((np.maximum(cost, 1e-12), (rows, cols)), shape=(len(pts), len(pts)))
            self.points.append(pts)
            self.trees.append(tree)
            self.times.append(torch.from_numpy(dijkstra(graph, directed=False)).float())
            factors.append(self._detour_factors(rng, e, float(np.median((b - a).norm(dim=1)))))
        factors = np.concatenate(factors)
        self.stretch = float(np.quantile(factors, 0.95)) if len(factors) else float("inf")

    def _detour_factors(self, rng: np.random.Generator, env: int, edge: float) -> np.ndarray:
        """D(n_i, n_j) / |n_j - n_i| for up to STRETCH_PAIRS random node pairs at least 4 edges apart whose
        straight segment costs its length (S = 1 along it)."""
        pts, times = self.points[env], self.times[env]
        i, j = rng.integers(len(pts), size=(2, 16 * self.STRETCH_PAIRS))
        length = np.linalg.norm(pts[j] - pts[i], axis=1)
        far = length >= 4 * edge
        i, j, length = i[far], j[far], length[far]
        cost = _costs(torch.from_numpy(pts[i]), torch.from_numpy(pts[j]), torch.full((len(i),), env), self.speed,
                      self.piece_length).double().numpy()
        free = cost <= length * (1 + 1e-4)
        return (times[i[free], j[free]].double().numpy() / length[free])[: self.STRETCH_PAIRS]

    def _free(self, rng: np.random.Generator, env: int, dim: int, rho: float, nodes: int) -> np.ndarray:
        """``nodes`` uniform configurations in [-0.5, 0.5]^dim with S > rho, drawn in rounds."""
        kept: list[np.ndarray] = []
        count, tries = 0, 0
        while count < nodes:
            pts = (rng.random((2 * nodes, dim)) - 0.5).astype(np.float32)
            s = self.speed(torch.from_numpy(pts), torch.full((len(pts),), env)).numpy()
            free = pts[s > rho * (1 + 1e-3)]
            kept.append(free)
            count += len(free)
            tries += 1
            if tries > 50 and count == 0:
                raise ValueError(f"no free configuration in environment {env} after {tries * 2 * nodes} draws")
        return np.concatenate(kept)[:nodes]

    def upper_times(self, q: Tensor, g: Tensor, env: Tensor) -> Tensor:
        """R(q, g) of the module docstring for rows q, g (N, d) in environments ``env`` (N,); inf where the
        graph does not join the two ends."""
        out = torch.full((len(q),), float("inf"), device=q.device, dtype=q.dtype)
        for e in env.unique().tolist():
            sel = (env == e).nonzero().squeeze(1)
            tree = self.trees[e]
            nodes = torch.from_numpy(self.points[e]).to(device=q.device, dtype=q.dtype)   # once per call
            k = min(self.connect, len(nodes))
            ends = []
            for x in (q[sel], g[sel]):
                _, idx = tree.query(x.detach().cpu().float().numpy(), k)
                idx = torch.from_numpy(idx.reshape(len(x), k)).to(q.device)
                near = nodes[idx.ravel()]
                cost = _costs(x.repeat_interleave(k, 0), near, env[sel].repeat_interleave(k), self.speed,
                              self.piece_length).reshape(len(x), k)
                ends.append((idx, cost))
            (iq, cq), (ig, cg) = ends
            times = self.times[e] = self.times[e].to(q.device)
            through = times[iq[:, :, None], ig[:, None, :]].to(q.dtype)             # (n, k, k)
            out[sel] = (cq[:, :, None] + through + cg[:, None, :]).flatten(1).min(1).values
        return torch.minimum(out, _costs(q, g, env, self.speed, self.piece_length))

    def bracket(self, target: Tensor, q: Tensor, g: Tensor, env: Tensor, slack: float | None = None) -> Tensor:
        """``target`` kept within [R / (1 + slack), R] where the graph joins q and g, unchanged elsewhere;
        slack None: the graph's measured stretch - 1."""
        slack = self.stretch - 1 if slack is None else slack
        upper = self.upper_times(q, g, env)
        joined = torch.isfinite(upper)
        kept = torch.minimum(torch.maximum(target, upper / (1 + slack)), upper)
        return torch.where(joined, kept, target)
