"""MLflow bookkeeping shared by the stages: one experiment per scene family, one run per (method, stage),
tagged with scene, method, stage, preset, git commit and DVC stage, with the resolved config as params."""

from __future__ import annotations

import contextlib
import functools
import os
import shutil
import sqlite3
import subprocess
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

# MLflow's usage telemetry phones home and, from a background thread, edits os.environ while other
# threads read it (urllib then fails with a KeyError). Off unless the user asks for it.
os.environ.setdefault("MLFLOW_DISABLE_TELEMETRY", "true")
# MLflow's INFO lines (``Updating database tables`` on a fresh store) are not the stage's output.
os.environ.setdefault("MLFLOW_LOGGING_LEVEL", "WARNING")
# A tracking server that went away costs seconds, not MLflow's default of 7 retries with a doubling
# backoff and a 120 s timeout (over 12 minutes): the first failure turns tracking off (:class:`Tracker`).
os.environ.setdefault("MLFLOW_HTTP_REQUEST_MAX_RETRIES", "2")
os.environ.setdefault("MLFLOW_HTTP_REQUEST_BACKOFF_FACTOR", "1")
os.environ.setdefault("MLFLOW_HTTP_REQUEST_TIMEOUT", "10")

import mlflow  # noqa: E402
from mlflow.exceptions import MlflowException  # noqa: E402
from mlflow.protos.databricks_pb2 import (  # noqa: E402
    INVALID_PARAMETER_VALUE, RESOURCE_ALREADY_EXISTS, RESOURCE_DOES_NOT_EXIST, ErrorCode)
from mlflow.tracking import MlflowClient  # noqa: E402

from pnmp.schema import flatten
from pnmp_app.context import StageContext
from pnmp_app.locks import waiting_lock
from pnmp_app.mlflow_view import experiment_tags, run_url
from pnmp_app.stop_signals import at_forced_exit, signals_deferred
from pnmp_app.tracking_log import describe, keep_mlflow_output_off_the_terminal, log_failure

keep_mlflow_output_off_the_terminal()

DEFAULT_TRACKING_URI = "sqlite:///mlflow.db"
SERVER_CHECK_S = 5   # how long `pnmp ui` waits for a tracking server's answer (one request, no retries)
RUN_ID_ENV = "PNMP_MLFLOW_RUN_ID"   # the run of a multi-process stage, for the processes of its other ranks
# What distributed launchers tell a process about its rank: Lightning's ``ddp`` strategy re-runs the
# command for local ranks > 0 with LOCAL_RANK (and NODE_RANK) set, torchrun sets RANK and GROUP_RANK,
# SLURM SLURM_PROCID, LSF JSM_NAMESPACE_RANK.
_RANK_VARIABLES = ("RANK", "LOCAL_RANK", "NODE_RANK", "GROUP_RANK", "SLURM_PROCID", "JSM_NAMESPACE_RANK")


def tracking_uri() -> str:
    """``$MLFLOW_TRACKING_URI``, else the project's SQLite store: ``mlflow.db`` of the folder the command runs
    in or, in a DVC experiment (``dvc exp run``, queued ones in a temporary copy of the project included),
    of the project DVC runs it for (``$DVC_ROOT``), so that every experiment of a grid logs to one store."""
    if "MLFLOW_TRACKING_URI" in os.environ:
        return os.environ["MLFLOW_TRACKING_URI"]
    if os.environ.get("DVC_EXP_NAME") and os.environ.get("DVC_ROOT"):
        return f"sqlite:///{Path(os.environ['DVC_ROOT']) / 'mlflow.db'}"
    return DEFAULT_TRACKING_URI


def _git_commit() -> str:
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5)
        return out.stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def experiment_id(client: MlflowClient, name: str) -> str:
    """The experiment ``name``, created when missing (with :func:`~pnmp_app.mlflow_view.experiment_tags`,
    which an existing one gets where it lacks them); one that another process created meanwhile (a tracking
    server answers RESOURCE_ALREADY_EXISTS) is read back."""
    exp = client.get_experiment_by_name(name)
    if exp is None:
        try:
            return client.create_experiment(name, artifact_location=local_artifact_root(tracking_uri(), name),
                                            tags=experiment_tags())
        except MlflowException as exc:
            if exc.error_code != ErrorCode.Name(RESOURCE_ALREADY_EXISTS):
                raise
            exp = client.get_experiment_by_name(name)
    for key, value in experiment_tags().items():
        if exp.tags.get(key) != value:
            client.set_experiment_tag(exp.experiment_id, key, value)
    return exp.experiment_id


