"""Faults on the file side: kill -9 of training (past ``train.epochs`` after rollbacks), ``sample`` and
``evaluate``; corrupt, foreign and hostile data, model and checkpoint files through the CLI (exit 2, one
line, no traceback); a training that ends not finite keeps the old model; a failed resume leaves the old
run FINISHED. One smoke project (sampled, labelled, trained) is made once and copied into each test."""

from __future__ import annotations

import json
import os
import pickle
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import torch
from typer.testing import CliRunner

from conftest import WALL_SCENE, copy_store
from forked_cli import ForkedProcess, ForkServer
from pnmp_app import label, sample, train
from pnmp_app.cli import app
from pnmp_app.context import make_context
from pnmp_app.locks import waiting_lock

CKPT = Path("checkpoints/wall/pntfields/last.ckpt")
MODEL = Path("models/wall/pntfields/model.pt")
PAIRS, LABELS = Path("data/wall/pairs.npz"), Path("data/wall/labels.npz")
DEAD_PID = 999_999_999   # above any pid_max: a writer that is gone


def cli(*args: str) -> subprocess.CompletedProcess:
    """``pnmp args`` in this process (the next run after a killed one needs no process of its own)."""
    result = CliRunner().invoke(app, list(args))
    return subprocess.CompletedProcess(args, result.exit_code, result.stdout, result.stderr)


