"""The lookahead step rule of ``bellman``'s planner, on numpy arrays: ``best_step``'s rule (``pnmp.model.bellman_targets``) for one step
length beta, without a tensor operation per piece of it.

q <- argmin_q' c(q, q') + T(q', other) over the step of length beta towards the other end and along K
spread directions, and the other end itself (T(other, other) = 0) when it is within beta and c(q, other)
is below every candidate's total; c(q, q') = |q' - q| mean_j 1/S at the midpoints of ``pieces`` equal
pieces. The candidates, the pieces and the totals are compiled loops over best_step's formulas
(``moved``, ``piece_midpoints``, ``segment_cost``); the spread directions are best_step's, drawn for many
rows at once (``SpreadDirections``): tau from ``TimeGradients.tau_rows`` (compiled on the CPU) and S from
the scene on numpy arrays, every piece of every candidate in one call. With the segment test, the
candidates are tested in the order of their totals until one is free.
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np
import torch
from numba import njit
from pydantic import Field

from pnmp.model.bellman_targets import pieces_for, spread_directions
from pnmp.planner_steps import Passes, Planning, SegmentTest, SpeedArrays, StepConfig, StepRule, register


class SpreadDirections:
    """K spread unit vectors per row (``spread_directions``, from a torch generator seeded with ``seed``, made
    at the first draw), handed out in order from draws of at least 16, 32, ... rows, doubling up to ``pool``:
    one draw for many planner steps, and a query that needs a few rows draws few."""

    def __init__(self, k: int, d: int, seed: int, pool: int = 1024):
        self.k, self.d, self.seed, self.pool = k, d, seed, pool
        self.gen: torch.Generator | None = None
        self.drawn, self.used, self.size = np.empty((0, k, d), np.float32), 0, 8

    def take(self, n: int) -> np.ndarray:
        """The next n rows' directions, (n, K, d)."""
        if self.used + n > len(self.drawn):
            self.gen = self.gen or torch.Generator().manual_seed(self.seed)
            self.size = min(2 * self.size, self.pool)
            self.drawn = spread_directions(max(n, self.size), self.k, self.d, torch.empty(0), self.gen).numpy()
            self.used = 0
        self.used += n
        return self.drawn[self.used - n : self.used]


@njit(cache=True, fastmath=True, error_model="numpy")
def _ends(q, other, spread, beta):
    """The candidate ends (N, K + 2, d): q moved by beta towards ``other``, then along each of the K spread
    directions (N, K, d), each kept in the box [-0.5, 0.5]^d (``moved``), then ``other`` itself; and whether
    ``other`` is within beta (N,)."""
    n, d = q.shape
    k = spread.shape[1]
    ends = np.empty((n, k + 2, d), q.dtype)
    near = np.empty(n, np.bool_)
    for r in range(n):
        dist = 0.0
        for j in range(d):
            dist += (other[r, j] - q[r, j]) ** 2
        dist = np.sqrt(dist)
        near[r] = dist <= beta
        for j in range(d):
            u = (other[r, j] - q[r, j]) / max(dist, 1e-12)
            ends[r, 0, j] = min(max(q[r, j] + beta * u, -0.5), 0.5)
            for c in range(k):
                ends[r, c + 1, j] = min(max(q[r, j] + beta * spread[r, c, j], -0.5), 0.5)
            ends[r, k + 1, j] = other[r, j]
    return ends, near


@njit(cache=True, fastmath=True, error_model="numpy")
def _midpoints(q, ends, row, col, pieces):
    """The midpoints a + (p + 1/2) / pieces (b - a) of each costed segment a = q[row], b = ends[row, col],
    (M pieces, d), segment by segment (``piece_midpoints``)."""
    d = q.shape[1]
    pts = np.empty((len(row) * pieces, d), q.dtype)
    for m in range(len(row)):
        for p in range(pieces):
            t = (p + 0.5) / pieces
            for j in range(d):
                a = q[row[m], j]
                pts[m * pieces + p, j] = a + t * (ends[row[m], col[m], j] - a)
    return pts