def _sqlite_file(uri: str) -> Path | None:
    """The database file of a SQLite store's URI; None for another store."""
    return Path(uri[len("sqlite:///"):]) if uri.startswith("sqlite:///") else None


def local_artifact_root(uri: str, experiment: str) -> str | None:
    """For a SQLite store, artifacts go to ``mlartifacts/<experiment>/`` beside the database file
    (MLflow 3 refuses a plain file store); a tracking server decides for itself."""
    db = _sqlite_file(uri)
    return None if db is None else (db.resolve().parent / "mlartifacts" / experiment).as_uri()


def store_lock(uri: str) -> contextlib.AbstractContextManager:
    """For a SQLite store, a lock on ``<database>.lock`` that serialises the processes creating its tables
    and experiments (two fresh processes otherwise race: ``table experiments already exists``); a tracking
    server serialises them itself."""
    db = _sqlite_file(uri)
    if db is None:
        return contextlib.nullcontext()
    db.parent.mkdir(parents=True, exist_ok=True)
    return waiting_lock(db.with_name(f"{db.name}.lock"))


def _check_opens(uri: str) -> None:
    """Open a SQLite store's database once: one that cannot be opened fails now, not after MLflow's ten
    attempts to connect (over 100 s)."""
    db = _sqlite_file(uri)
    if db is not None:
        with contextlib.closing(sqlite3.connect(db)) as connection:
            connection.execute("PRAGMA schema_version")


