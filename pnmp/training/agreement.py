"""Do the ranks of a data-parallel run end with one model? A check at the end of training.

Under DDP every rank holds a whole replica of the model. DDP broadcasts rank 0's weights once, at the
start, and from then on averages the gradients: the replicas stay equal only while every rank takes the
same number of steps and every callback that edits the model or the schedule (the spike guard's
rollbacks, the alpha schedule, a time budget's stop) decides the same on every rank. A rank that drifts
away trains on silently, and the exported model is rank 0's. :class:`RankAgreement` measures the drift.
"""

from __future__ import annotations

import warnings
from typing import Any

import lightning as L
import torch
from lightning.pytorch.callbacks import Callback
from lightning.pytorch.strategies import DDPStrategy
from lightning.pytorch.utilities.rank_zero import rank_zero_warn

# What each rank contributes, in the order of the gathered vector.
FIELDS = ("weight_drift", "alpha", "rollbacks", "epochs_done", "global_step", "weight_sum")
SPREADS = {"weight_drift": "train/rank_weight_spread", "alpha": "train/rank_alpha_spread",
           "rollbacks": "train/rank_rollbacks_spread", "epochs_done": "train/rank_epochs_done_spread",
           "global_step": "train/rank_global_step_spread"}


class RankAgreement(Callback):
    """At the end of training under DDP (Lightning's DDPStrategy, any launcher) with more than one rank,
    compare every rank with rank 0: its weights (every floating tensor of the module's state dict,
    element by element, against rank 0's, broadcast once), alpha, the spike guard's rollback count, the
    epochs that stood (the alpha scheduler's count) and the optimizer steps.

    ``guard`` and ``schedule`` are the run's ``ReshuffleOnSpike`` and ``AlphaScheduler`` (or anything with
    ``rollbacks`` / ``epochs_done``), or None. After training, on every rank, ``per_rank`` holds one dict
    per rank with the ``FIELDS`` (``weight_drift``: its largest |w - w_rank0|; ``weight_sum``: the
    float64 sum of its weights), and ``spreads`` the largest difference across ranks, under the names of
    ``SPREADS``: ``train/rank_weight_spread`` (the largest weight drift) and ``train/rank_alpha_spread``,
    ``train/rank_rollbacks_spread``, ``train/rank_epochs_done_spread``, ``train/rank_global_step_spread``
    (max - min over ranks). They are added to ``pl_module.epoch_metrics``, logged at step = epochs run,
    and any spread that is not 0 (NaN included) is warned about on rank 0. In one process, or under a
    strategy whose ranks hold shards of the model (FSDP, model parallel), it does nothing."""

    def __init__(self, guard: Any = None, schedule: Any = None):
        self.guard, self.schedule = guard, schedule
        self.per_rank: list[dict[str, float]] = []
        self.spreads: dict[str, float] = {}

    @staticmethod
    def weights(pl_module: L.LightningModule) -> list[torch.Tensor]:
        """Every non-empty floating tensor of the state dict, in its order, detached, on the CPU."""
        return [t.detach().cpu() for t in pl_module.state_dict().values()
                if torch.is_floating_point(t) and t.numel()]

    def on_train_end(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        if trainer.world_size < 2 or not isinstance(trainer.strategy, DDPStrategy):
            return
        weights = self.weights(pl_module)
        reference = trainer.strategy.broadcast(weights, src=0)
        if [t.shape for t in weights] == [t.shape for t in reference]:
            drift = torch.stack([(a.double() - b.double()).abs().max() for a, b in zip(weights, reference)]).max()
        else:   # not the same model at all
            drift = torch.tensor(float("inf"), dtype=torch.float64)
        local = torch.tensor([drift.item(), float(getattr(pl_module, "alpha", 0.0)),
                              float(getattr(self.guard, "rollbacks", 0)),
                              float(getattr(self.schedule, "epochs_done", trainer.current_epoch)),
                              float(trainer.global_step), sum(t.double().sum().item() for t in weights)],
                             dtype=torch.float64, device=pl_module.device)
        # Lightning's all_gather calls torch.distributed.nn.functional.all_gather, which this torch deprecates
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message=r".*all_gather is deprecated")
            rows = trainer.strategy.all_gather(local).reshape(trainer.world_size, len(FIELDS)).cpu()
        self.per_rank = [dict(zip(FIELDS, row)) for row in rows.tolist()]
        column = dict(zip(FIELDS, rows.T))
        spread = {k: column[k].max() - column[k].min() for k in SPREADS}
        spread["weight_drift"] = column["weight_drift"].max()   # each rank's drift is already against rank 0
        self.spreads = {SPREADS[k]: v.item() for k, v in spread.items()}
        if isinstance(getattr(pl_module, "epoch_metrics", None), dict):
            pl_module.epoch_metrics.update(self.spreads)
        if trainer.logger is not None:
            trainer.logger.log_metrics(self.spreads, step=trainer.current_epoch)
        disagree = {k: v for k, v in self.spreads.items() if v != 0}   # NaN too
        if disagree:
            rank_zero_warn(f"the {trainer.world_size} ranks ended training with different models or schedules "
                           f"(largest differences across ranks: {disagree}); the exported model is rank 0's")
