"""Shared fixtures: an isolated MLflow store and output root per test, a tiny 2-D scene file, a tiny training
run and a real MLflow server."""

from __future__ import annotations

import contextlib
import os
import re
import shutil
import socket
import sqlite3
import subprocess
import sys
import tempfile
import time
import urllib.request
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest

# One thread per test worker (pytest runs two, see pyproject.toml) and per process a test starts.
for _var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
# MLflow's level as the CLI sets it (pnmp_app.tracking), whichever imports MLflow first: its INFO records
# of a fresh store, made in the repo's folder (empty_store), would go to the repo's logs/tracking.log.
os.environ.setdefault("MLFLOW_LOGGING_LEVEL", "WARNING")


def pytest_configure(config) -> None:
    """The test process's own torch threads too (the variables above reach the processes a test starts)."""
    import torch

    torch.set_num_threads(int(os.environ["OMP_NUM_THREADS"]))


def kernels_compiled_since_their_sources() -> bool:
    """Whether every module of pnmp with cached numba kernels (a decorator with ``cache=True``) has one
    compiled since its source last changed (an index file in its ``__pycache__`` newer than it)."""
    for source in (Path(__file__).resolve().parent.parent / "pnmp").rglob("*.py"):
        if re.search(r"^@.*cache=True", source.read_text(), re.M):
            indexes = [i.stat().st_mtime for i in (source.parent / "__pycache__").glob(f"{source.stem}.*.nbi")]
            if not indexes or max(indexes) < source.stat().st_mtime:
                return False
    return True


def pytest_sessionstart(session) -> None:
    """In the controlling process (xdist's, or the only one): numba's kernels compiled in the background
    (``compile_kernels.py``) while the workers start, for every test process to load, unless they are
    compiled already; the file it writes when it ends is ``config.kernels_ended``."""
    if not hasattr(session.config, "workerinput") and not kernels_compiled_since_their_sources():
        session.config.kernels_ended = Path(tempfile.mkdtemp(prefix="pnmp-kernels-")) / "ended"
        session.config.kernels_log = tempfile.TemporaryFile()   # Popen keeps no handle on a file it is given
        session.config.kernels = subprocess.Popen([sys.executable, str(Path(__file__).with_name("compile_kernels.py")),
                                                   str(session.config.kernels_ended)],
                                                  stdout=subprocess.DEVNULL, stderr=session.config.kernels_log)


@pytest.hookimpl(optionalhook=True)
def pytest_configure_node(node) -> None:
    """xdist: each worker learns where the background compile says it ended."""
    ended = getattr(node.config, "kernels_ended", None)
    node.workerinput["kernels_ended"] = str(ended) if ended else ""


def pytest_sessionfinish(session) -> None:
    """Its error if it failed (the tests compile what they need themselves then); stopped if a short session
    ends before it does (numba writes each cached kernel whole, by a rename)."""
    kernels = getattr(session.config, "kernels", None)
    if kernels is not None and kernels.poll() is None:
        kernels.terminate()
        kernels.wait()
    elif kernels is not None and kernels.returncode != 0:
        session.config.kernels_log.seek(0)
        error = session.config.kernels_log.read().decode()[-2000:]
        print(f"\ntests/compile_kernels.py failed:\n{error}", file=sys.stderr)
    if kernels is not None:
        shutil.rmtree(session.config.kernels_ended.parent, ignore_errors=True)


@pytest.fixture(scope="session")
def compiled_kernels(pytestconfig) -> None:
    """Once the session's background compile has ended (at most 5 minutes), for a test that copies the
    package's compiled kernels or starts many processes that would each compile them."""
    ended = (getattr(pytestconfig, "workerinput", {}).get("kernels_ended")   # an xdist worker's, or the session's
             or getattr(pytestconfig, "kernels_ended", None))
    deadline = time.monotonic() + 300
    while ended and not Path(ended).exists() and time.monotonic() < deadline:
        time.sleep(0.5)


@pytest.fixture(scope="session")
def fork_server(compiled_kernels):
    """This worker's :class:`forked_cli.ForkServer`: stage processes forked from one that has imported the
    stages, once the kernels are compiled (so that no child compiles them; its tests run after the long
    ones, when they are)."""
    from forked_cli import ForkServer

    server = ForkServer()
    yield server
    server.close()


# a test that asks for one of these trains a model (or starts a real MLflow server or stage processes,
# seconds before it begins)
SLOW_FIXTURES = {"tiny_training", "trained", "labelled", "mlflow_server", "fork_server"}


