"""Faults of a training's start, with real processes and a real Lightning: Trainer options that Lightning or
the machine refuses (after a training, which they leave as it was and which then resumes), a distributed
start whose other nodes never join (it ends in one line, listening on 127.0.0.1 only), two SIGTERMs during
that wait, and a second signal while the main thread waits inside C code."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

import psutil
import pytest
import torch
from mlflow.tracking import MlflowClient
from typer.testing import CliRunner

from forked_cli import ForkedProcess, ForkServer

from pnmp.training_config import TrainConfig
from pnmp_app.cli import app
from pnmp_app.stop_signals import GRACE_S
from pnmp_app.train import LAST

CHECKPOINTS = Path("checkpoints/wall")
HOPELESS = ("--set", "train.num_nodes=1000")   # 999 nodes that never start


def _cli(*args: str):
    """``pnmp args`` in this process."""
    return CliRunner().invoke(app, list(args))


def _train(scene: Path, *args: str):
    return _cli("train", "--scene", str(scene), "--preset", "smoke", *args)


def _start(server: ForkServer, scene: Path, *sets: str, script: str | None = None) -> ForkedProcess:
    """``pnmp train`` of ``scene`` (smoke preset), or ``script`` with the scene as its argument, in a new process."""
    args = [str(scene)] if script is not None else ["train", "--scene", str(scene), "--preset", "smoke", *sets]
    return server.start(args, script=script, env={**os.environ, "OMP_NUM_THREADS": "1"})


def _listening(proc: ForkedProcess, timeout: float = 60) -> list[str]:
    """The addresses ``proc`` listens on, once it listens on one."""
    deadline = time.time() + timeout
    while True:
        assert proc.poll() is None, proc.communicate()
        addresses = [c.laddr.ip for c in psutil.Process(proc.pid).net_connections("tcp") if c.status == "LISTEN"]
        if addresses:
            return addresses
        assert time.time() < deadline, "the training never listened"
        time.sleep(0.1)


def _finish(proc: ForkedProcess, timeout: float = 60) -> tuple[int, str, str]:
    try:
        out, err = proc.communicate(timeout=timeout)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    return proc.returncode, out, err


def _error_line(err: str) -> str:
    """A stage's stderr, which is one ``error:`` line."""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    return lines[0]


def _statuses() -> list[str]:
    client = MlflowClient(os.environ["MLFLOW_TRACKING_URI"])
    experiment = client.get_experiment_by_name("wall")
    return [r.info.status for r in client.search_runs([experiment.experiment_id], "tags.stage = 'train'")]


def _files(root: Path) -> dict[str, bytes]:
    """The files of the wall scene's last training (checkpoints, snapshots, run-id file; not the lock, which
    each training takes, nor the name of the run a start opened), by path."""
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted((root / CHECKPOINTS).rglob("*"))
            if p.is_file() and p.suffix not in (".lock", ".mlflow_run_started")}


def test_a_refused_option_is_named_before_the_data_is_read(wall_scene, tmp_path):
    result = _train(wall_scene, "--set", "train.trainer.bogus=1")   # no data in this folder
    assert result.exit_code == 2
    assert result.stderr.splitlines() == ["error: train.trainer.bogus: 1: not a keyword of Lightning's Trainer"]
    assert not (tmp_path / "checkpoints").exists()


def test_refused_trainer_options_leave_the_last_training_which_then_resumes(labelled, tmp_path):
    snapshots = ("--set", "train.snapshot_every_s=0.5")
    assert _train(labelled, "--set", "train.epochs=2", *snapshots).exit_code == 0
    before = _files(tmp_path)
    assert {"pntfields/last.ckpt", "pntfields.mlflow_run_id"} <= {str(Path(p).relative_to(CHECKPOINTS)) for p in before}
    assert any("/snapshots/" in p for p in before), before.keys()
    last = tmp_path / CHECKPOINTS / "pntfields" / LAST
    run_id, epoch = (tmp_path / CHECKPOINTS / "pntfields.mlflow_run_id").read_text(), torch.load(last)["epoch"]

    cores = len(os.sched_getaffinity(0))
    refused = [("train.trainer.bogus=1", "train.trainer.bogus"), ("train.devices=many", "train.devices"),
               (f"train.devices={max(64, cores + 1)}", "train.devices")]
    if not torch.cuda.is_available():   # a GPU machine serves these
        refused += [("train.accelerator=cuda", "train.accelerator"), ("train.strategy=fsdp", "train.strategy")]
    for option, key in refused:
        result = _train(labelled, "--set", option, *snapshots)
        value = option.split("=")[1]
        assert result.exit_code == 2, (option, result.stdout, result.stderr)
        lines = result.stderr.splitlines()
        assert len(lines) == 1 and lines[0].startswith(f"error: {key}: ") and value in lines[0], (option, lines)
        assert _files(tmp_path) == before, option

    resumed = _train(labelled, "--resume", "--set", "train.epochs=4", *snapshots)
    assert resumed.exit_code == 0, resumed.stderr
    assert torch.load(last)["epoch"] > epoch
    assert (tmp_path / CHECKPOINTS / "pntfields.mlflow_run_id").read_text() == run_id
    assert _statuses() == ["FINISHED"]


