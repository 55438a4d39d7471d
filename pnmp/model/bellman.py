"""Temporal-difference (Bellman) targets for the travel time, after TD-NTFields (Ni, Pan & Qureshi, ICLR 2025).

Bellman's principle over finite steps: T(q, g) = min_{q'} [c(q, q') + T(q', g)], with the segment cost
c(q, q') = |q' - q| mean_j 1/S(q + t_j (q' - q)) at the midpoints t_j of equal pieces, S the scheduled
ground-truth speed. A step of length r has ceil(r / piece_length) pieces, so that no obstacle wider than a
piece is stepped over unseen (a 0.3 step in 4 pieces can skip a 0.04 wall, and FMM's own T is then no
fixed point of the equation: 6.6% of maze4's points get targets below 0.9 T_FMM). The min runs over candidate steps: of each length r in ``steps`` along
``directions`` unit vectors (evenly spread: randomly rotated +-axes), along -grad_q T of the current field
(when given, at the first length), and straight to g when g is within the longest step (T(g, g) = 0).
Unlike the Eikonal residual, which sees the speed only where pairs were sampled, the target charges a step
for every obstacle it crosses, so a field that cuts through a wall is pulled up to the cost of going round.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import torch
from torch import Tensor

Speed = Callable[[Tensor, Tensor], Tensor]   # (points (N, d), env (N,)) -> scheduled speed (N,)


def segment_cost(a: Tensor, b: Tensor, env: Tensor, speed: Speed, pieces: int) -> Tensor:
    """c(a, b) = |b - a| mean_j 1/S(a + t_j (b - a)), t_j = (j + 1/2) / pieces; a, b (N, d), env (N,)."""
    t = (torch.arange(pieces, device=a.device, dtype=a.dtype) + 0.5) / pieces
    pts = a[:, None] + t[None, :, None] * (b - a)[:, None]
    inv = 1 / speed(pts.reshape(-1, a.shape[1]), env.repeat_interleave(pieces)).reshape(len(a), pieces)
    return (b - a).norm(dim=1) * inv.mean(1)


def spread_directions(n: int, k: int, d: int, like: Tensor, gen: torch.Generator | None = None) -> Tensor:
    """(n, k, d) unit vectors: the +-axes of random orthonormal frames (QR of Gaussian matrices), k of them."""
    frames = -(-k // (2 * d))
    gauss = torch.randn(n * frames, d, d, generator=gen, dtype=like.dtype).to(like.device)
    rot, _ = torch.linalg.qr(gauss)
    axes = torch.cat([rot, -rot], 2).transpose(1, 2).reshape(n, frames * 2 * d, d)
    return axes[:, :k]


def candidate_steps(q: Tensor, grad_q: Tensor | None, steps: list[float], directions: int) -> list[Tensor]:
    """One (N, K, d) tensor per length in ``steps``: q moved by it along ``directions`` spread unit vectors
    (and, for the first length, along -grad_q when given), kept in the box [-0.5, 0.5]^d."""
    n, d = q.shape
    out = []
    for i, r in enumerate(steps):
        moves = r * spread_directions(n, directions, d, q)
        if i == 0 and grad_q is not None:
            down = -grad_q / grad_q.norm(dim=1, keepdim=True).clamp_min(1e-12)
            moves = torch.cat([moves, r * down[:, None]], 1)
        out.append((q[:, None] + moves).clamp(-0.5, 0.5))
    return out


def pieces_for(length: float, piece_length: float) -> int:
    return max(1, math.ceil(length / piece_length))


@torch.no_grad()
def bellman_target(travel_time: Callable[[Tensor, Tensor, Tensor], Tensor], q: Tensor, other: Tensor,
                   env: Tensor, grad_q: Tensor | None, speed: Speed, steps: list[float], directions: int,
                   piece_length: float) -> Tensor:
    """min over candidate steps q' of c(q, q') + T(q', other), shape (N,); ``travel_time(a, b, env)`` is
    the current field's T (no gradient flows into the target)."""
    n, d = q.shape
    best = torch.full((n,), math.inf, dtype=q.dtype, device=q.device)
    for r, cand in zip(steps, candidate_steps(q, grad_q, steps, directions)):
        k = cand.shape[1]
        flat = cand.reshape(-1, d)
        q_rep, other_rep, env_rep = (x.repeat_interleave(k, 0) for x in (q, other, env))
        step_cost = segment_cost(q_rep, flat, env_rep, speed, pieces_for(r, piece_length))
        total = step_cost + travel_time(flat, other_rep, env_rep)
        best = torch.minimum(best, total.reshape(n, k).min(1).values)
    near = (other - q).norm(dim=1) <= max(steps)
    if near.any():
        direct = segment_cost(q[near], other[near], env[near], speed, pieces_for(max(steps), piece_length))
        best[near] = torch.minimum(best[near], direct)
    return best
