"""Faults of tracking and concurrency, with real processes: the MLflow server stopped mid-training, a
second training of one scene and method while the first runs, processes creating a fresh SQLite store at once, a training
stopped by SIGTERM and one killed by SIGKILL, unwritable outputs and a broken store."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

import pytest
from mlflow.tracking import MlflowClient
from typer.testing import CliRunner

from forked_cli import ForkedProcess, ForkServer

from pnmp.model.checkpoint import load_time_field
from pnmp_app import train  # noqa: F401  the stage's imports made here: a second training meets the lock at once
from pnmp_app.cli import app

LONG = ("--set", "train.epochs=10000", "--set", "train.time_budget_s=5")   # ends on its time budget


def _cli(*args: str) -> "CliRunner.invoke":
    """``pnmp args`` in this process."""
    return CliRunner().invoke(app, list(args))


def _start(server: ForkServer, command: str, scene: Path, *sets: str, cwd: Path | None = None,
           **env: str) -> ForkedProcess:
    """``pnmp <command>`` of ``scene`` (smoke preset) in a new process."""
    return server.start([command, "--scene", str(scene), "--preset", "smoke", *sets], cwd=cwd,
                        env={**os.environ, "OMP_NUM_THREADS": "1", **env})


def _wait_for_epoch(root: Path, proc: ForkedProcess, old_run: str = "", timeout: float = 60) -> None:
    """Until ``proc``'s training has recorded a run other than ``old_run`` and written a checkpoint."""
    deadline = time.time() + timeout
    while not (_run_id(root) not in ("", old_run) and (root / LAST_CKPT).is_file()):
        assert proc.poll() is None, proc.communicate()
        assert time.time() < deadline, "no checkpoint of a new run"
        time.sleep(0.1)


def _finish(proc: ForkedProcess) -> tuple[int, str, str]:
    out, err = proc.communicate(timeout=120)
    return proc.returncode, out, err


def _run_id(root: Path) -> str:
    """The run that the last training of the wall scene's pntfields recorded, "" when none."""
    path = root / "checkpoints" / "wall" / "pntfields.mlflow_run_id"
    return path.read_text().strip() if path.is_file() else ""


def _status(run_id: str) -> str:
    return MlflowClient(os.environ["MLFLOW_TRACKING_URI"]).get_run(run_id).info.status


LAST_CKPT = Path("checkpoints/wall/pntfields/last.ckpt")


def test_server_stopped_mid_training_costs_seconds_and_keeps_the_model(labelled, tmp_path, mlflow_server, fork_server):
    """Decided: the command exits 0 with one warning line; the model is written and loads."""
    proc = _start(fork_server, "train", labelled, *LONG, cwd=tmp_path, MLFLOW_TRACKING_URI=mlflow_server.url)
    _wait_for_epoch(tmp_path, proc)   # an epoch logged to the server
    mlflow_server.stop()
    died = time.time()
    code, out, err = _finish(proc)
    after = time.time() - died
    assert code == 0, err
    assert after < 30, f"{after:.0f} s after the server died"
    assert "Traceback" not in err
    warnings = [line for line in err.splitlines() if "MLflow" in line]
    assert len(warnings) == 1 and warnings[0].startswith("warning: MLflow tracking at"), err
    field, meta = load_time_field(tmp_path / "models" / "wall" / "pntfields" / "model.pt")
    assert field.dim == 2 and meta["run_id"] == _run_id(tmp_path)


@pytest.mark.slow
def test_a_second_training_of_one_scene_and_method_stops_at_the_lock(labelled, tmp_path, fork_server):
    fresh = {"MLFLOW_TRACKING_URI": f"sqlite:///{tmp_path / 'fresh.db'}"}
    winner = _start(fork_server, "train", labelled, *LONG, cwd=tmp_path, **fresh)
    _wait_for_epoch(tmp_path, winner)   # it holds the lock: the second one, in this process, meets it
    loser = CliRunner().invoke(app, ["train", "--scene", str(labelled), "--preset", "smoke", *LONG], env=fresh)
    code, _, err = _finish(winner)
    assert code == 0, err
    lock = tmp_path / "checkpoints" / "wall" / "pntfields.lock"
    assert loser.exit_code == 2 and loser.stderr.strip().splitlines() == [
        f"error: {lock.relative_to(tmp_path)}: wall/pntfields is in use by another run (pid {winner.pid}); wait "
        "for it to end or stop it"], loser.stderr
    assert (tmp_path / "models" / "wall" / "pntfields" / "model.pt").is_file()


