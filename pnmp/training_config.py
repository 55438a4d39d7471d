"""The run's ``train`` section: the optimiser, the speed schedule, rollbacks of loss spikes and Lightning's options.

Beside ``pnmp.training``, not in it: every stage validates this section, and the stages that train nothing
depend, for DVC, on no file of the training code (``tests/test_dvc_deps.py``)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, field_validator

from pnmp.schema import FreeForm, Seed, Strict


class AlphaConfig(Strict):
    """The paper's progressive speed schedule, with its epoch scale compressed to ``period_epochs``; the
    speed trained to is S_alpha = alpha S* + 1 - alpha (``pnmp.training.schedules.scheduled_speed``)."""

    schedule: Literal["paper", "constant"] = "paper"
    start: float = Field(0.5, gt=0)
    final: float = Field(1.07, gt=0)
    period_epochs: float = Field(4000, gt=0)


class SpikeConfig(Strict):
    """Roll back an epoch whose loss rose by more than eta, at most max_retries times in a row and
    max_rollbacks times in all (each rollback adds an epoch, so this bounds the run's length)."""

    eta: float = Field(1.5, gt=1)
    max_retries: int = Field(5, ge=0)
    max_rollbacks: int = Field(100, ge=0)


class TrainConfig(Strict):
    epochs: int = Field(ge=1)
    steps_per_epoch: int = Field(ge=1)
    batch_size: int = Field(ge=1, le=1_000_000)
    lr: float = Field(1e-3, gt=0)
    lr_final: float = Field(5e-4, gt=0)
    lr_decay_fraction: float = Field(0.1, ge=0, le=1)
    weight_decay: float = Field(0.1, ge=0)
    alpha: AlphaConfig = AlphaConfig()
    spike: SpikeConfig = SpikeConfig()
    viscosity_scale: float = Field(1.0, ge=0)
    field_images_every: int = Field(10, ge=1)
    snapshot_every_s: float | None = Field(None, gt=0)   # field snapshots for SR against training time (`pnmp progress`)
    time_budget_s: float | None = Field(None, gt=0)      # stop at the first epoch end past this many training seconds
    accelerator: Literal["auto", "cpu", "gpu", "cuda", "mps", "tpu"] = "auto"   # Lightning's Trainer options
    devices: int | str = 1         # per node: 2, -1 (all), "auto", "0,1", ...
    num_nodes: int = Field(1, ge=1)
    strategy: str = "auto"         # ddp for several devices or nodes
    start_timeout_s: float = Field(30.0, gt=0)   # how long a distributed start waits for all processes to join
    precision: Literal["16-true", "16-mixed", "bf16-true", "bf16-mixed", "32-true", "64-true", "transformer-engine",
                       "transformer-engine-float16", "64", "32", "16", "bf16", 64, 32, 16] = "32-true"
    trainer: FreeForm = {}         # any other lightning.Trainer keyword (e.g. gradient_clip_val)
    seed: Seed = 0

    @field_validator("devices")
    @classmethod
    def _devices(cls, v: int | str) -> int | str:
        if isinstance(v, int) and not (v >= 1 or v == -1):
            raise ValueError("a number of devices is at least 1 (or -1: all of them)")
        return v
