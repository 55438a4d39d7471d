"""The straight segment from start to goal: the floor every table needs."""

from __future__ import annotations

import time

import numpy as np

from pnmp.baselines import BaselineResult, register
from pnmp.scenes import Scene
from pnmp.schema import Strict


@register("straight_line")
class StraightLine:
    class Params(Strict):
        """No parameters."""

    def supports(self, scene: Scene) -> str | None:
        return None

    def solve(self, scene: Scene, queries: dict[str, np.ndarray], params: Params, progress: bool) -> BaselineResult:
        paths, times = [], []
        for s, g in zip(queries["starts"], queries["goals"]):
            t0 = time.perf_counter()
            paths.append(np.stack([s, g]).astype(np.float64))
            times.append(time.perf_counter() - t0)
        return BaselineResult(paths, np.array(times))
