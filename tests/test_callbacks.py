"""The alpha schedule, the loss-spike guard and resuming an interrupted training run."""

from __future__ import annotations

import lightning as L
import numpy as np
import pytest
import torch
from lightning.pytorch.callbacks import Callback, ModelCheckpoint

from pnmp.training.callbacks import AlphaScheduler, ReshuffleOnSpike, training_callbacks
from pnmp.training.clock import TrainingClock
from pnmp.training.schedules import paper_alpha
from pnmp.training_config import AlphaConfig, SpikeConfig


def test_paper_alpha_schedule():
    cfg = AlphaConfig(period_epochs=4000)
    assert paper_alpha(0, cfg) == 0.5
    assert paper_alpha(2000, cfg) == pytest.approx(0.5)
    assert paper_alpha(4000, cfg) == pytest.approx(0.75)
    assert paper_alpha(8000, cfg) == pytest.approx(1.0)
    assert paper_alpha(9000, cfg) == pytest.approx(1.0 + 0.5 * 1000 / 4000 / 3)
    assert paper_alpha(20000, cfg) == pytest.approx(1.07)
    values = [paper_alpha(e, cfg) for e in range(0, 12000, 50)]
    assert all(b >= a for a, b in zip(values, values[1:]))
    steps = np.diff([paper_alpha(e, cfg) for e in (2000, 4000, 6000, 8000)])
    assert steps[0] > steps[1] > 0 and steps[1] == pytest.approx(steps[2])  # slower after each period
    assert paper_alpha(123, AlphaConfig(schedule="constant", final=1.0)) == 1.0


def _trainer(epochs, callbacks, **kw):
    return L.Trainer(max_epochs=epochs, accelerator="cpu", logger=False, enable_progress_bar=False,
                     enable_model_summary=False, use_distributed_sampler=False, callbacks=callbacks, **kw)


class PlantSpike(Callback):
    """On the first try of epoch ``at``, blow the weights up before its first batch; remember the epoch-start state."""

    def __init__(self, at: int):
        self.at, self.planted, self.start_state, self.alpha_at_spike = at, False, None, None

    def on_train_epoch_start(self, trainer, pl_module):
        if trainer.current_epoch == self.at and not self.planted:
            self.start_state = {k: v.clone() for k, v in pl_module.state_dict().items()}

    def on_train_batch_start(self, trainer, pl_module, batch, batch_idx):
        if trainer.current_epoch == self.at and not self.planted and batch_idx == 0:
            with torch.no_grad():
                for p in pl_module.field.generator_out.parameters():
                    p.mul_(50.0)
            self.planted = True
            self.alpha_at_spike = pl_module.alpha


class AfterGuard(Callback):
    """Runs after the guard at each epoch end: records what the guard decided."""

    def __init__(self, plant: PlantSpike):
        self.plant, self.records = plant, []

    def on_train_epoch_end(self, trainer, pl_module):
        restored = None
        if trainer.current_epoch == self.plant.at:
            restored = all(torch.equal(v, self.plant.start_state[k]) for k, v in pl_module.state_dict().items())
        self.records.append((trainer.current_epoch, pl_module.epoch_rejected, restored, pl_module.alpha))


def test_planted_spike_is_rolled_back_and_retried(tiny_training):
    module, data, cfg = tiny_training(5)
    guard, alpha = ReshuffleOnSpike(SpikeConfig(eta=1.5, max_retries=3)), AlphaScheduler(cfg.alpha)
    plant = PlantSpike(at=2)
    after = AfterGuard(plant)
    trainer = _trainer(5, [plant, guard, alpha, after])
    trainer.fit(module, datamodule=data)
    epoch, rejected, restored, alpha_value = after.records[2]
    assert rejected and restored, after.records
    assert guard.rollbacks >= 1 and data.shuffle_round == guard.shuffle_round >= 1
    # the retried epoch runs at the same alpha, and the budget grew so five epochs still stand
    assert after.records[3][3] == alpha_value
    assert trainer.current_epoch == 5 + guard.rollbacks
    assert alpha.epochs_done == 5