@pytest.hookimpl(wrapper=True)   # around every other implementation, ``-m`` and ``-k``'s deselection among them
def pytest_collection_modifyitems(config, items):
    """Every test that trains (it asks for a fixture of :data:`SLOW_FIXTURES`, or is marked) is slow, out
    of the quick loop (``-m "not slow"``). Then, over the tests selected, the order made for xdist's
    ``worksteal``, which hands each of the N workers one contiguous 1/N of the list and lets an idle one
    steal from the end of another's: the ``long`` tests, then the other slow ones, are dealt round-robin to
    the N parts, then the tests of the fork server (they start once the session's kernel compile has
    ended, which it has by then: a forked child would compile what it needs itself, or the server wait for
    it), and the rest fill the parts up in file order (a module's tests stay together, its fixtures made
    once). Each worker starts on its share of the long tests and the short ones fill in and end the
    session, so that the workers end close together; a worker holds the test after the running one, so two
    long tests dealt to one worker in a row could not be stolen apart."""
    for item in items:
        if SLOW_FIXTURES & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.slow)
    yield
    workers = getattr(config, "workerinput", {}).get("workercount", 1)   # each xdist worker orders its own list
    rank = {item.nodeid: _share(item) for item in items}
    dealt = sorted((item for item in items if rank[item.nodeid] < 2), key=lambda item: rank[item.nodeid])
    rest = iter([item for item in items if rank[item.nodeid] == 2])
    forked = [item for item in items if rank[item.nodeid] == 3]
    parts = [dealt[k::workers] + forked[k::workers] for k in range(workers)]
    sizes = [len(items) // workers] * (workers - 1) + [len(items) - len(items) // workers * (workers - 1)]
    for part, size in zip(parts, sizes):   # the parts as worksteal splits the list: n // N each, the rest last
        part += [item for _, item in zip(range(size - len(part)), rest)]
    items[:] = [item for part in parts for item in part] + list(rest)


def _share(item) -> int:
    """Where a test goes in a worker's share: 0 long, 1 slow, 3 the fork server's, 2 the rest."""
    if "fork_server" in getattr(item, "fixturenames", ()):
        return 3
    return 0 if item.get_closest_marker("long") else 1 if item.get_closest_marker("slow") else 2


REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def empty_store(tmp_path_factory) -> Path:
    """An SQLite MLflow store with MLflow's tables and no runs, made by MLflow once per test process:
    creating the tables of a fresh store (MLflow's schema migrations) costs seconds, copying them does not."""
    from mlflow.tracking import MlflowClient

    db = tmp_path_factory.mktemp("empty-store") / "mlflow.db"
    MlflowClient(f"sqlite:///{db}").search_experiments()
    return db


def copy_store(empty: Path, db: Path) -> None:
    """A copy of the empty store at ``db``, its Default experiment's artifacts beside it."""
    shutil.copy(empty, db)
    with contextlib.closing(sqlite3.connect(db)) as store, store:
        store.execute("UPDATE experiments SET artifact_location = ? WHERE experiment_id = 0",
                      (str(db.parent / "mlruns" / "0"),))


@pytest.fixture(autouse=True)
def isolated_tracking(tmp_path, monkeypatch, empty_store):
    """Each test gets its own SQLite MLflow store (a copy of the empty one) and runs in its own directory
    (with the repo's conf)."""
    copy_store(empty_store, tmp_path / "mlflow.db")
    monkeypatch.setenv("MLFLOW_TRACKING_URI", f"sqlite:///{tmp_path / 'mlflow.db'}")
    monkeypatch.setenv("PNMP_CONF_DIR", str(REPO / "conf"))
    monkeypatch.chdir(tmp_path)
    return tmp_path


# A goal room at (0.3, 0.3) walled in on all four sides (its inside, |x - 0.3| and |y - 0.3| < 0.13, has
# clearance): no planner may reach it from outside; a wall with a door elsewhere.
ENCLOSED = """\
name: enclosed
dim: 2
d_max: 0.1
obstacles:
  - {type: box, center: [0.0, -0.25], size: [0.12, 0.5]}
  - {type: box, center: [0.3, 0.15], size: [0.3, 0.04]}
  - {type: box, center: [0.3, 0.45], size: [0.3, 0.04]}
  - {type: box, center: [0.15, 0.3], size: [0.04, 0.34]}
  - {type: box, center: [0.45, 0.3], size: [0.04, 0.34]}
"""

WALL_SCENE = """\
name: wall
dim: 2
d_max: 0.1
obstacles:
  - {type: box, center: [0.0, -0.25], size: [0.12, 0.5]}   # a wall with a door at the top (y > 0)
planner: {beta: 0.03, d_g: 0.05, max_iters: 300}
"""


def _tiny_training(epochs: int, **train):
    """A 2-D field of 8 Fourier features on 512 random labelled pairs, 3 steps of 64 per epoch:
    (module, data module, train config), with ``train`` overriding the train config."""
    import numpy as np

    from pnmp.data.datamodule import PairDataModule
    from pnmp.methods.pntfields import PNTFields
    from pnmp.model.model_config import ModelConfig
    from pnmp.model.network import TimeField
    from pnmp.training.module import TimeFieldModule
    from pnmp.training_config import AlphaConfig, TrainConfig

    rng = np.random.default_rng(0)
    n = 512
    arrays = {"starts": rng.uniform(-0.5, 0.5, (n, 2)).astype(np.float32),
              "goals": rng.uniform(-0.5, 0.5, (n, 2)).astype(np.float32),
              "env": np.zeros(n, np.int64),
              "speed_start": rng.uniform(0.1, 1, n).astype(np.float32),
              "speed_goal": rng.uniform(0.1, 1, n).astype(np.float32)}
    cfg = TrainConfig(**{"epochs": epochs, "steps_per_epoch": 3, "batch_size": 64, "lr_decay_fraction": 0,
                         "alpha": AlphaConfig(period_epochs=2), **train})
    field = TimeField(2, 1, ModelConfig(fourier_features=8, encoder_width=16, encoder_blocks=1, generator_blocks=1))
    module = TimeFieldModule(field, PNTFields(PNTFields.Config(name="t", type="pntfields"), cfg, None), cfg)
    return module, PairDataModule(arrays, cfg.batch_size, cfg.steps_per_epoch, 0), cfg


@pytest.fixture
def labelled(wall_scene) -> Path:
    """The wall scene with its pairs sampled and labelled (smoke preset), in the test's folder."""
    from typer.testing import CliRunner

    from pnmp_app.cli import app

    for stage in ("sample", "label"):
        result = CliRunner().invoke(app, [stage, "--scene", str(wall_scene), "--preset", "smoke"])
        assert result.exit_code == 0, result.stderr
    return wall_scene


@pytest.fixture
def tiny_training():
    """The factory :func:`_tiny_training` of a tiny training run."""
    return _tiny_training


@pytest.fixture
def wall_scene(tmp_path) -> Path:
    path = tmp_path / "wall.yaml"
    path.write_text(WALL_SCENE)
    return path


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@dataclass
class MlflowServer:
    url: str
    process: subprocess.Popen

    def stop(self) -> None:
        if self.process.poll() is None:
            self.process.terminate()
            self.process.wait(timeout=30)


@pytest.fixture
def mlflow_server(tmp_path, empty_store) -> Iterator[MlflowServer]:
    """``mlflow server`` on a free port of 127.0.0.1 with its own SQLite store and artifact folder, stopped at the end."""
    copy_store(empty_store, tmp_path / "server.db")
    port = _free_port()
    proc = subprocess.Popen(
        [sys.executable, "-m", "mlflow", "server", "--host", "127.0.0.1", "--port", str(port), "--workers", "1",
         "--backend-store-uri", f"sqlite:///{tmp_path / 'server.db'}",
         "--artifacts-destination", str(tmp_path / "server-artifacts")],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        # no job runner: it starts several huey consumer processes that the tracking tests never use
        env={**os.environ, "MLFLOW_DISABLE_TELEMETRY": "true", "MLFLOW_SERVER_ENABLE_JOB_EXECUTION": "false"},
    )
    server = MlflowServer(f"http://127.0.0.1:{port}", proc)
    try:
        deadline = time.time() + 90
        while True:
            try:
                urllib.request.urlopen(f"{server.url}/health", timeout=2)
                break
            except OSError:
                if time.time() > deadline or proc.poll() is not None:
                    raise RuntimeError("mlflow server did not start") from None
                time.sleep(0.5)
        yield server
    finally:
        server.stop()


def assert_jet_matches_autograd(field, xs, xg, env, laplacian_atol: float = 1e-9):
    """The field's forward-mode value, gradient and Laplacians (order 2) against autograd's, in float64;
    the Laplacians not trivially small (a missing second-order term would show). Returns autograd's tau."""
    import torch

    from pnmp.model.reference import autograd_tau_derivatives

    j = field.tau_jet(xs, xg, env, order=2)
    tau, grad, lap = (t.detach() for t in autograd_tau_derivatives(field, xs, xg, env))
    torch.testing.assert_close(j.v[:, 0], tau, rtol=1e-10, atol=1e-12)
    torch.testing.assert_close(j.g[:, :, 0], grad, rtol=1e-8, atol=1e-10)
    torch.testing.assert_close(j.l[:, :, 0], lap, rtol=1e-7, atol=laplacian_atol)
    assert lap.abs().max() > 1e-3
    return tau

