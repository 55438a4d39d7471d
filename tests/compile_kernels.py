"""Compiles numba's kernels (``cache=True``) into the package's ``__pycache__``: conftest runs this in the
background as a test session starts, so that the test processes load the kernels instead of several of
them compiling the same ones at once (a fresh clone has none). Each call takes the path real planning
takes, so the compiled signatures are the ones the tests and stages use. Its argument, a file it writes
when it ends (compiled or not), tells the tests that wait for it (conftest's ``compiled_kernels``)."""

import sys
from pathlib import Path

import numpy as np

from pnmp.boxes import box_signed_distance, boxes_segments_free
from pnmp.methods.bellman.lookahead_step import lookahead_step
from pnmp.model.model_config import ModelConfig
from pnmp.model.network import TimeField
from pnmp.planning.time_gradients import TimeGradients


def main() -> None:
    rng = np.random.default_rng(0)
    centers, halves = rng.uniform(-0.3, 0.3, (3, 2)), np.full((3, 2), 0.05)
    ends = rng.uniform(-0.4, 0.4, (2, 4, 2))
    box_signed_distance(ends[0], centers, halves)
    boxes_segments_free(ends[0], ends[1], 0.01, 0.5, centers, halves)
    field = TimeField(2, 1, ModelConfig(fourier_features=4, encoder_width=8)).eval()   # alive while planned
    gradients = TimeGradients.of(field)
    for n in (2, gradients.small_batch + 1):   # the compiled step, then the torch pass's gradients and step
        xs, xg = rng.uniform(-0.4, 0.4, (2, n, 2)).astype(np.float32)
        gradients.step(xs, xg, np.zeros(n, np.int64), 0.03)
    gradients.descent(xs[:2], xg[:2], np.zeros(2, np.int64), 0.03, 0.05, 3)
    points = rng.uniform(-0.4, 0.4, (3, 2)).astype(np.float32)   # the lookahead's candidates, two for row 0
    gradients.tau_rows(points, np.array([0, 0, 1]), xs[:2], np.zeros(2, np.int64))
    spread = rng.standard_normal((2, 3, 2)).astype(np.float32)   # the lookahead's candidates, pieces and totals
    lookahead_step(gradients, xs[:2], xg[:2], np.zeros(2, np.int64), spread,
                   lambda p, e: np.ones(len(p), np.float32), 0.03, 2)


if __name__ == "__main__":
    try:
        main()
    finally:
        Path(sys.argv[1]).touch()