@pytest.mark.slow
def test_processes_creating_a_fresh_store_at_once(wall_scene, tmp_path, fork_server):
    uri = f"sqlite:///{tmp_path / 'fresh.db'}"
    roots = [tmp_path / f"root{i}" for i in range(2)]
    for root in roots:
        root.mkdir()
    procs = [_start(fork_server, "sample", wall_scene, cwd=root, MLFLOW_TRACKING_URI=uri) for root in roots]
    for code, _, err in map(_finish, procs):
        assert code == 0 and "Traceback" not in err and "already exists" not in err, err
        assert "Updating database tables" not in err
    client = MlflowClient(uri)
    runs = client.search_runs([client.get_experiment_by_name("wall").experiment_id])
    assert sorted(r.info.status for r in runs) == ["FINISHED"] * 2


@pytest.mark.slow
def test_a_stopped_training_ends_failed_and_a_killed_one_is_failed_at_the_next_start(labelled, tmp_path, fork_server):
    proc = _start(fork_server, "train", labelled, *LONG, cwd=tmp_path)
    _wait_for_epoch(tmp_path, proc)
    proc.send_signal(signal.SIGTERM)
    code, _, err = _finish(proc)
    assert code == 128 + signal.SIGTERM and "Traceback" not in err, err
    assert err.strip().splitlines()[-1].startswith("error: stopped by SIGTERM"), err
    stopped = _run_id(tmp_path)
    assert _status(stopped) == "FAILED"

    proc = _start(fork_server, "train", labelled, *LONG, cwd=tmp_path)
    _wait_for_epoch(tmp_path, proc, old_run=stopped)
    proc.kill()
    proc.wait()
    killed = _run_id(tmp_path)
    assert _status(killed) == "RUNNING"

    result = _cli("train", "--scene", str(labelled), "--preset", "smoke", "--set", "train.epochs=1")
    assert result.exit_code == 0, result.stderr
    assert f"note: MLflow run {killed} of an earlier training was left RUNNING" in result.stdout
    finished = _run_id(tmp_path)
    assert _status(killed) == "FAILED" and _status(finished) == "FINISHED"

    # killed in its first epoch, before any checkpoint: the run-id file still names the finished run
    proc = _start(fork_server, "train", labelled, "--set", "train.steps_per_epoch=1000000", cwd=tmp_path)
    started = tmp_path / "checkpoints" / "wall" / "pntfields.mlflow_run_started"
    deadline = time.time() + 60
    while not (started.is_file() and started.read_text().strip() != finished):
        assert proc.poll() is None and time.time() < deadline, proc.communicate()
        time.sleep(0.1)
    proc.kill()
    proc.wait()
    early = started.read_text().strip()
    assert _run_id(tmp_path) == finished and _status(early) == "RUNNING"
    result = _cli("train", "--scene", str(labelled), "--preset", "smoke", "--set", "train.epochs=1")
    assert result.exit_code == 0, result.stderr
    assert f"note: MLflow run {early} of an earlier training was left RUNNING" in result.stdout
    assert _status(early) == "FAILED"


def test_an_unwritable_model_folder_stops_training_before_it_starts(labelled, tmp_path):
    (tmp_path / "models").mkdir()
    (tmp_path / "models" / "wall").write_text("a file where the folder goes")
    result = _cli("train", "--scene", str(labelled), "--preset", "smoke")
    assert result.exit_code == 2
    assert result.stderr.strip().splitlines() == [
        "error: models/wall/pntfields: cannot write there (Not a directory); nothing was trained"]
    assert not (tmp_path / "checkpoints" / "wall" / "pntfields").exists()


def test_a_broken_store_is_one_warning(wall_scene, tmp_path, monkeypatch):
    (tmp_path / "broken.db").mkdir()   # SQLite cannot open a folder (a read-only file fails alike, except for root)
    monkeypatch.setenv("MLFLOW_TRACKING_URI", f"sqlite:///{tmp_path / 'broken.db'}")
    result = _cli("sample", "--scene", str(wall_scene), "--preset", "smoke")
    assert result.exit_code == 0
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("warning: MLflow tracking at sqlite:///"), result.stderr
    assert (tmp_path / "data" / "wall" / "pairs.npz").is_file()