@njit(cache=True, fastmath=True, error_model="numpy")
def _totals(q, ends, other, row, col, at_pieces, tau):
    """The total c(q, q') + T(q', other) of each costed end ends[row, col] (M,), with c = |q' - q| mean_p 1/S
    over the segment's pieces (S: ``at_pieces`` (M, pieces)) and T = |other - q'| / tau (tau (M,); the join,
    the last column, has T(other, other) = 0)."""
    k, d = ends.shape[1], ends.shape[2]
    out = np.empty(len(row))
    for m in range(len(row)):
        r, c = row[m], col[m]
        length, rest = 0.0, 0.0
        for j in range(d):
            length += (ends[r, c, j] - q[r, j]) ** 2
            rest += (other[r, j] - ends[r, c, j]) ** 2
        slow = 0.0
        for p in range(at_pieces.shape[1]):
            slow += 1.0 / at_pieces[m, p]
        out[m] = np.sqrt(length) * slow / at_pieces.shape[1]
        if c < k - 1:
            out[m] += np.sqrt(rest) / tau[m]
    return out


def lookahead_step(passes: Passes, q: np.ndarray, other: np.ndarray, env: np.ndarray, spread: np.ndarray,
                   speed: SpeedArrays, beta: float, pieces: int,
                   segment_free: SegmentTest | None = None) -> np.ndarray:
    """The chosen q' (N, d) for rows q (N, d) going to ``other`` (N, d) in environments ``env`` (N,): the end of
    least total among the step towards ``other``, those along ``spread`` (N, K, d) and the join within beta
    (the first such end in that order where totals tie). With ``segment_free`` (``free_steps``), the least
    total among the ends along free segments: each row's ends are tested in the order of their totals, one
    per row and round, until one is free (the same choice as testing them all, in a test or two); a row
    with none stays where it is."""
    ends, near = _ends(q, other, spread, beta)
    k = ends.shape[1]
    taken = np.ones((len(q), k), bool)   # the ends whose total is computed: the join only within beta
    taken[:, -1] = near
    row, col = np.nonzero(taken)   # (views with strides: the kernels' one signature)
    midpoints = _midpoints(q, ends, row, col, pieces)
    at_pieces = speed(midpoints, np.repeat(env[row], pieces)).reshape(len(row), pieces)
    step = col < k - 1   # a candidate, not the join: its T(q', other) from tau
    tau = np.ones(len(row), np.float32)
    tau[step] = passes.tau_rows(ends[row[step], col[step]], row[step], other, env)
    ranked = np.lexsort((col, _totals(q, ends, other, row, col, at_pieces, tau), row))   # by row, then total
    first = np.searchsorted(row[ranked], np.arange(len(q)))   # where each row's ends start, least total first
    if segment_free is None:
        return ends[np.arange(len(q)), col[ranked[first]]]
    count = np.bincount(row, minlength=len(q))
    chosen, pending = q.copy(), np.arange(len(q))
    for rank in range(k):
        pending = pending[count[pending] > rank]
        if not len(pending):
            break
        cols = col[ranked[first[pending] + rank]]
        free = segment_free(q[pending], ends[pending, cols], env[pending])
        chosen[pending[free]] = ends[pending[free], cols[free]]
        pending = pending[~free]
    return chosen


@register("lookahead")
class LookaheadStep(StepRule):
    class Config(StepConfig):
        """``directions``: K spread steps of length beta compared with the one towards the other end;
        ``pieces``: pieces of a step at which S is read for its cost; ``free_only``: only the candidates
        along a segment the scene's test passes."""

        rule: Literal["lookahead"] = "lookahead"
        directions: int = Field(8, ge=1, le=1024)
        pieces: int = Field(4, ge=1, le=1024)
        free_only: bool = False

        @property
        def tests_segments(self) -> bool:
            return self.free_only

        @property
        def needs_speed(self) -> bool:
            return True

    def __init__(self, cfg: Any, planning: Planning):
        super().__init__(cfg, planning)
        self.spread = SpreadDirections(cfg.directions, planning.dim, planning.seed)
        self.pieces = pieces_for(planning.beta, planning.beta / cfg.pieces)
        self.test = planning.segment_free if cfg.free_only else None

    def step(self, qs: np.ndarray, qg: np.ndarray, env: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Both ends in one call: the starts' rows, then the goals'."""
        moved = self._rows(np.concatenate([qs, qg]), np.concatenate([qg, qs]), np.concatenate([env, env]))
        return moved[: len(qs)], moved[len(qs) :]

    def instead(self, here: np.ndarray, other: np.ndarray, env: np.ndarray, long: np.ndarray,
                length: float) -> np.ndarray:
        return self._rows(here, other, env)

    def _rows(self, here: np.ndarray, other: np.ndarray, env: np.ndarray) -> np.ndarray:
        return lookahead_step(self.planning.gradients, here, other, env, self.spread.take(len(here)),
                              self.planning.speed, self.planning.beta, self.pieces, self.test)
