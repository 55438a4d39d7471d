"""Lightning callbacks: the alpha schedule, the loss-spike guard, field images and per-epoch metrics.

Order matters and :func:`training_callbacks` fixes it: the guard decides at epoch end whether the epoch
stands, the scheduler advances only on an epoch that stands, then images and metrics are logged, then the
field snapshots (``pnmp.training.snapshots``) are written, outside the epoch's measured time; Lightning
runs ModelCheckpoint after all of them, so a checkpoint never holds a rejected epoch. At the end of a
multi-process run, ``pnmp.training.agreement.RankAgreement`` checks that the ranks agree.

Under DDP every rank runs every callback: whatever changes the model or the schedule must decide the same
on every rank, so the guard decides on rank 0's reading of the epoch loss (reduced over the ranks).
"""

from __future__ import annotations

import copy
import math
import time
import warnings
from typing import Any

from collections.abc import Callable

import lightning as L
import matplotlib.pyplot as plt
from lightning.pytorch.callbacks import Callback
from matplotlib.figure import Figure
from torch import nn

from pnmp.training.agreement import RankAgreement
from pnmp.training.schedules import paper_alpha
from pnmp.training.clock import TrainingClock
from pnmp.training.snapshots import FieldSnapshots
from pnmp.training_config import AlphaConfig, SpikeConfig


