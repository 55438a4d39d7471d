"""Restarts of stalled queries: an end pair whose distance has not shrunk by beta over ``window``
iterations is stalled, and both its ends jump ``jump`` planner steps (jump beta) in random directions, kept
in the box [-0.5, 0.5]^d; where ends are joined only through free segments, an end whose jump is not
along a free segment stays."""

from __future__ import annotations

import numpy as np
from pydantic import Field

from pnmp.schema import Strict
from pnmp.planner_steps import SegmentTest


class RestartSpec(Strict):
    """``window``: iterations without the ends closing by beta before a restart; ``jump``: its length in
    planner steps."""

    window: int = Field(ge=1)
    jump: float = Field(5.0, gt=0)


class StallRestarts:
    """The restarts of one ``plan`` call: the ends' distances over the last ``window`` iterations and each
    query's count of restarts; the random directions from a generator seeded with ``seed``, made at the
    first restart (a query answered at once needs none)."""

    def __init__(self, spec: RestartSpec, beta: float, gap: np.ndarray, seed: int,
                 segment_free: SegmentTest | None):
        self.spec, self.beta, self.seed, self.segment_free = spec, beta, seed, segment_free
        self.history = [gap]
        self.restarts = np.zeros(len(gap), int)
        self.rng: np.random.Generator | None = None

    def stalled(self, active: np.ndarray, gap: np.ndarray) -> np.ndarray:
        """The active queries whose ends are stalled after this iteration's distances ``gap`` (Q,)."""
        window = self.spec.window
        self.history.append(gap.copy())
        if len(self.history) <= window:
            return active[:0]
        return active[self.history[-window - 1][active] - gap[active] < self.beta]

    def restart(self, qs: np.ndarray, qg: np.ndarray, env: np.ndarray, stalled: np.ndarray) -> None:
        """Both ends of the ``stalled`` queries moved by their jump, in place, and their distances' history
        started again."""
        self.rng = self.rng or np.random.default_rng(self.seed)
        length = self.spec.jump * self.beta
        for q in (qs, qg):
            u = self.rng.standard_normal((len(stalled), q.shape[1])).astype(q.dtype)
            moved = np.clip(q[stalled] + length * u / np.maximum(np.linalg.norm(u, axis=1, keepdims=True), 1e-12),
                            -0.5, 0.5)
            if self.segment_free is not None:
                blocked = ~self.segment_free(q[stalled], moved, env[stalled])
                moved[blocked] = q[stalled][blocked]
            q[stalled] = moved
        self.restarts[stalled] += 1
        self.history[-1][stalled] = np.linalg.norm(qs[stalled] - qg[stalled], axis=1)
        for h in self.history[-self.spec.window - 1 : -1]:
            h[stalled] = np.inf