class Tracker:
    """A stage's MLflow client that turns itself off at its first failure (tracking server gone, read-only
    or full store or artifact folder): the failure's traceback goes to the project's tracking log and
    :attr:`failure` says in a few words what failed, then every call is skipped and returns None, so
    tracking never stalls a stage or costs its outputs. Calls the ``MlflowClient`` methods by name
    (``tracker.log_artifact(...)``)."""

    def __init__(self, uri: str):
        self.uri = uri
        self.client: MlflowClient | None = None
        self.failure: str | None = None

    def connect(self) -> MlflowClient:
        """The client, created on first use (under :func:`store_lock`: creating it creates a fresh store's tables)."""
        if self.client is None:
            with store_lock(self.uri):
                _check_opens(self.uri)
                self.client = MlflowClient(self.uri)
        return self.client

    def call(self, fn: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
        """``fn(*args, **kwargs)``, or None when tracking is off or this call fails (which turns it off); a
        stopping signal waits for the call to return (an SQLite store's transaction then completes)."""
        if self.failure is not None:
            return None
        try:
            with signals_deferred():
                return fn(*args, **kwargs)
        except Exception as exc:   # any failure of the tracker: the stage goes on without it
            self.failure = f"{describe(exc, _sqlite_file(self.uri))}; {log_failure(self.uri, exc)}"
            return None

    def __getattr__(self, name: str) -> Callable[..., Any]:
        if name.startswith("_"):
            raise AttributeError(name)
        return functools.partial(self.call, lambda *args, **kwargs: getattr(self.connect(), name)(*args, **kwargs))


def run_status(tracker: Tracker, run_id: str) -> str | None:
    """The status of run ``run_id`` (``RUNNING``, ``FINISHED``...); None when tracking is off or the store
    holds no such run (which does not turn tracking off: the run may live in another store)."""
    def status() -> str | None:
        try:
            return tracker.connect().get_run(run_id).info.status
        except MlflowException as exc:
            if exc.error_code in (ErrorCode.Name(RESOURCE_DOES_NOT_EXIST), ErrorCode.Name(INVALID_PARAMETER_VALUE)):
                return None
            raise
    return tracker.call(status)


@contextlib.contextmanager
def _one_quick_request() -> Iterator[None]:
    """A block whose MLflow HTTP requests wait :data:`SERVER_CHECK_S` seconds for an answer, once."""
    quick = {"MLFLOW_HTTP_REQUEST_MAX_RETRIES": "0", "MLFLOW_HTTP_REQUEST_TIMEOUT": str(SERVER_CHECK_S)}
    saved = {key: os.environ.get(key) for key in quick}
    os.environ.update(quick)
    try:
        yield
    finally:
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value


def ui_experiments(tracker: Tracker) -> list[tuple[str, str]] | None:
    """The store's experiments but Default, as (name, id); None when the store cannot be read (a tracking
    server that does not answer fails within :data:`SERVER_CHECK_S` seconds). Each then gets the project's
    tags where it lacks them; a store that cannot take them keeps the list and sets ``tracker.failure``."""
    def listed() -> list[tuple[str, str]]:
        with _one_quick_request():
            return [(e.name, e.experiment_id) for e in tracker.connect().search_experiments() if e.name != "Default"]
    experiments = tracker.call(listed)
    for name, _ in experiments or []:
        tracker.call(lambda name=name: experiment_id(tracker.connect(), name))
    return experiments


def default_note(ctx: StageContext, stage: str, method: str) -> str:
    """A run's description where its stage gives none."""
    subject = f"{ctx.scene.name}'s data" if method == "data" else f"{method} on {ctx.scene.name}"
    return f"pnmp {stage}: {subject}, {ctx.run.preset} preset"


def _open_run(client: MlflowClient, ctx: StageContext, stage: str, method: str, params: dict[str, Any] | None,
              note: str | None) -> str:
    """A new run of ``stage`` for ``method``, tagged and described (``note``, or :func:`default_note`), with
    the scene and the run config (or ``params``) as params."""
    tags = {
        "scene": ctx.scene.name, "method": method, "stage": stage, "preset": ctx.run.preset,
        "git_commit": _git_commit(), "dvc_stage": os.environ.get("DVC_STAGE", "none (run from the CLI)"),
        "dvc_experiment": os.environ.get("DVC_EXP_NAME", "none"),   # the grid that `pnmp grid` groups
        "mlflow.runName": f"{method}/{stage}", "mlflow.note.content": note or default_note(ctx, stage, method),
    }
    with store_lock(tracking_uri()):
        experiment = experiment_id(client, ctx.scene.name)
    run_id = client.create_run(experiment, tags=tags).info.run_id
    own = flatten(params) if params is not None else flatten(ctx.run.model_dump())
    params = {"scene.source": str(ctx.scene.source), **flatten(ctx.scene.config.model_dump(exclude={"presets"}), "scene."),
              **flatten(ctx.scene.speed_model.params(), "speed."), **own}
    items = [mlflow.entities.Param(k, str(v)[:6000]) for k, v in params.items()]
    for i in range(0, len(items), 100):
        client.log_batch(run_id, params=items[i : i + 100])
    return run_id


def _resume_run(client: MlflowClient, run_id: str) -> str:
    client.update_run(run_id, status="RUNNING")
    return run_id


ENDED_RUNS: list[str] = []   # the UI links of the runs ended, for the CLI to print after the command
FAILED_TRACKING: list[str] = []   # a warning for each stage that ended with tracking off, for the CLI alike


def _end(tracker: Tracker, run_id: str | None, status: str) -> None:
    """End the run and, when tracking worked throughout, note its link in :data:`ENDED_RUNS`; a stage that
    succeeds with tracking off notes its warning in :data:`FAILED_TRACKING` (a failing one keeps to its
    error, the tracking log has the rest)."""
    if run_id is not None:
        tracker.set_terminated(run_id, status=status)
        run = tracker.get_run(run_id)
        link = run_url(tracker.uri, run.info.experiment_id, run_id) if run is not None else None
        if link is not None and tracker.failure is None:
            ENDED_RUNS.append(link)
    if tracker.failure is not None and status == "FINISHED":
        FAILED_TRACKING.append(f"warning: MLflow tracking at {tracker.uri} failed ({tracker.failure}); tracking "
                               f"was off for the rest of this stage, whose outputs on disk are complete")


def take_run_links() -> list[str]:
    """``MLflow run: <link>`` (and how to open a local store's UI) for each run ended since the last call."""
    how = " (open the UI with `pnmp ui`)" if tracking_uri().startswith("sqlite:///") else ""
    lines = [f"MLflow run: {link}{how}" for link in ENDED_RUNS]
    ENDED_RUNS.clear()
    return lines


def take_tracking_warnings() -> list[str]:
    """The warnings of :data:`FAILED_TRACKING` noted since the last call, each once."""
    lines = list(dict.fromkeys(FAILED_TRACKING))
    FAILED_TRACKING.clear()
    return lines


@contextlib.contextmanager
def stage_run(ctx: StageContext, stage: str, method: str | None = None, run_id: str | None = None,
              params: dict[str, Any] | None = None, note: str | None = None) -> Iterator[tuple[Tracker, str | None]]:
    """An MLflow run for one stage (resumed when ``run_id`` is given); ends FAILED on an exception (a signal
    included, see the CLI). Its params are the scene and the resolved run config, or ``params`` when the
    stage gives its own (a baseline has no model or training config); ``note`` is a new run's description.
    Yields a :class:`Tracker` and the run id, None when tracking failed at the start."""
    uri = tracking_uri()
    mlflow.set_tracking_uri(uri)
    tracker = Tracker(uri)
    method = method or ctx.method
    opened = (functools.partial(_open_run, ctx=ctx, stage=stage, method=method, params=params, note=note)
              if run_id is None else functools.partial(_resume_run, run_id=run_id))
    run_id = tracker.call(lambda: opened(tracker.connect()))
    with at_forced_exit(functools.partial(_fail_from_another_thread, tracker, run_id)):
        try:
            yield tracker, run_id
        except BaseException:
            _end(tracker, run_id, "FAILED")
            raise
        _end(tracker, run_id, "FINISHED")


def _fail_from_another_thread(tracker: Tracker, run_id: str | None) -> None:
    """Mark the run FAILED from the stop-signal watchdog's thread (the main thread is stuck): through the
    client itself, since :meth:`Tracker.call` defers the main thread's signals."""
    if run_id is not None and tracker.client is not None and tracker.failure is None:
        tracker.client.set_terminated(run_id, status="FAILED")


def launched_as_rank_zero() -> bool:
    """False in a process that a distributed launcher started for a rank other than 0 (any of the
    launchers' rank variables set and not 0); True in a plain process. Known before the Trainer exists,
    unlike ``trainer.is_global_zero``."""
    return all(os.environ.get(key, "0").strip() in ("", "0") for key in _RANK_VARIABLES)


@contextlib.contextmanager
def rank_zero_stage_run(ctx: StageContext, stage: str, run_id: str | None = None, note: str | None = None
                        ) -> Iterator[tuple[Tracker | None, str | None]]:
    """:func:`stage_run` for a stage that a distributed strategy may run in several processes. Rank 0 (or
    the only process) opens the run and, while it is open, names it in ``PNMP_MLFLOW_RUN_ID``, which the
    processes that Lightning's ``ddp`` strategy starts for the other ranks inherit. Those get ``(None,
    that id)``: they create, resume and end no run, and leave the run's files to rank 0 (their
    MLFlowLogger logs nothing: Lightning logs from rank 0 only). Under a launcher that starts every rank
    itself (torchrun, SLURM) the other ranks get ``(None, None)``."""
    if not launched_as_rank_zero():
        yield None, os.environ.get(RUN_ID_ENV) or None
        return
    with stage_run(ctx, stage, run_id=run_id, note=note) as (client, run_id):
        previous = os.environ.get(RUN_ID_ENV)
        os.environ[RUN_ID_ENV] = run_id or ""
        try:
            yield client, run_id
        finally:
            if previous is None:
                os.environ.pop(RUN_ID_ENV, None)
            else:
                os.environ[RUN_ID_ENV] = previous


def log_artifact_as(client: Tracker, run_id: str | None, file: Path, artifact: str) -> None:
    """Log ``file`` as the artifact ``artifact`` (``plots/paths.png``): the same name in every method's run,
    whatever the local file is called, so that the UI's compare view lines the runs' files up."""
    folder, name = os.path.split(artifact)
    if Path(file).name == name:
        client.log_artifact(run_id, str(file), folder or None)
        return
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / name
        shutil.copyfile(file, copy)
        client.log_artifact(run_id, str(copy), folder or None)


def log_metrics(client: Tracker, run_id: str | None, metrics: dict[str, float], step: int = 0) -> None:
    """``metrics`` at ``step``; where they hold a success rate with its interval, also the tag
    ``success_rate_95ci`` ("0.965 [0.931, 0.983]"), a column the runs table can show beside the rate."""
    now = int(time.time() * 1000)
    items = [mlflow.entities.Metric(k, float(v), now, step) for k, v in metrics.items()]
    tags = []
    if {"success_rate", "success_rate_ci_low", "success_rate_ci_high"} <= metrics.keys():
        text = f"{metrics['success_rate']:.3f} [{metrics['success_rate_ci_low']:.3f}, {metrics['success_rate_ci_high']:.3f}]"
        tags.append(mlflow.entities.RunTag("success_rate_95ci", text))
    client.log_batch(run_id, metrics=items, tags=tags)
