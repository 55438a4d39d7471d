"""The training's progress bar: one bar over the planned epochs whose total never changes.

Lightning's own bars count epochs up to ``max_epochs``, which the spike guard raises by one at every
rollback (a rejected epoch runs again). This bar counts the epochs that stood, out of ``train.epochs``; the
rollbacks and the last epoch's loss are in its description. On a terminal it is rich's bar, in a log plain
lines (:class:`pnmp.bars.Bar`).
"""

from __future__ import annotations

import lightning as L
from lightning.pytorch.callbacks.progress import ProgressBar

from pnmp.bars import Bar
from pnmp.training.callbacks import ReshuffleOnSpike


class EpochBar(ProgressBar):
    """``<description>: <epochs that stood>/<epochs>``, with the loss and the rollbacks; on rank 0 only.
    Must come after the spike guard in the callbacks, so that it sees the guard's verdict on each epoch."""

    def __init__(self, description: str, epochs: int):
        super().__init__()
        self.description, self.epochs = description, epochs
        self.enabled = True
        self._bar: Bar | None = None

    def disable(self) -> None:
        self.enabled = False

    def enable(self) -> None:
        self.enabled = True

    def _stood(self, trainer: L.Trainer, epochs_run: int) -> int:
        guard = next((c for c in trainer.callbacks if isinstance(c, ReshuffleOnSpike)), None)
        return epochs_run - (guard.rollbacks if guard is not None else 0)

    def on_train_start(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        self._bar = Bar(self.description, self.epochs, disable=not (self.enabled and trainer.is_global_zero))
        self._bar.__enter__()
        self._bar.update(completed=self._stood(trainer, trainer.current_epoch))   # a resumed run's epochs so far

    def on_train_epoch_end(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        metrics = pl_module.epoch_metrics
        rollbacks = int(metrics.get("train/rollbacks", 0))
        self._bar.update(completed=self._stood(trainer, trainer.current_epoch + 1),
                         description=f"{self.description} (loss {metrics.get('train/loss', float('nan')):.4g}, "
                                     f"{rollbacks} rollback{'s' * (rollbacks != 1)})")

    def on_train_end(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        self._close()

    def on_exception(self, trainer: L.Trainer, pl_module: L.LightningModule, exception: BaseException) -> None:
        self._close()

    def _close(self) -> None:
        if self._bar is not None:
            self._bar.__exit__(None, None, None)
            self._bar = None
