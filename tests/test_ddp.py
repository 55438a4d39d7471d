"""Two-process training (DDP, gloo on the CPU) ends with one model: both ranks take the same steps, roll
back the same epochs and end with the same weights and alpha; rank 0 alone owns the MLflow run and the
files; the exported model plans around the wall. The run is `bellman`'s, whose field goes round the wall in
30 epochs of these steps (P-NTFields' needs about 100): what DDP adds (the sampler, the reduced epoch
loss, the rollbacks' agreement, rank 0's run) does not depend on the method's loss."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import torch
from lightning.pytorch.strategies import DDPStrategy
from mlflow.tracking import MlflowClient

from ddp_train import weights_sha256
from conftest import WALL_SCENE
from pnmp_app import label, plan_one, sample
from pnmp_app.context import make_context
from pnmp_app.tracking import tracking_uri
from pnmp.planning.metrics import check_path
from pnmp.training.agreement import RankAgreement

HELPER = Path(__file__).with_name("ddp_train.py")
DDP = ["train.devices=2", "train.strategy=ddp", "train.accelerator=cpu"]
# 9 steps an epoch on 2 ranks: 5 batches a rank (not a multiple of the world size: the sampler's ceil).
STEPS_PER_RANK = 5
COMMON = ["data.pairs_per_env=20000", "train.steps_per_epoch=9", "train.batch_size=250", "train.lr=3e-3",
          "train.field_images_every=1000"]
EPOCHS = 30
SPIKE_AT = 1   # the epoch whose first try rank 0 spikes
TIMEOUT_S = 300   # a run takes 20-40 s here; a rank left waiting would hang for gloo's 30 minutes
# The wall at the paper's d_min = d_max / 10 (checked: it passes the sufficient condition).
PAPER_WALL_SCENE = WALL_SCENE.replace("d_max: 0.1\n", "d_max: 0.1\nd_min: 0.01\n")
LAUNCHER_VARIABLES = ("RANK", "LOCAL_RANK", "NODE_RANK", "GROUP_RANK", "WORLD_SIZE", "MASTER_ADDR",
                      "MASTER_PORT", "PNMP_MLFLOW_RUN_ID")


def _train_ddp(scene: Path, method: str, sets: list[str], out: Path, spike_at: int | None) -> str:
    """Run the helper (rank 0, which launches rank 1) in a session of its own; its output."""
    cmd = [sys.executable, str(HELPER), str(scene), method, str(out),
           *(["--spike-at", str(spike_at)] if spike_at is not None else []), *[a for s in sets for a in ("--set", s)]]
    env = {k: v for k, v in os.environ.items() if k not in LAUNCHER_VARIABLES}
    env["OMP_NUM_THREADS"] = "1"   # one thread a rank: two ranks on two cores, and the same sums anywhere
    log = out.with_suffix(".log")
    with log.open("w") as f:
        proc = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, env=env, start_new_session=True)
        try:
            rc = proc.wait(timeout=TIMEOUT_S)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)   # rank 0 and the rank it launched
            proc.wait()
            pytest.fail(f"DDP training still running after {TIMEOUT_S} s:\n{log.read_text()[-4000:]}")
    text = log.read_text()
    assert rc == 0, text[-4000:]
    return text


@pytest.mark.slow
def test_two_ranks_end_with_one_model_that_plans(tmp_path):
    wall_scene = tmp_path / "wall.yaml"
    wall_scene.write_text(PAPER_WALL_SCENE)
    # a roadmap of 1024 nodes: each rank builds its own, the same (seeded), in a second
    method, sets, epochs = "bellman", [*COMMON, f"train.epochs={EPOCHS}", "method.roadmap_nodes=1024", *DDP], EPOCHS
    ctx = make_context(str(wall_scene), "smoke", method, sets, root=tmp_path)
    sample.run(ctx)
    label.run(ctx)
    out = tmp_path / "ranks"
    log = _train_ddp(wall_scene, method, sets, out, SPIKE_AT)

    # Both ranks took the same steps, decided the same at every epoch end and ended with the same model.
    zero, one = (json.loads((out / f"rank{r}.json").read_text()) for r in (0, 1))
    assert (zero["rank"], one["rank"], zero["world_size"]) == (0, 1, 2)
    for key in ("epochs", "weights_sha256", "alpha", "rollbacks", "epochs_done", "global_step", "current_epoch"):
        assert zero[key] == one[key], key
    assert zero["epochs_done"] == epochs
    assert zero["current_epoch"] == epochs + zero["rollbacks"]         # each rollback added an epoch
    assert zero["global_step"] == STEPS_PER_RANK * zero["current_epoch"]
    # both rejected the spiked epoch and retried it at the same alpha
    before, spiked, retry = zero["epochs"][SPIKE_AT - 1 : SPIKE_AT + 2]
    assert spiked["rejected"] and spiked["loss"] > 20 * before["loss"], zero["epochs"][:4]
    assert not before["rejected"] and retry["alpha"] == spiked["alpha"]
    assert zero["rollbacks"] >= 1
    # RankAgreement saw the same on both ranks: no spread, the same weight sums.
    for record in (zero, one):
        assert set(record["spreads"].values()) == {0.0}, record["spreads"]
        assert [r["weight_sum"] for r in record["per_rank"]] == [zero["per_rank"][0]["weight_sum"]] * 2
    assert "ranks ended training with different" not in log

    # Rank 0 alone owns the run: one train run, named in the run-id file, with the metrics.
    client = MlflowClient(tracking_uri())
    experiment = client.get_experiment_by_name("wall").experiment_id
    runs = client.search_runs([experiment], "tags.stage = 'train'")
    assert len(runs) == 1, [r.info.run_name for r in runs]
    run = runs[0]
    assert run.info.status == "FINISHED" and run.info.run_name == f"{method}/train"
    assert (tmp_path / "checkpoints" / "wall" / f"{method}.mlflow_run_id").read_text() == run.info.run_id
    assert run.data.metrics["train/rank_weight_spread"] == 0 and run.data.metrics["train/rank_alpha_spread"] == 0
    rollbacks = client.get_metric_history(run.info.run_id, "train/rollbacks")
    assert max(m.value for m in rollbacks) == zero["rollbacks"]

    # The model file is that model, and it plans the query whose straight line hits the wall.
    payload = torch.load(ctx.model_file, weights_only=True)
    assert payload["meta"]["run_id"] == run.info.run_id
    assert weights_sha256(payload["state_dict"]) == zero["weights_sha256"]
    start, goal = np.array([-0.3, -0.2]), np.array([0.3, -0.2])
    assert not check_path(ctx.scene, 0, np.stack([start, goal]), start, goal).success
    result = plan_one.run(ctx, start.tolist(), goal.tolist(), 0, None)
    assert result["success"], result["reason"]
    assert np.array(result["path"])[:, 1].max() > 0.0       # through the door


def test_rank_agreement_reports_what_differs(tiny_training):
    """As rank 1 of two (rank 0's weights and row given): one weight 0.25 off, alpha 0.25 off, one
    rollback more; the same epochs and steps."""
    module, _, _ = tiny_training(1)
    agreement = RankAgreement(SimpleNamespace(rollbacks=3), SimpleNamespace(epochs_done=4))
    rank0_weights = [t.clone() for t in agreement.weights(module)]
    rank0_row = torch.tensor([0.0, 0.5, 2.0, 4.0, 30.0, sum(t.double().sum().item() for t in rank0_weights)],
                             dtype=torch.float64)

    class RankOneOfTwo(DDPStrategy):
        def broadcast(self, obj, src=0):
            return rank0_weights

        def all_gather(self, tensor, group=None, sync_grads=False):
            return torch.stack([rank0_row, tensor])

    trainer = SimpleNamespace(world_size=1, strategy=RankOneOfTwo(), current_epoch=7, global_step=30, logger=None)
    agreement.on_train_end(trainer, module)
    assert agreement.spreads == {}            # one process: nothing to compare

    with torch.no_grad():
        module.field.generator_out.bias.add_(0.25)
    module.alpha = 0.75
    trainer.world_size = 2
    with pytest.warns(UserWarning, match="different models"):
        agreement.on_train_end(trainer, module)
    spreads = agreement.spreads
    assert spreads.pop("train/rank_weight_spread") == pytest.approx(0.25, abs=1e-6)
    assert spreads == {"train/rank_alpha_spread": 0.25, "train/rank_rollbacks_spread": 1.0,
                       "train/rank_epochs_done_spread": 0.0, "train/rank_global_step_spread": 0.0}
    assert agreement.per_rank[0]["weight_drift"] == 0 and agreement.per_rank[1]["weight_drift"] > 0.2
    assert module.epoch_metrics["train/rank_alpha_spread"] == 0.25