def test_nodes_that_never_join_end_the_start_in_one_line(labelled, tmp_path, fork_server):
    previous = {CHECKPOINTS / "pntfields" / LAST: b"a checkpoint", CHECKPOINTS / "pntfields.mlflow_run_id": b"0" * 32,
                CHECKPOINTS / "pntfields" / "snapshots" / "t0000001.00.pt": b"a snapshot"}   # a training's, as files
    for path, content in previous.items():
        (tmp_path / path).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / path).write_bytes(content)
    proc = _start(fork_server, labelled, *HOPELESS, "--set", "train.start_timeout_s=3")
    assert set(_listening(proc)) == {"127.0.0.1"}   # rank 0's store, while it waits
    waiting = time.time()
    code, _, err = _finish(proc)
    assert code == 2 and time.time() - waiting < 25   # its 3 s, not the default's 30 s (ending a run takes seconds under load)
    assert _error_line(err).startswith("error: train.num_nodes: 1000: 1 of the 1000 processes (1000 nodes x 1) "
                                       "joined within train.start_timeout_s = 3 s; the other nodes never joined")
    assert _statuses() == ["FAILED"]
    assert _files(tmp_path) == {str(path): content for path, content in previous.items()}   # as they were
    # the default gives up in time: a process starts in about 10 s here (start-up, data, run), then waits
    assert TrainConfig.model_fields["start_timeout_s"].default <= 45


def test_two_sigterms_while_the_nodes_do_not_join_end_the_start(labelled, tmp_path, fork_server):
    proc = _start(fork_server, labelled, *HOPELESS)   # the default timeout
    _listening(proc)
    proc.send_signal(signal.SIGTERM)
    proc.send_signal(signal.SIGTERM)   # at once, so that it also arrives before the stage has ended
    stopped = time.time()
    code, _, err = _finish(proc)
    assert code == 128 + signal.SIGTERM and time.time() - stopped < GRACE_S + 3
    assert _error_line(err).startswith("error: stopped by ")
    assert _statuses() == ["FAILED"]


# A stage whose main thread waits inside torch's C++ code, where no Python signal handler runs: torch's own
# rendezvous store, waiting for a worker that never comes.
STUCK = """
import datetime, sys
import torch.distributed as dist
from pnmp_app.context import make_context
from pnmp_app.stop_signals import signals_stop_the_stage
from pnmp_app.tracking import stage_run

with signals_stop_the_stage(), stage_run(make_context(sys.argv[1], "smoke", "pntfields"), "train"):
    print("waiting", flush=True)
    dist.TCPStore("127.0.0.1", 0, 2, True, datetime.timedelta(seconds=60))
"""


@pytest.mark.slow
def test_a_second_signal_ends_a_stage_stuck_in_c_code_with_its_run_failed(wall_scene, fork_server):
    proc = _start(fork_server, wall_scene, script=STUCK)
    assert proc.stdout.readline() == "waiting\n", proc.communicate()
    time.sleep(0.3)
    proc.send_signal(signal.SIGTERM)
    time.sleep(1.0)
    assert proc.poll() is None   # the first signal waits for the C code
    proc.send_signal(signal.SIGTERM)
    second = time.time()
    code, _, err = _finish(proc)
    assert code == 128 + signal.SIGTERM and time.time() - second < GRACE_S + 3
    assert _error_line(err).startswith(f"error: stopped by a second SIGTERM, {GRACE_S:g} s without the stage "
                                       f"ending; the stage's MLflow run is marked FAILED")
    assert _statuses() == ["FAILED"]
