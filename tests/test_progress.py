"""Success rate against training time: field snapshots on the training clock, and the progress stage."""

from __future__ import annotations

import json

import lightning as L
import pytest
import torch
from lightning.pytorch.callbacks import Callback
from mlflow.tracking import MlflowClient
from typer.testing import CliRunner

import pnmp.training.snapshots as snapshots_module
from pnmp_app.cli import app
from pnmp.model.checkpoint import load_time_field
from pnmp.training.callbacks import training_callbacks
from pnmp.training.clock import TrainingClock
from pnmp.training.snapshots import FieldSnapshots
from pnmp.training_config import SpikeConfig


class FakeClock:
    def __init__(self):
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


class OneSecondPerBatch(Callback):
    def __init__(self, clock: FakeClock):
        self.clock = clock

    def on_train_batch_end(self, trainer, pl_module, outputs, batch, batch_idx):
        self.clock.now += 1.0


def test_snapshots_follow_the_training_clock_without_their_own_time(tmp_path, monkeypatch, tiny_training):
    clock = FakeClock()
    real_save = snapshots_module.save_time_field

    def slow_save(*args, **kwargs):             # a real save that takes 100 s on the clock
        real_save(*args, **kwargs)
        clock.now += 100.0

    monkeypatch.setattr(snapshots_module, "save_time_field", slow_save)
    module, data, cfg = tiny_training(5, spike=SpikeConfig(max_retries=0))   # 3 steps: epochs end at 3, 6, ... 15 s
    training_clock = TrainingClock(clock)
    snaps = FieldSnapshots(4.0, tmp_path / "snapshots", {"scene": "t"}, training_clock)
    callbacks = training_callbacks(cfg.alpha, cfg.spike, cfg.batch_size, None, training_clock, snaps)
    assert callbacks[0] is training_clock and callbacks[-1] is snaps   # snapshots after guard, scheduler, metrics
    trainer = L.Trainer(max_epochs=5, accelerator="cpu", logger=False, enable_progress_bar=False,
                        enable_model_summary=False, use_distributed_sampler=False, enable_checkpointing=False,
                        callbacks=[OneSecondPerBatch(clock), *callbacks])
    trainer.fit(module, datamodule=data)

    metas = [load_time_field(p)[1] for p in snaps.saved]
    # due at 4, 8, 12: written at the first epoch end past each, then one at the end of training
    assert [m["train_time_s"] for m in metas] == [6.0, 9.0, 12.0, 15.0]
    assert [m["epochs"] for m in metas] == [2, 3, 4, 5] and metas[-1]["global_step"] == 15
    assert sorted(p.name for p in (tmp_path / "snapshots").iterdir()) == [p.name for p in snaps.saved]
    assert clock.now == 15.0 + 4 * 100.0
    final, _ = load_time_field(snaps.saved[-1])
    for key, value in module.field.state_dict().items():
        assert torch.equal(final.state_dict()[key], value)

    assert training_clock.seconds() == 15.0
    resumed_clock = TrainingClock(clock)
    resumed_clock.load_state_dict(training_clock.state_dict())  # a resumed run continues the clock
    resumed = FieldSnapshots(4.0, tmp_path / "snapshots", {}, resumed_clock)
    resumed.load_state_dict(snaps.state_dict())
    assert resumed_clock.seconds() == 15.0 and resumed.next_due == 16.0


def test_snapshots_are_off_by_default_and_validated():
    from pnmp_app.conf import load_run_config, load_scene_config
    from pnmp.errors import PnmpError

    scene, path = load_scene_config("demo2d")
    assert load_run_config(scene, path, "cpu", "pntfields").train.snapshot_every_s is None
    maze, maze_path = load_scene_config("maze4")
    assert load_run_config(maze, maze_path, "cpu", "pntfields").train.snapshot_every_s == 120
    with pytest.raises(PnmpError, match=r"--set train.snapshot_every_s=0: train.snapshot_every_s: .*greater than 0"):
        load_run_config(scene, path, "cpu", "pntfields", ["train.snapshot_every_s=0"])


def _cli(*args: str) -> None:
    result = CliRunner().invoke(app, list(args))
    assert result.exit_code == 0, result.output


@pytest.mark.slow
def test_progress_evaluates_every_snapshot_on_a_smoke_run(tmp_path):
    common = ["--scene", "maze4", "--preset", "smoke"]
    unfiltered = ["--set", "evaluate.feasible.enabled=false"]   # the query set without a witness: seconds
    result = CliRunner().invoke(app, ["progress", *common])
    assert result.exit_code == 2 and "no field snapshots" in result.output
    stale = tmp_path / "checkpoints" / "maze4" / "pntfields" / "snapshots" / "t9999999.00.pt"
    stale.parent.mkdir(parents=True)
    stale.write_bytes(b"from an earlier run")
    for stage in ("sample", "label"):
        _cli(stage, *common)
    _cli("queries", *common, *unfiltered)
    _cli("train", *common, "--set", "train.snapshot_every_s=0.001")   # a snapshot at every epoch end
    assert not stale.exists()
    files = sorted(stale.parent.glob("*.pt"))
    assert len(files) >= 4                                    # 4 smoke epochs (more after a rollback)
    _cli("progress", *common, *unfiltered)

    progress = json.loads((tmp_path / "metrics" / "maze4" / "pntfields_progress.json").read_text())
    rows = progress["snapshots"]
    assert [r["snapshot"] for r in rows] == [f.name for f in files]
    times = [r["train_time_s"] for r in rows]
    assert all(b > a for a, b in zip(times, times[1:]))
    _, meta = load_time_field(tmp_path / "models" / "maze4" / "pntfields" / "model.pt")
    assert times[-1] <= meta["train_time_s"]
    assert all(r["field_mae"] > 0 for r in rows)
    assert progress["n_queries"] == 8 * 10

    client = MlflowClient()
    run = next(r for r in client.search_runs([client.get_experiment_by_name("maze4").experiment_id])
               if r.data.tags["stage"] == "progress")
    history = client.get_metric_history(run.info.run_id, "success_rate_vs_train_s")
    assert sorted((m.step, m.value) for m in history) == sorted((round(r["train_time_s"]), r["success_rate"]) for r in rows)

    _cli("evaluate", *common, *unfiltered)
    # the last snapshot holds the trained model's weights: its row is what evaluate measures of the model
    last, _ = load_time_field(files[-1])
    model, _ = load_time_field(tmp_path / "models" / "maze4" / "pntfields" / "model.pt")
    assert all(torch.equal(a, b) for a, b in zip(last.state_dict().values(), model.state_dict().values()))
    evaluated = json.loads((tmp_path / "metrics" / "maze4" / "pntfields.json").read_text())
    assert rows[-1]["success_rate"] == evaluated["success_rate"]
    assert rows[-1]["field_mae"] == pytest.approx(evaluated["field_mae"], rel=1e-6)
    assert progress["straight_line_success_rate"] == evaluated["straight_line_success_rate"]
    _cli("compare", *common, "--method", "pntfields")
    picture = tmp_path / "reports" / "maze4" / "sr_vs_train_time.png"
    assert picture.stat().st_size > 1000
    logged = [f.path for f in client.list_artifacts(
        next(r for r in client.search_runs([run.info.experiment_id]) if r.data.tags["stage"] == "compare").info.run_id,
        "comparison")]
    assert "comparison/sr_vs_train_time.png" in logged
