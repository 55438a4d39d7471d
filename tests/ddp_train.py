"""Train one method under DDP the way ``pnmp train`` does (``pnmp_app.train.run``), plus two callbacks.

    python tests/ddp_train.py SCENE METHOD OUT [--spike-at EPOCH] [--set key=value ...]

Run by ``tests/test_ddp.py`` in a process of its own: Lightning's ``ddp`` strategy re-runs the launching
process's command for rank 1 (pytest's would not do), and leaves LOCAL_RANK set in the launching process,
which can then host no second launch. ``PlantSpike`` (``--spike-at``):
on the first try of that epoch, rank 0 alone makes its first batch's loss jump and nudges its own weights.
Its epoch loss, and so the loss reduced over the ranks, spikes, and from that batch on the two replicas
differ (DDP averages gradients; it never copies weights again): they agree at the end only if both ranks
reject that epoch and restore their snapshots of its start. ``Record``: each rank writes
``OUT/rank<r>.json`` with what each epoch end decided and what the rank ended with: a sha256 of its
field's weights, alpha, rollbacks, epochs that stood, optimizer steps, and RankAgreement's spreads.
"""

from __future__ import annotations

import argparse
import hashlib
import json
from pathlib import Path

import torch
from lightning.pytorch.callbacks import Callback

from pnmp_app import train
from pnmp_app.context import make_context
from pnmp.training.agreement import RankAgreement
from pnmp.training.callbacks import AlphaScheduler, ReshuffleOnSpike


class PlantSpike(Callback):
    """On rank 0, at the first try of epoch ``at``: its first batch's loss times 1000 (whatever the method's
    loss) and its weights nudged by 1e-3."""

    def __init__(self, at: int):
        self.at, self.planted = at, False

    def on_train_batch_start(self, trainer, pl_module, batch, batch_idx):
        if trainer.global_rank == 0 and trainer.current_epoch == self.at and not self.planted:
            method = pl_module.method

            def spiked(*args):
                del method.loss   # the class's loss again from the next batch on
                return 1000.0 * type(method).loss(method, *args)

            method.loss = spiked
            with torch.no_grad():
                for p in pl_module.field.parameters():
                    p.add_(1e-3)
            self.planted = True


def weights_sha256(state: dict[str, torch.Tensor]) -> str:
    """A digest of a state dict's floating tensors, names and bytes (of the field: the model file's)."""
    digest = hashlib.sha256()
    for name, t in state.items():
        if torch.is_floating_point(t):
            digest.update(name.encode())
            digest.update(t.detach().cpu().float().contiguous().numpy().tobytes())
    return digest.hexdigest()


class Record(Callback):
    """Runs after the stage's callbacks: at each epoch end it sees the guard's decision."""

    def __init__(self, out: Path):
        self.out, self.epochs = out, []

    def _find(self, trainer, kind):
        return next(c for c in trainer.callbacks if isinstance(c, kind))

    def on_train_epoch_end(self, trainer, pl_module):
        self.epochs.append({"epoch": trainer.current_epoch, "loss": pl_module.epoch_metrics["train/loss"],
                            "rejected": pl_module.epoch_rejected, "alpha": pl_module.alpha,
                            "steps": trainer.global_step, "max_epochs": trainer.fit_loop.max_epochs})

    def on_train_end(self, trainer, pl_module):
        agreement = self._find(trainer, RankAgreement)
        record = {
            "rank": trainer.global_rank, "world_size": trainer.world_size, "epochs": self.epochs,
            "weights_sha256": weights_sha256(pl_module.field.state_dict()), "alpha": pl_module.alpha,
            "rollbacks": self._find(trainer, ReshuffleOnSpike).rollbacks,
            "epochs_done": self._find(trainer, AlphaScheduler).epochs_done,
            "global_step": trainer.global_step, "current_epoch": trainer.current_epoch,
            "spreads": agreement.spreads, "per_rank": agreement.per_rank,
        }
        self.out.mkdir(parents=True, exist_ok=True)
        (self.out / f"rank{trainer.global_rank}.json").write_text(json.dumps(record, indent=1))


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("scene")
    parser.add_argument("method")
    parser.add_argument("out", type=Path)
    parser.add_argument("--spike-at", type=int)
    parser.add_argument("--preset", default="smoke")
    parser.add_argument("--set", action="append", default=[], dest="sets")
    args = parser.parse_args()
    ctx = make_context(args.scene, args.preset, args.method, args.sets)
    extra = [*([PlantSpike(args.spike_at)] if args.spike_at is not None else []), Record(args.out.resolve())]
    train.run(ctx, callbacks=extra)


if __name__ == "__main__":
    main()
