"""How the planner joins the two ends of a query: by distance (within d_g), through a free segment
(``checked``: within d_g and only where the scene's segment test passes the segment between them), and by
line of sight (every ``line_of_sight_every`` iterations, at any distance, where that segment is free; with
``straight_first`` also before the first step). Without a segment test only the distance joins."""

from __future__ import annotations

import numpy as np
from pydantic import Field

from pnmp.schema import Strict
from pnmp.planner_steps import SegmentTest


class JoinSpec(Strict):
    """``straight_first``: a query whose straight segment is free is answered by it before any step;
    ``checked``: ends within d_g are joined only through a free segment; ``line_of_sight_every``: every
    this many iterations (0: never) the ends are joined as soon as the segment between them is free."""

    straight_first: bool = True
    checked: bool = False
    line_of_sight_every: int = Field(2, ge=0)

    @property
    def tests_segments(self) -> bool:
        """Whether joining needs the scene's segment test."""
        return self.straight_first or self.checked or self.line_of_sight_every > 0


class Joins:
    """The join rule of one ``plan`` call. ``free_edges``: ends are joined only through free segments;
    ``plain``: nothing but d_g joins between line-of-sight iterations; ``every``: the line-of-sight period
    (0: none)."""

    def __init__(self, spec: JoinSpec, d_g: float, segment_free: SegmentTest | None):
        self.spec, self.d_g, self.segment_free = spec, d_g, segment_free
        self.free_edges = spec.checked and segment_free is not None
        self.plain = not self.free_edges
        self.every = spec.line_of_sight_every if segment_free is not None else 0

    def joined(self, qs: np.ndarray, qg: np.ndarray, env: np.ndarray, idx: np.ndarray, close: np.ndarray,
               any_distance: bool) -> np.ndarray:
        """Which of the active queries ``idx`` (ends ``qs[idx]``, ``qg[idx]``) are joined now: those with
        ends within d_g (``close``; when ``checked``, only by a free segment) and, on a line-of-sight
        iteration (``any_distance``), any whose segment is free."""
        if self.segment_free is None:
            return close
        joined = np.zeros_like(close) if self.spec.checked else close.copy()
        cand = (np.ones_like(close) if any_distance else close) & ~joined
        if cand.any():
            sel = idx[cand]
            joined[cand] = self.segment_free(qs[sel], qg[sel], env[sel])
        return joined

    def first(self, qs: np.ndarray, qg: np.ndarray, env: np.ndarray) -> np.ndarray:
        """Which queries are joined before any step: within d_g, or by their straight segment
        (``straight_first``, or line of sight at iteration 0)."""
        idx = np.arange(len(qs))
        close = np.linalg.norm(qs - qg, axis=1) < self.d_g
        return self.joined(qs, qg, env, idx, close, self.spec.straight_first or self.spec.line_of_sight_every > 0)
