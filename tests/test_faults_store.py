"""Faults of the tracking store through the CLI: `pnmp ui` with no tracking server (refused, or silent) or
a store that cannot be opened, a stage on a read-only store, on a full disk under the store, the artifact
store or the project. Each is one line on stderr naming the server or file, with no traceback anywhere;
MLflow's own output goes to the project's logs/tracking.log, which the line names. The full disks are
small tmpfs mounts (root only: skipped otherwise)."""

from __future__ import annotations

import errno
import os
import re
import socket
import sqlite3
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from mlflow.tracking import MlflowClient
from typer.testing import CliRunner

from conftest import copy_store
from pnmp_app import tracking
from pnmp_app.cli import app
from pnmp_app.mlflow_view import VIEW_TAG, experiment_tags

LOG = Path("logs/tracking.log")
STAGE_OFF = "tracking was off for the rest of this stage, whose outputs on disk are complete"


def _cli(*args: str, **env: str):
    """``pnmp args`` in this process, with ``env`` set."""
    return CliRunner().invoke(app, list(args), env=env)


def _one_line(result) -> str:
    """The one line the command printed on stderr; nothing of a traceback anywhere."""
    assert "Traceback" not in result.stdout + result.stderr, result.stdout + result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    return lines[0]


@pytest.fixture
def no_ui(monkeypatch) -> None:
    """`pnmp ui` must not start a UI."""
    monkeypatch.setattr(subprocess, "call", lambda *args, **kwargs: pytest.fail(f"a UI was started: {args}"))


def test_ui_without_its_tracking_server_is_one_error_line_within_seconds(tmp_path, no_ui, monkeypatch):
    monkeypatch.setattr(tracking, "SERVER_CHECK_S", 1)
    with socket.socket() as closed:   # a port nothing listens on: refused
        closed.bind(("127.0.0.1", 0))
        refused = f"http://127.0.0.1:{closed.getsockname()[1]}"
    with socket.socket() as silent:   # one that takes connections and never answers
        silent.bind(("127.0.0.1", 0))
        silent.listen(1)
        for uri, why in ((refused, "connection refused"), (f"http://127.0.0.1:{silent.getsockname()[1]}", "timed out")):
            t0 = time.monotonic()
            result = _cli("ui", MLFLOW_TRACKING_URI=uri)
            assert time.monotonic() - t0 < 4, f"{uri}: {time.monotonic() - t0:.1f} s"
            assert result.exit_code == 2
            assert _one_line(result) == (f"error: MLflow tracking at {uri} failed (the server does not answer: {why}; "
                                         f"details in {LOG}); no UI started")
            assert f"API request to {uri}" in (tmp_path / LOG).read_text()   # MLflow's own exception


def test_ui_on_a_store_that_cannot_be_opened_is_one_error_line(tmp_path, no_ui):
    (tmp_path / "store.db").mkdir()   # SQLite opens no folder
    uri = f"sqlite:///{tmp_path / 'store.db'}"
    result = _cli("ui", MLFLOW_TRACKING_URI=uri)
    assert result.exit_code == 2
    assert _one_line(result) == f"error: MLflow tracking at {uri} failed (store.db: cannot be opened; details in {LOG}); no UI started"
    assert "sqlite3.OperationalError: unable to open database file" in (tmp_path / LOG).read_text()


def test_ui_on_a_tracking_server_prints_the_servers_links(mlflow_server, no_ui):
    client = MlflowClient(mlflow_server.url)
    wall = client.create_experiment("wall")
    result = _cli("ui", MLFLOW_TRACKING_URI=mlflow_server.url)
    assert result.exit_code == 0 and result.stderr == "", result.output
    assert result.stdout.splitlines() == [
        f"wall: {mlflow_server.url}/#/experiments/{wall}/runs?workflowType=machine_learning&viewStateShareKey=pnmp-headline",
        f"the tracking server serves the UI: {mlflow_server.url}"]
    assert client.get_experiment(wall).tags[VIEW_TAG] == experiment_tags()[VIEW_TAG]


