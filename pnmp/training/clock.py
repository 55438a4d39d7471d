"""The training clock: wall-clock seconds spent training, carried over a resume.

It runs from ``on_train_start``; time inside :meth:`TrainingClock.paused` (writing snapshots) is left
out; its reading is saved in Lightning's checkpoints, so a run resumed from one goes on counting where
the interrupted run stopped. With a ``budget_s``, training stops at the first epoch end past it by rank
0's clock: under DDP each rank has its own clock (rank 0's pauses while it writes snapshots, the others'
run on while they wait for it), and a rank that stopped alone would leave the others waiting.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import lightning as L
from lightning.pytorch.callbacks import Callback


class TrainingClock(Callback):
    def __init__(self, now: Callable[[], float] = time.perf_counter, budget_s: float | None = None):
        self.now, self.budget_s = now, budget_s
        self.before = 0.0            # training seconds of earlier fits (a resumed run)
        self._started: float | None = None
        self._excluded = 0.0         # seconds paused in this fit

    def seconds(self) -> float:
        """Training seconds so far: earlier fits + (now - start - paused) of this one."""
        if self._started is None:
            return self.before
        return self.before + self.now() - self._started - self._excluded

    @contextmanager
    def paused(self) -> Iterator[None]:
        t0 = self.now()
        try:
            yield
        finally:
            self._excluded += self.now() - t0

    def on_train_start(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        self._started, self._excluded = self.now(), 0.0

    def on_train_epoch_end(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        if self.budget_s is not None and trainer.strategy.broadcast(self.seconds() >= self.budget_s, src=0):
            trainer.should_stop = True

    def state_dict(self) -> dict[str, Any]:
        return {"train_seconds": self.seconds()}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.before = state["train_seconds"]
