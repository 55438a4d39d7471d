"""The lookahead planner's step on numpy arrays: ``best_step``'s rule (``pnmp.model.bellman``) for one step
length beta, without a tensor operation per piece of it.

q <- argmin_q' c(q, q') + T(q', other) over the step of length beta towards the other end and along K
spread directions, and the other end itself (T(other, other) = 0) when it is within beta and c(q, other)
is below every candidate's total; c(q, q') = |q' - q| mean_j 1/S at the midpoints of ``pieces`` equal
pieces. The directions, the candidates and the pieces come from the training's own helpers (the same
generator stream as ``best_step``). With the segment test, only the candidates along free segments are
costed: tau from ``TimeGradients.tau_rows`` (compiled for a few on the CPU) and S from the scene on numpy
arrays, every piece of every such candidate in one call.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import torch

from pnmp.model.bellman import moved, piece_midpoints, spread_directions
from pnmp.planning.time_gradients import TimeGradients

SpeedArrays = Callable[[np.ndarray, np.ndarray], np.ndarray]   # (points (N, d), env (N,)) -> S (N,)
SegmentTest = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]   # (a, b, env) -> (N,) bool


def lookahead_step(passes: TimeGradients, q: np.ndarray, other: np.ndarray, env: np.ndarray,
                   speed: SpeedArrays, beta: float, directions: int, pieces: int,
                   gen: torch.Generator, segment_free: SegmentTest | None = None) -> np.ndarray:
    """The chosen q' (N, d) for rows q (N, d) going to ``other`` (N, d) in environments ``env`` (N,). With
    ``segment_free`` (``free_steps``) only candidates along free segments are taken; a row with none stays
    where it is."""
    n, d = q.shape
    diff = other - q
    dist = np.sqrt((diff * diff).sum(1))
    toward = diff / np.maximum(dist, 1e-12)[:, None]
    spread = spread_directions(n, directions, d, torch.from_numpy(q[:0]), gen).numpy()
    cand = moved(q, np.concatenate([toward[:, None], spread], 1), beta)        # (N, K + 1, d)
    ends = np.concatenate([cand, other[:, None]], 1)                           # and the join, last
    k = ends.shape[1]
    taken = np.ones((n, k), bool)   # the ends whose total is computed: the join within beta, free ones
    taken[dist > beta, -1] = False
    row, col = np.nonzero(taken)
    if segment_free is not None and len(row):
        taken[row, col] = segment_free(q[row], ends[row, col], env[row])
        row, col = np.nonzero(taken)
    total = np.full((n, k), np.inf)
    if len(row):
        a, b = q[row], ends[row, col]
        pts = piece_midpoints(a, b, pieces)
        slow = 1 / speed(pts.reshape(-1, d), np.repeat(env[row], pieces)).reshape(len(row), pieces)
        cost = np.sqrt(((b - a) ** 2).sum(1)) * slow.mean(1)                      # c(q, q')
        step = col < k - 1   # a candidate, not the join: plus T(q', other)
        rest = other[row[step]] - b[step]
        cost[step] += np.sqrt((rest * rest).sum(1)) / passes.tau_rows(b[step], row[step], other, env)
        total[row, col] = cost
    best = total.argmin(1)   # the first minimum: the join only when strictly cheaper
    chosen = ends[np.arange(n), best]
    stuck = ~np.isfinite(total[np.arange(n), best])
    chosen[stuck] = q[stuck]
    return chosen