def test_a_stage_on_a_read_only_store_is_one_warning(wall_scene, tmp_path, monkeypatch):
    """SQLite opens the store read-only, as it does a file that the user may not write (chmod 444, which
    root writes anyway): MLflow's SQLAlchemy opens it by ``sqlite3.dbapi2.connect``."""
    real = sqlite3.dbapi2.connect
    monkeypatch.setattr(sqlite3.dbapi2, "connect",
                        lambda database, *args, **kwargs: real(f"{Path(database).as_uri()}?mode=ro", *args,
                                                               **{**kwargs, "uri": True}))
    uri = tracking.tracking_uri()
    result = _cli("sample", "--scene", str(wall_scene), "--preset", "smoke")
    assert result.exit_code == 0
    assert _one_line(result) == f"warning: MLflow tracking at {uri} failed (mlflow.db: read-only; details in {LOG}); {STAGE_OFF}"
    assert "MLflow run:" not in result.stdout
    assert (tmp_path / "data" / "wall" / "pairs.npz").is_file()
    log = (tmp_path / LOG).read_text()
    assert "ERROR mlflow.store.db.utils: SQLAlchemy database error" in log   # MLflow's record, off the terminal
    assert "attempt to write a readonly database" in log


@pytest.fixture
def disk(tmp_path) -> Iterator[Path]:
    """A folder on a tmpfs of 2 MiB of its own, for :func:`fill` to fill (root only, else skipped)."""
    folder = tmp_path / "disk"
    folder.mkdir()
    try:
        mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", str(folder)], capture_output=True)
    except OSError:
        mounted = None
    if mounted is None or mounted.returncode != 0:
        pytest.skip("mounting a tmpfs takes root")
    try:
        yield folder
    finally:   # lazily: the store's open connections let go when the test process ends
        subprocess.run(["umount", "--lazy", str(folder)], check=False)


def fill(disk: Path) -> None:
    """Fill ``disk`` up: a file grows until the disk refuses."""
    fd = os.open(disk / "filler", os.O_WRONLY | os.O_CREAT)
    try:
        while True:
            os.write(fd, bytes(1 << 16))
    except OSError as exc:
        assert exc.errno == errno.ENOSPC, exc
    finally:
        os.close(fd)


def test_a_full_disk_under_the_store_is_one_warning(wall_scene, tmp_path, disk, empty_store, monkeypatch):
    copy_store(empty_store, disk / "mlflow.db")
    uri = f"sqlite:///{disk / 'mlflow.db'}"
    fill(disk)
    result = _cli("sample", "--scene", str(wall_scene), "--preset", "smoke", MLFLOW_TRACKING_URI=uri)
    assert result.exit_code == 0
    assert _one_line(result) == (f"warning: MLflow tracking at {uri} failed (disk/mlflow.db: no space left on device; "
                                 f"details in {LOG}); {STAGE_OFF}")
    assert (tmp_path / "data" / "wall" / "pairs.npz").is_file()
    assert "database or disk is full" in (tmp_path / LOG).read_text()


def test_a_full_disk_under_the_artifact_store_is_one_warning(wall_scene, tmp_path, disk):
    MlflowClient(tracking.tracking_uri()).create_experiment("wall", (disk / "mlartifacts" / "wall").as_uri())
    assert _cli("queries", "--scene", str(wall_scene), "--preset", "smoke").exit_code == 0
    fill(disk)
    result = _cli("baseline", "--scene", str(wall_scene), "--preset", "smoke", "--baseline", "straight_line")
    assert result.exit_code == 0
    line = re.escape(f"warning: MLflow tracking at {tracking.tracking_uri()} failed (") + r"disk/mlartifacts/wall/[\w/]+"
    assert re.fullmatch(line + re.escape(f": no space left on device; details in {LOG}); {STAGE_OFF}"), _one_line(result))
    assert (tmp_path / "metrics" / "wall" / "straight_line.json").is_file()
    log = (tmp_path / LOG).read_text()
    assert "local_artifact_repo.py" in log and "OSError: [Errno 28] No space left on device" in log


def test_a_full_project_disk_is_the_stages_one_error_line(wall_scene, disk, empty_store, monkeypatch):
    """The store on the project's full disk too: tracking fails first, then the stage; the error is the line."""
    copy_store(empty_store, disk / "mlflow.db")
    monkeypatch.chdir(disk)
    sample = ("sample", "--scene", str(wall_scene), "--preset", "smoke")
    assert _cli(*sample, MLFLOW_TRACKING_URI="sqlite:///mlflow.db").exit_code == 0   # the scene's caches written
    (disk / "data" / "wall" / "pairs.npz").unlink()
    fill(disk)
    result = _cli(*sample, MLFLOW_TRACKING_URI="sqlite:///mlflow.db")
    assert result.exit_code == 2
    assert _one_line(result) == "error: data/wall/pairs.npz: No space left on device; nothing half written is left there"
    assert not (disk / "data" / "wall" / "pairs.npz").exists()