def start(*args: str, server: ForkServer | None = None) -> subprocess.Popen | ForkedProcess:
    """``pnmp args`` in a new process: forked by ``server``, or a fresh interpreter (whose imports take the
    first seconds of its life)."""
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    if server is not None:
        return server.start(list(args), env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return subprocess.Popen([sys.executable, "-m", "pnmp_app.cli", *args], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, env=env)


def kill_when(proc: subprocess.Popen | ForkedProcess, ready, timeout: float = 120, after: float = 0.0) -> None:
    """kill -9 ``proc`` ``after`` seconds once ``ready()`` holds; fail if it ends first."""
    t0 = time.monotonic()
    while not ready():
        assert proc.poll() is None, "the process ended before the kill"
        assert time.monotonic() - t0 < timeout, "never ready"
        time.sleep(0.005)
    time.sleep(after)
    proc.send_signal(signal.SIGKILL)
    proc.wait()


def checkpoint_epoch(path: Path) -> int:
    """The epoch index that the checkpoint at ``path`` holds, -1 while there is none (Lightning renames a
    complete file into place)."""
    return torch.load(path, weights_only=False)["epoch"] if path.is_file() else -1


def temps(folder: Path) -> list[Path]:
    return sorted(folder.rglob(".*.tmp"))


def run_status(tmp_path: Path) -> str:
    from mlflow.tracking import MlflowClient

    run_id = Path("checkpoints/wall/pntfields.mlflow_run_id").read_text().strip()
    return MlflowClient(f"sqlite:///{tmp_path / 'mlflow.db'}").get_run(run_id).info.status


@pytest.fixture(scope="session")
def trained(tmp_path_factory, worker_id, empty_store) -> Path:
    """A folder with the wall scene sampled, labelled and trained with the smoke preset (its own store),
    made once per test session: the first test process to ask makes it, under a lock, the others wait."""
    shared = tmp_path_factory.getbasetemp() if worker_id == "master" else tmp_path_factory.getbasetemp().parent
    root = shared / "faults-trained"
    with waiting_lock(shared / "faults-trained.lock"):
        if not (root / "made").is_file():
            shutil.rmtree(root, ignore_errors=True)   # what a failed attempt left
            root.mkdir()
            copy_store(empty_store, root / "mlflow.db")
            (root / "wall.yaml").write_text(WALL_SCENE)
            with pytest.MonkeyPatch.context() as patch:
                patch.setenv("MLFLOW_TRACKING_URI", f"sqlite:///{root / 'mlflow.db'}")
                patch.chdir(root)
                ctx = make_context("wall.yaml", "smoke", "pntfields", [], root=root)
                for stage in (sample, label, train):
                    stage.run(ctx)
            (root / "made").touch()
    return root


@pytest.fixture
def project(trained, tmp_path, wall_scene) -> Path:
    """This test's copy of the trained project (data, model, checkpoints, MLflow store)."""
    for name in ("data", "models", "checkpoints", "mlartifacts"):
        shutil.copytree(trained / name, tmp_path / name)
    shutil.copy(trained / "mlflow.db", tmp_path / "mlflow.db")
    return tmp_path


def good(path: Path) -> dict[str, np.ndarray]:
    with np.load(path) as f:
        return {k: f[k] for k in f.files}


def npz_variant(path: Path, drop: str | None = None, meta: dict | None = None, **arrays: np.ndarray) -> bytes:
    """The bytes of ``path``'s npz with ``arrays`` replaced, ``drop`` removed and ``meta`` keys changed."""
    from pnmp.atomic import write_npz

    data = good(path)
    data.update(arrays)
    data.pop(drop, None)
    if meta:
        data["meta"] = np.array([json.dumps({**json.loads(str(data["meta"].item())), **meta})])
    out = path.with_name("variant.npz")
    write_npz(out, **data)
    return out.read_bytes()


def huge_header(path: Path) -> bytes:
    """``path``'s npz whose ``starts`` header declares 10^12 pairs (the data stays small)."""
    import zipfile

    out = path.with_name("huge.npz")
    with zipfile.ZipFile(path) as src, zipfile.ZipFile(out, "w") as dst:
        for name in src.namelist():
            data = src.read(name)
            if name == "starts.npy":
                data = data.replace(b"(2000, 2)", b"(1000000000000, 2)")
            dst.writestr(name, data)
    return out.read_bytes()


def hostile_pickle(marker: Path) -> bytes:
    class Payload:
        def __reduce__(self):
            return (os.system, (f"touch {marker}",))

    return pickle.dumps(Payload())


def ckpt_with(**changes) -> bytes:
    """The checkpoint's bytes with top-level keys or the recorded identity changed."""
    ckpt = torch.load(CKPT, weights_only=True)
    if "identity" in changes:
        ckpt["callbacks"]["CheckpointIdentity"].update(changes.pop("identity"))
    ckpt.update(changes)
    for key in [k for k, v in changes.items() if v is None]:
        del ckpt[key]
    out = CKPT.with_name("variant.ckpt")
    torch.save(ckpt, out)
    return out.read_bytes()


def model_with(meta: dict | None = None, nan: bool = False) -> bytes:
    payload = torch.load(MODEL, weights_only=True)
    payload["meta"].update(meta or {})
    if nan:
        first = next(iter(payload["state_dict"]))
        payload["state_dict"][first] = torch.full_like(payload["state_dict"][first], float("nan"))
    out = MODEL.with_name("variant.pt")
    torch.save(payload, out)
    return out.read_bytes()


LABEL = ("label", "-s", "wall.yaml", "-p", "smoke")
TRAIN = ("train", "-s", "wall.yaml", "-p", "smoke")
RESUME = (*TRAIN, "--resume")
PLAN = ("plan", "-s", "wall.yaml", "-p", "smoke", "--start", "0.3,0", "--goal", "0.3,0.1")


def cases(marker: Path) -> list[tuple[str, tuple[str, ...], Path, bytes, str]]:
    """(name, command, file, its bad bytes, a piece of the error line), built from the good files."""
    pairs = good(PAIRS)
    n = len(pairs["env"])
    return [
        ("pairs truncated", LABEL, PAIRS, PAIRS.read_bytes()[:5000], "pairs.npz: not a readable .npz"),
        ("pairs random bytes", LABEL, PAIRS, np.random.default_rng(0).bytes(4096), "pairs.npz: not a readable .npz"),
        ("pairs pickled", LABEL, PAIRS, pickle.dumps(pairs), "pairs.npz: not a readable .npz"),
        ("pairs object array", LABEL, PAIRS, _object_npz(pairs), "starts: holds Python objects"),
        ("pairs wrong shape", LABEL, PAIRS, npz_variant(PAIRS, starts=np.zeros((n, 3), np.float32)), "starts: shape (2000, 3)"),
        ("pairs wrong key", LABEL, PAIRS, npz_variant(PAIRS, drop="goals"), "goals: missing"),
        ("pairs wrong dtype", LABEL, PAIRS, npz_variant(PAIRS, starts=pairs["starts"].astype(np.float64)), "starts: dtype float64"),
        ("pairs NaN", LABEL, PAIRS, npz_variant(PAIRS, goals=np.full((n, 2), np.nan, np.float32)), "goals: 4000 values are NaN"),
        ("pairs env out of range", LABEL, PAIRS, npz_variant(PAIRS, env=np.full(n, 3, np.int64)), "env: environment indices from 3 to 3"),
        ("pairs of another scene", LABEL, PAIRS, npz_variant(PAIRS, meta={"scene": "maze"}), "meta.scene: written for 'maze'"),
        ("pairs of another env count", LABEL, PAIRS, npz_variant(PAIRS, meta={"n_envs": 4}), "meta.n_envs: written for 4"),
        ("pairs of another preset", LABEL, PAIRS, npz_variant(PAIRS, meta={"preset": "cpu"}), "meta.preset: written for 'cpu'"),
        ("pairs without meta", LABEL, PAIRS, npz_variant(PAIRS, drop="meta"), "meta: missing"),
        ("pairs more than memory", LABEL, PAIRS, huge_header(PAIRS), "starts: its header declares"),
        ("labels NaN", TRAIN, LABELS, npz_variant(LABELS, speed_start=np.full(n, np.nan, np.float32)), "labels.npz: speed_start: 2000 values are NaN"),
        ("labels of other pairs", TRAIN, LABELS, npz_variant(LABELS, speed_start=np.ones(7, np.float32), speed_goal=np.ones(7, np.float32)), "labels.npz: 7 rows for 2000 pairs"),
        ("model NaN weights", PLAN, MODEL, model_with(nan=True), "weights not finite"),
        ("model of another scene", PLAN, MODEL, model_with(meta={"scene": "maze"}), "a model trained on scene 'maze'"),
        ("model truncated", PLAN, MODEL, MODEL.read_bytes()[:3000], "not a readable pnmp model file"),
        ("checkpoint truncated", RESUME, CKPT, CKPT.read_bytes()[:3000], "last.ckpt: not a readable checkpoint"),
        ("checkpoint random bytes", RESUME, CKPT, np.random.default_rng(1).bytes(4096), "last.ckpt: not a readable checkpoint"),
        ("checkpoint hostile", RESUME, CKPT, hostile_pickle(marker), "last.ckpt: not a readable checkpoint"),
        ("checkpoint without loops", RESUME, CKPT, ckpt_with(loops=None), "not a Lightning checkpoint (no loops)"),
        ("checkpoint of another preset", RESUME, CKPT, ckpt_with(identity={"preset": "cpu"}), "with preset 'cpu', this run's is 'smoke'"),
        ("checkpoint NaN weights", RESUME, CKPT, ckpt_with(state_dict={k: v * float("nan") for k, v in torch.load(CKPT, weights_only=True)["state_dict"].items()}), "weights not finite"),
    ]


def _object_npz(pairs: dict[str, np.ndarray]) -> bytes:
    import io

    buf = io.BytesIO()
    np.savez(buf, **{**pairs, "starts": np.array([object()] * 3, dtype=object)})
    return buf.getvalue()


def test_bad_files_are_one_line_errors(project, monkeypatch):
    """Every bad data, model or checkpoint file: exit 2, one ``error:`` line naming the file, no traceback;
    the hostile checkpoint's payload never runs, the model is never replaced, the old run stays FINISHED."""
    monkeypatch.setenv("TORCH_FORCE_NO_WEIGHTS_ONLY_LOAD", "1")   # must not open the door to the payload
    marker = project / "PAYLOAD_RAN"
    model_bytes = MODEL.read_bytes()
    runner = CliRunner()
    for name, args, path, bad, needle in cases(marker):
        original = path.read_bytes()
        path.write_bytes(bad)
        result = runner.invoke(app, list(args))
        path.write_bytes(original)
        lines = result.stderr.strip().splitlines()
        assert result.exit_code == 2, (name, result.stderr[-1500:], result.exception)
        assert len(lines) == 1 and lines[0].startswith("error: ") and str(path) in lines[0], (name, lines)
        assert needle in lines[0], (name, lines[0])
        assert "Traceback" not in result.output, name
    assert not marker.exists()
    assert MODEL.read_bytes() == model_bytes
    assert run_status(project) == "FINISHED"


@pytest.mark.slow
def test_kill_training_past_epochs_then_resume(trained, tmp_path, wall_scene, fork_server):
    """Forced rollbacks push training past ``train.epochs``; kill -9 mid-epoch there, then ``--resume``
    finishes and the model records more epochs than ``train.epochs``."""
    shutil.copytree(trained / "data", tmp_path / "data")
    args = (*TRAIN, "--set", "train.spike.eta=1.0001", "--set", "train.epochs=3", "--set", "train.steps_per_epoch=8",
            "--set", "train.field_images_every=1000")
    kill_when(start(*args, server=fork_server), lambda: checkpoint_epoch(tmp_path / CKPT) >= 3, after=0.5)
    assert not (tmp_path / MODEL).exists(), "training ended before the kill"
    resumed = cli(*args, "--resume")
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    meta = torch.load(tmp_path / MODEL, weights_only=True)["meta"]
    assert meta["epochs"] > 3
    assert run_status(tmp_path) == "FINISHED"


@pytest.mark.slow
def test_kill_sample_leaves_no_partial_output(tmp_path, wall_scene, fork_server):
    """kill -9 while ``sample`` writes: no file at the output path, and the next run leaves no temp."""
    proc = start("sample", "-s", "wall.yaml", "-p", "smoke", "--set", "data.pairs_per_env=3000000", server=fork_server)
    kill_when(proc, lambda: bool(temps(tmp_path / "data")))
    assert not (tmp_path / PAIRS).exists() and temps(tmp_path / "data")
    again = cli("sample", "-s", "wall.yaml", "-p", "smoke")
    assert again.returncode == 0, again.stderr[-2000:]
    assert temps(tmp_path / "data") == [] and len(good(tmp_path / PAIRS)["env"]) == 2000


def test_kill_evaluate_leaves_no_partial_output(project):
    """kill -9 of ``evaluate --queries``: each output is absent or whole; the next run writes them under
    the query file's name (the held-out metrics untouched) and leaves no temp, a dead writer's included."""
    (project / "q.json").write_text(json.dumps({"starts": [[0.3, 0.0], [-0.3, 0.3]], "goals": [[0.3, 0.1], [0.3, 0.3]]}))
    outputs = [project / "metrics/wall/pntfields@q.json", project / "paths/wall/pntfields@q.npz",
               project / "plots/wall/pntfields@q_paths.png"]
    args = ("evaluate", "-s", "wall.yaml", "-p", "smoke", "--queries", "q.json")
    kill_when(start(*args), lambda: True, after=6.0)   # a kill at some point of the run
    for path in outputs:
        assert not path.exists() or path.stat().st_size > 0
    stale = outputs[0].with_name(f".{outputs[0].name}.{DEAD_PID}.abc.tmp")
    stale.parent.mkdir(parents=True, exist_ok=True)
    stale.write_text("{")
    again = cli(*args)
    assert again.returncode == 0, again.stderr[-2000:]
    assert json.loads(outputs[0].read_text())["queries"] == "q.json" and all(p.is_file() for p in outputs)
    assert not (project / "metrics/wall/pntfields.json").exists()
    assert temps(project) == []


def test_training_that_ends_not_finite_keeps_the_old_model(project):
    """Weights gone NaN at the end of training: a one-line error and the old model file as it was."""
    import lightning as L

    from pnmp.errors import PnmpError
    from pnmp_app import train
    from pnmp_app.context import make_context

    class Poison(L.Callback):
        def on_train_end(self, trainer, pl_module):
            next(pl_module.field.parameters()).data.fill_(float("nan"))

    before = MODEL.read_bytes()
    ctx = make_context("wall.yaml", "smoke", "pntfields", ["train.epochs=1"])
    with pytest.raises(PnmpError, match="not replaced: training ended with weights not finite"):
        train.run(ctx, callbacks=[Poison()])
    assert MODEL.read_bytes() == before


@pytest.mark.parametrize("umask", [0o022, 0o077])
def test_outputs_get_the_umask_mode(tmp_path, umask):
    from pnmp.atomic import write_json

    old = os.umask(umask)
    try:
        write_json(tmp_path / "m.json", {})
    finally:
        os.umask(old)
    assert (tmp_path / "m.json").stat().st_mode & 0o777 == 0o666 & ~umask
