"""Snapshots of the time field every ``every_s`` seconds of training wall-clock time (for SR against time).

Time is read from the :class:`~pnmp.training.clock.TrainingClock` (paused while a snapshot is written,
carried over a resume). A snapshot due at t = k every_s is written at the first epoch end with training time >= t (after the
spike guard's decision, so it never holds a rejected epoch), and one more at the end of training; each is
``<directory>/t<seconds>.pt`` in the model-file format (``pnmp.model.checkpoint``), written atomically,
with its training time, epochs, optimizer steps and alpha in its meta.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import lightning as L
from lightning.pytorch.callbacks import Callback

from pnmp.model.checkpoint import save_time_field, snapshot_name
from pnmp.training.clock import TrainingClock


class FieldSnapshots(Callback):
    """Write the field to ``directory`` every ``every_s`` training seconds by ``clock`` and at the end."""

    def __init__(self, every_s: float, directory: str | Path, meta: dict[str, Any], clock: TrainingClock):
        self.every_s, self.directory, self.meta, self.clock = every_s, Path(directory), meta, clock
        self.next_due = every_s
        self.saved: list[Path] = []
        self._saved_step: int | None = None

    def on_train_epoch_end(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        if self.clock.seconds() >= self.next_due:
            self._save(trainer, pl_module, trainer.current_epoch + 1)

    def on_train_end(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        if self._saved_step != trainer.global_step:
            self._save(trainer, pl_module, trainer.current_epoch)

    def _save(self, trainer: L.Trainer, pl_module: L.LightningModule, epochs: int) -> None:
        """Write the field with ``epochs`` epochs run (rejected ones included) and book the time it took."""
        seconds = self.clock.seconds()
        with self.clock.paused():
            if trainer.is_global_zero:
                path = self.directory / snapshot_name(seconds)
                save_time_field(path, pl_module.field, {
                    **self.meta, "train_time_s": seconds, "epochs": epochs,
                    "global_step": trainer.global_step, "alpha": float(pl_module.alpha),
                })
                self.saved.append(path)
        self._saved_step = trainer.global_step
        self.next_due = (math.floor(seconds / self.every_s) + 1) * self.every_s   # missed intervals skipped

    def state_dict(self) -> dict[str, Any]:
        return {"next_due": self.next_due}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.next_due = state["next_due"]
