"""Temporal-difference (Bellman) targets for the travel time, after TD-NTFields (Ni, Pan & Qureshi, ICLR 2025).

Bellman's principle over finite steps: T(q, g) = min_{q'} [c(q, q') + T(q', g)], with the segment cost
c(q, q') = |q' - q| mean_j 1/S(q + t_j (q' - q)) at the midpoints t_j of equal pieces, S the scheduled
ground-truth speed. A step of length r has ceil(r / piece_length) pieces, so that no obstacle wider than a
piece is stepped over unseen (with too few pieces a step skips a thin wall, and the exact T is no fixed
point of the equation). The min runs over
candidate steps: of each length r in ``steps`` towards g and along ``directions`` unit vectors (evenly
spread: randomly rotated +-axes), and straight to g when g is within the longest step (T(g, g) = 0).
Unlike the Eikonal residual, which sees the speed only where pairs were sampled, the target charges a step
for every obstacle it crosses, so a field that cuts through a wall is pulled up to the cost of going round.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import torch
from torch import Tensor

Speed = Callable[[Tensor, Tensor], Tensor]   # (points (N, d), env (N,)) -> scheduled speed (N,)
# (candidates (N, K, d), other (N, d), env (N,)) -> T(candidate, other) (N, K), the current field's
CandidateTimes = Callable[[Tensor, Tensor, Tensor], Tensor]


def piece_midpoints(a, b, pieces: int):
    """a + t_j (b - a), t_j = (j + 1/2) / pieces: the midpoints of a segment's equal pieces, (N, pieces, d)
    for a, b (N, d), torch tensors or numpy arrays (the planner's step, ``pnmp.methods.bellman.lookahead_step``)."""
    t = (np.arange(pieces) + 0.5) / pieces
    if isinstance(a, Tensor):
        t = torch.as_tensor(t, dtype=a.dtype, device=a.device)
    return a[:, None] + t[None, :, None] * (b - a)[:, None]


def moved(q, moves, r: float):
    """q + r u for each unit move u, kept in the box [-0.5, 0.5]^d: (N, K, d) for q (N, d), moves (N, K, d),
    torch tensors or numpy arrays."""
    return (q[:, None] + r * moves).clip(-0.5, 0.5)


def segment_cost(a: Tensor, b: Tensor, env: Tensor, speed: Speed, pieces: int) -> Tensor:
    """c(a, b) = |b - a| mean_j 1/S(a + t_j (b - a)), t_j = (j + 1/2) / pieces; a, b (N, d), env (N,)."""
    pts = piece_midpoints(a, b, pieces)
    inv = 1 / speed(pts.reshape(-1, a.shape[1]), env.repeat_interleave(pieces)).reshape(len(a), pieces)
    return (b - a).norm(dim=1) * inv.mean(1)


def spread_directions(n: int, k: int, d: int, like: Tensor, gen: torch.Generator | None = None) -> Tensor:
    """(n, k, d) unit vectors: the +-axes of random orthonormal frames (QR of Gaussian matrices), k of them."""
    frames = -(-k // (2 * d))
    gauss = torch.randn(n * frames, d, d, generator=gen, dtype=like.dtype).to(like.device)
    rot, _ = torch.linalg.qr(gauss)
    axes = torch.cat([rot, -rot], 2).transpose(1, 2).reshape(n, frames * 2 * d, d)
    return axes[:, :k]


def unit(v: Tensor) -> Tensor:
    return v / v.norm(dim=1, keepdim=True).clamp_min(1e-12)


def candidate_steps(q: Tensor, other: Tensor, steps: list[float], directions: int,
                    gen: torch.Generator | None = None) -> list[Tensor]:
    """One (N, K, d) tensor per length in ``steps``: q moved by it straight towards ``other`` and along
    ``directions`` spread unit vectors, kept in the box [-0.5, 0.5]^d."""
    n, d = q.shape
    toward = unit(other - q)[:, None]
    out = []
    for r in steps:
        out.append(moved(q, torch.cat([toward, spread_directions(n, directions, d, q, gen)], 1), r))
    return out


def pieces_for(length: float, piece_length: float) -> int:
    return max(1, math.ceil(length / piece_length))


def best_step(travel_times: CandidateTimes, q: Tensor, other: Tensor, env: Tensor, speed: Speed,
              steps: list[float], directions: int, piece_length: float, gen: torch.Generator | None = None) -> tuple[Tensor, Tensor, Tensor, Tensor]:
    """The candidate q' that minimises c(q, q') + T(q', other): that minimum (N,), its c (N,), q' (N, d) and
    whether it is the straight join to ``other`` (N,), which wins when other is within the longest step and
    c(q, other) is below every candidate's total (T(other, other) = 0)."""
    n, d = q.shape
    totals, costs, points = [], [], []
    for r, cand in zip(steps, candidate_steps(q, other, steps, directions, gen)):
        k = cand.shape[1]
        q_rep, env_rep = q.repeat_interleave(k, 0), env.repeat_interleave(k)
        cost = segment_cost(q_rep, cand.reshape(-1, d), env_rep, speed, pieces_for(r, piece_length)).reshape(n, k)
        totals.append(cost + travel_times(cand, other, env))
        costs.append(cost)
        points.append(cand)
    total, cost, point = torch.cat(totals, 1), torch.cat(costs, 1), torch.cat(points, 1)
    best, arg = total.min(1)
    rows = torch.arange(n, device=q.device)
    cost, point = cost[rows, arg], point[rows, arg]
    joined = torch.zeros(n, dtype=torch.bool, device=q.device)
    near = (other - q).norm(dim=1) <= max(steps)
    if near.any():
        direct = torch.full_like(best, math.inf)
        direct[near] = segment_cost(q[near], other[near], env[near], speed, pieces_for(max(steps), piece_length))
        joined = direct < best
        best, cost, point = torch.where(joined, direct, best), torch.where(joined, direct, cost), \
            torch.where(joined[:, None], other, point)
    return best, cost, point, joined


@torch.no_grad()
def bellman_target(travel_times: CandidateTimes, q: Tensor, other: Tensor, env: Tensor, speed: Speed,
                   steps: list[float], directions: int, piece_length: float, horizon: int = 1) -> Tensor:
    """The ``horizon``-step target, shape (N,): from q, ``horizon`` - 1 greedy steps q_j -> q_{j+1} =
    argmin_q' c(q_j, q') + T(q', other), then the one-step minimum, summed with the costs of the steps:
    sum_{j < h-1} c(q_j, q_{j+1}) + min_q' [c(q_{h-1}, q') + T(q', other)], and the cost so far where a step
    joins ``other``. h = 1 is Bellman's one-step equation; a longer horizon (an h-step return) charges a
    wall from up to h steps away, so a field that underestimates T behind walls is pulled up from further
    away per fit. ``travel_times`` is the current field's T (no gradient flows into the target)."""
    result = torch.zeros(len(q), dtype=q.dtype, device=q.device)
    spent = torch.zeros_like(result)
    active = torch.arange(len(q), device=q.device)
    for j in range(horizon):
        best, cost, point, joined = best_step(travel_times, q, other[active], env[active], speed, steps,
                                              directions, piece_length)
        finish = joined | (j == horizon - 1)
        result[active[finish]] = spent[active[finish]] + best[finish]
        spent[active] += cost
        q, active = point[~finish], active[~finish]
    return result