def test_nan_loss_is_rolled_back(tiny_training):
    module, data, cfg = tiny_training(3)
    guard = ReshuffleOnSpike(SpikeConfig(max_retries=1))

    class Poison(Callback):
        def on_train_batch_end(self, trainer, pl_module, outputs, batch, batch_idx):
            if trainer.current_epoch == 1 and guard.rollbacks == 0:
                with torch.no_grad():
                    pl_module.field.generator_out.bias.fill_(float("nan"))

    trainer = _trainer(3, [Poison(), guard, AlphaScheduler(cfg.alpha)])
    trainer.fit(module, datamodule=data)
    assert guard.rollbacks == 1
    assert all(torch.isfinite(p).all() for p in module.parameters())


class Interrupt(Callback):
    def __init__(self, at: int):
        self.at = at

    def on_train_epoch_start(self, trainer, pl_module):
        if trainer.current_epoch == self.at:
            raise RuntimeError("killed")


def _callbacks(cfg, clock=None):
    return training_callbacks(cfg.alpha, cfg.spike, cfg.batch_size, clock=clock)


def test_interrupted_training_resumes_where_it_stopped(tmp_path, tiny_training):
    module, data, cfg = tiny_training(5)
    reference_cbs = _callbacks(cfg)
    _trainer(5, reference_cbs).fit(module, datamodule=data)
    reference = {k: v.clone() for k, v in module.state_dict().items()}

    ckpt = ModelCheckpoint(dirpath=tmp_path, save_last=True, save_top_k=1, every_n_epochs=1)
    module, data, cfg = tiny_training(5)
    with pytest.raises(RuntimeError, match="killed"):
        _trainer(5, [Interrupt(3), *_callbacks(cfg, TrainingClock()), ckpt]).fit(module, datamodule=data)
    saved_seconds = torch.load(tmp_path / "last.ckpt", weights_only=False)["callbacks"]["TrainingClock"]["train_seconds"]
    module, data, cfg = tiny_training(5)
    clock = TrainingClock()
    resumed_cbs = _callbacks(cfg, clock)
    trainer = _trainer(5, [*resumed_cbs, ModelCheckpoint(dirpath=tmp_path, save_last=True, save_top_k=1)])
    trainer.fit(module, datamodule=data, ckpt_path=str(tmp_path / "last.ckpt"))
    assert resumed_cbs[2].epochs_done == reference_cbs[1].epochs_done == 5
    assert saved_seconds > 0 and clock.before == saved_seconds < clock.seconds()   # the clock went on counting
    for k, v in module.state_dict().items():
        torch.testing.assert_close(v, reference[k], rtol=1e-5, atol=1e-6)


def test_training_stops_at_its_time_budget(tiny_training):
    ticks = iter(range(0, 10_000, 10))      # a clock that advances 10 s per reading
    clock = TrainingClock(lambda: float(next(ticks)), budget_s=25.0)
    module, data, cfg = tiny_training(50)
    trainer = _trainer(50, _callbacks(cfg, clock))
    trainer.fit(module, datamodule=data)
    assert 0 < trainer.current_epoch < 50 and clock.seconds() >= 25


def test_time_budget_stops_every_rank_on_rank_zeros_clock():
    """Under DDP each rank has its own clock (rank 0's pauses while it writes snapshots): a rank that
    stopped alone would leave the others waiting in their next collective, so rank 0's reading decides."""
    from types import SimpleNamespace

    class Broadcast:   # what DDPStrategy.broadcast gives every rank: rank 0's object
        def __init__(self, zeros):
            self.zeros = zeros

        def broadcast(self, obj, src=0):
            return self.zeros

    clock = TrainingClock(lambda: 100.0, budget_s=50.0)
    clock.on_train_start(None, None)
    clock.before = 60.0                       # this rank is past the budget, rank 0 is not
    trainer = SimpleNamespace(should_stop=False, strategy=Broadcast(False))
    clock.on_train_epoch_end(trainer, None)
    assert not trainer.should_stop
    trainer.strategy = Broadcast(True)
    clock.before = 0.0                        # this rank is short of it, rank 0 is past it
    clock.on_train_epoch_end(trainer, None)
    assert trainer.should_stop
