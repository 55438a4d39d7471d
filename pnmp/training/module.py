"""The LightningModule: a learned method's loss on the time field at the current alpha, optimised with AdamW."""

from __future__ import annotations

from typing import Any, Protocol

import lightning as L
import torch
from torch import Tensor, nn

from pnmp.training_config import TrainConfig


class MethodLoss(Protocol):
    """What the module needs of a learned method (``pnmp.methods.LearnedMethod``)."""

    def loss(self, field: nn.Module, batch: dict[str, Tensor], alpha: float) -> Tensor: ...


def lr_factor(epoch: int, train: TrainConfig) -> float:
    """Constant learning rate, then a linear decay to lr_final over the last lr_decay_fraction of epochs."""
    start = train.epochs * (1 - train.lr_decay_fraction)
    if epoch < start or train.lr_decay_fraction == 0:
        return 1.0
    t = min(1.0, (epoch - start) / (train.epochs * train.lr_decay_fraction))
    return 1.0 + t * (train.lr_final / train.lr - 1.0)


class TimeFieldModule(L.LightningModule):
    """Trains ``field`` by ``method.loss`` at the alpha the AlphaScheduler callback sets each epoch, and
    keeps the epoch's mean loss for the spike guard and the metrics."""

    def __init__(self, field: nn.Module, method: MethodLoss, train: TrainConfig):
        super().__init__()
        self.field, self.method, self.train_cfg = field, method, train
        self.alpha = 1.0
        self.epoch_rejected = False
        self.epoch_metrics: dict[str, float] = {}
        self._loss_sum = torch.zeros(())
        self._batches = 0

    def on_train_epoch_start(self) -> None:
        self._loss_sum = torch.zeros((), device=self.device)
        self._batches = 0
        self.epoch_rejected = False
        self.epoch_metrics = {}

    def training_step(self, batch: dict[str, Tensor], batch_idx: int) -> Tensor:
        loss = self.method.loss(self.field, batch, self.alpha)
        self._loss_sum = self._loss_sum + loss.detach()
        self._batches += 1
        return loss

    def epoch_loss(self) -> float:
        """Mean training loss of this epoch over batches (and ranks)."""
        mean = self._loss_sum / max(1, self._batches)
        return float(self.trainer.strategy.reduce(mean, reduce_op="mean"))

    def configure_optimizers(self) -> dict[str, Any]:
        cfg = self.train_cfg
        opt = torch.optim.AdamW(self.field.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
        sched = torch.optim.lr_scheduler.LambdaLR(opt, lambda e: lr_factor(e, cfg))
        return {"optimizer": opt, "lr_scheduler": {"scheduler": sched, "interval": "epoch"}}