class ReshuffleOnSpike(Callback):
    """Snapshot model and optimizer at epoch start; when L_t / L_{t-1} > eta or L_t is not finite, restore
    the snapshot, reshuffle the batches and run the epoch again (at most ``max_retries`` times in a row,
    ``max_rollbacks`` in all). Each retry adds one epoch to the budget, so rollbacks do not shorten the
    schedule."""

    def __init__(self, cfg: SpikeConfig):
        self.eta, self.max_retries, self.max_rollbacks = cfg.eta, cfg.max_retries, cfg.max_rollbacks
        self.prev_loss: float | None = None
        self.consecutive = 0
        self.rollbacks = 0
        self.shuffle_round = 0
        self._base_epochs = 0
        self._snapshot: tuple[dict, list[dict]] | None = None

    def setup(self, trainer: L.Trainer, pl_module: L.LightningModule, stage: str) -> None:
        self._base_epochs = trainer.fit_loop.max_epochs

    def on_load_checkpoint(self, trainer: L.Trainer, pl_module: L.LightningModule, checkpoint: dict[str, Any]) -> None:
        """Give back the epochs that the checkpoint's rollbacks added before Lightning compares the
        restored epoch with ``max_epochs`` (a run past ``train.epochs`` then resumes)."""
        state = checkpoint.get("callbacks", {}).get(self.state_key, {})
        trainer.fit_loop.max_epochs = self._base_epochs + state.get("rollbacks", 0)

    def on_train_start(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        trainer.fit_loop.max_epochs = self._base_epochs + self.rollbacks
        trainer.datamodule.shuffle_round = self.shuffle_round

    def on_train_epoch_start(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        self._snapshot = (
            copy.deepcopy(pl_module.state_dict()),
            [copy.deepcopy(opt.state_dict()) for opt in trainer.optimizers],
        )

    def _restore(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        model_state, opt_states = self._snapshot
        pl_module.load_state_dict(model_state)
        for opt, state in zip(trainer.optimizers, opt_states):
            opt.load_state_dict(state)

    def on_train_epoch_end(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        # the mean over ranks, and rank 0's float of it on every rank: one decision for all ranks
        loss = trainer.strategy.broadcast(pl_module.epoch_loss(), src=0)
        ratio = loss / self.prev_loss if self.prev_loss else 1.0
        finite = math.isfinite(loss)
        spike = not finite or ratio > self.eta or ratio <= 0
        pl_module.epoch_metrics.update({"train/loss": loss, "train/loss_ratio": ratio})
        if spike and self.consecutive < self.max_retries and self.rollbacks < self.max_rollbacks:
            self._restore(trainer, pl_module)
            trainer.datamodule.reshuffle()
            self.shuffle_round += 1
            self.consecutive += 1
            self.rollbacks += 1
            trainer.fit_loop.max_epochs += 1
            pl_module.epoch_rejected = True
        elif not finite:
            self._restore(trainer, pl_module)
            warnings.warn("loss not finite and no retries left: stopping at the last good epoch")
            pl_module.epoch_rejected = True
            trainer.should_stop = True
        else:
            self.prev_loss = loss
            self.consecutive = 0
        pl_module.epoch_metrics["train/rollbacks"] = float(self.rollbacks)

    def state_dict(self) -> dict[str, Any]:
        return {"prev_loss": self.prev_loss, "consecutive": self.consecutive, "rollbacks": self.rollbacks,
                "shuffle_round": self.shuffle_round}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.prev_loss = state["prev_loss"]
        self.consecutive = state["consecutive"]
        self.rollbacks = state["rollbacks"]
        self.shuffle_round = state["shuffle_round"]


def last_good_loss(trainer: L.Trainer) -> float | None:
    """The loss of the last epoch that the spike guard let stand: that of the weights training ends with
    (None when no epoch stood or the trainer has no guard)."""
    guard = next((c for c in trainer.callbacks if isinstance(c, ReshuffleOnSpike)), None)
    return guard.prev_loss if guard is not None else None


class AlphaScheduler(Callback):
    """Owns alpha: sets it on the module at each epoch start from the number of epochs that stood."""

    def __init__(self, cfg: AlphaConfig):
        self.cfg = cfg
        self.epochs_done = 0

    def alpha(self) -> float:
        return paper_alpha(self.epochs_done, self.cfg)

    def on_train_epoch_start(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        pl_module.alpha = self.alpha()

    def on_train_epoch_end(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        pl_module.epoch_metrics["train/alpha"] = pl_module.alpha
        if not pl_module.epoch_rejected:
            self.epochs_done += 1

    def state_dict(self) -> dict[str, Any]:
        return {"epochs_done": self.epochs_done}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.epochs_done = state["epochs_done"]


Draw = Callable[[nn.Module, str], Figure]       # (field, title) -> a picture of it
LogFigure = Callable[[Figure, str], None]      # (figure, artifact name) -> stored by the caller's tracker


class FieldImages(Callback):
    """Every ``every`` epochs (and at the last), draw the speed and time fields and hand the picture to
    ``log_figure`` as ``fields/epoch_<epoch>.png`` (on rank 0)."""

    def __init__(self, every: int, draw: Draw, log_figure: LogFigure):
        self.every, self.draw, self.log_figure = every, draw, log_figure

    def on_train_epoch_end(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        epoch = trainer.current_epoch + 1
        last = epoch >= trainer.fit_loop.max_epochs
        if not (epoch % self.every == 0 or last) or not trainer.is_global_zero:
            return
        fig = self.draw(pl_module.field, f"epoch {epoch}, alpha {pl_module.alpha:.3f}")
        self.log_figure(fig, f"fields/epoch_{epoch:04d}.png")
        plt.close(fig)


class EpochMetrics(Callback):
    """Log the epoch's metrics (loss, alpha, lr, rollbacks, throughput) in one call, at step = epoch; the
    pairs of an epoch are batch_size x batches per rank x ranks."""

    def __init__(self, batch_size: int):
        self.batch_size = batch_size
        self._t0 = 0.0

    def on_train_epoch_start(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        self._t0 = time.perf_counter()

    def on_train_epoch_end(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        seconds = time.perf_counter() - self._t0
        metrics = dict(pl_module.epoch_metrics)
        metrics["train/lr"] = trainer.optimizers[0].param_groups[0]["lr"]
        metrics["train/epoch_time_s"] = seconds
        pairs = self.batch_size * trainer.num_training_batches * trainer.world_size
        metrics["train/pairs_per_s"] = pairs / max(seconds, 1e-9)
        pl_module.log("loss", metrics.get("train/loss", float("nan")), prog_bar=True, logger=False, sync_dist=True)
        if trainer.logger is not None:
            trainer.logger.log_metrics(metrics, step=trainer.current_epoch)


def training_callbacks(alpha: AlphaConfig, spike: SpikeConfig, batch_size: int, images: FieldImages | None = None,
                       clock: TrainingClock | None = None, snapshots: FieldSnapshots | None = None) -> list[Callback]:
    """The callbacks in their order: clock, guard, scheduler, images, metrics, rank agreement, snapshots."""
    guard, schedule = ReshuffleOnSpike(spike), AlphaScheduler(alpha)
    callbacks = [guard, schedule, *([images] if images else []), EpochMetrics(batch_size),
                 RankAgreement(guard, schedule)]
    return [*([clock] if clock else []), *callbacks, *([snapshots] if snapshots else [])]
