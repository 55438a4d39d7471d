"""MLflow bookkeeping shared by the stages: one experiment per scene family, one run per (method, stage),
tagged with scene, method, stage, preset, git commit and DVC stage, with the resolved config as params."""

from __future__ import annotations

import contextlib
import os
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

# MLflow's usage telemetry phones home and, from a background thread, edits os.environ while other
# threads read it (urllib then fails with a KeyError). Off unless the user asks for it.
os.environ.setdefault("MLFLOW_DISABLE_TELEMETRY", "true")

import mlflow  # noqa: E402
from mlflow.tracking import MlflowClient  # noqa: E402

from pnmp_app.context import StageContext

DEFAULT_TRACKING_URI = "sqlite:///mlflow.db"
RUN_ID_ENV = "PNMP_MLFLOW_RUN_ID"   # the run of a multi-process stage, for the processes of its other ranks
# What distributed launchers tell a process about its rank: Lightning's ``ddp`` strategy re-runs the
# command for local ranks > 0 with LOCAL_RANK (and NODE_RANK) set, torchrun sets RANK and GROUP_RANK,
# SLURM SLURM_PROCID, LSF JSM_NAMESPACE_RANK.
_RANK_VARIABLES = ("RANK", "LOCAL_RANK", "NODE_RANK", "GROUP_RANK", "SLURM_PROCID", "JSM_NAMESPACE_RANK")


def tracking_uri() -> str:
    return os.environ.get("MLFLOW_TRACKING_URI", DEFAULT_TRACKING_URI)


def _git_commit() -> str:
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5)
        return out.stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def flatten(d: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(flatten(v, f"{key}."))
        else:
            out[key] = v
    return out


def experiment_id(client: MlflowClient, name: str) -> str:
    exp = client.get_experiment_by_name(name)
    if exp is not None:
        return exp.experiment_id
    return client.create_experiment(name, artifact_location=local_artifact_root(tracking_uri(), name))


def local_artifact_root(uri: str, experiment: str) -> str | None:
    """For a SQLite store, artifacts go to ``mlartifacts/<experiment>/`` beside the database file
    (MLflow 3 refuses a plain file store); a tracking server decides for itself."""
    if not uri.startswith("sqlite:///"):
        return None
    db = Path(uri[len("sqlite:///"):])
    return (db.resolve().parent / "mlartifacts" / experiment).as_uri()


@contextlib.contextmanager
def stage_run(ctx: StageContext, stage: str, method: str | None = None, run_id: str | None = None,
              params: dict[str, Any] | None = None) -> Iterator[tuple[MlflowClient, str]]:
    """An MLflow run for one stage (resumed when ``run_id`` is given); ends FAILED on an exception.
    Its params are the scene and the resolved run config, or ``params`` when the stage gives its own
    (a baseline has no model or training config)."""
    mlflow.set_tracking_uri(tracking_uri())
    client = MlflowClient(tracking_uri())
    method = method or ctx.method
    if run_id is None:
        tags = {
            "scene": ctx.scene.name, "method": method, "stage": stage, "preset": ctx.run.preset,
            "git_commit": _git_commit(), "dvc_stage": os.environ.get("DVC_STAGE", "none (run from the CLI)"),
            "mlflow.runName": f"{method}/{stage}",
        }
        run_id = client.create_run(experiment_id(client, ctx.scene.name), tags=tags).info.run_id
        own = flatten(params) if params is not None else flatten(ctx.run.model_dump())
        params = {"scene.source": str(ctx.scene.source), **flatten(ctx.scene.config.model_dump(exclude={"presets"}), "scene."),
                  **own}
        items = [mlflow.entities.Param(k, str(v)[:6000]) for k, v in params.items()]
        for i in range(0, len(items), 100):
            client.log_batch(run_id, params=items[i : i + 100])
    else:
        client.update_run(run_id, status="RUNNING")
    try:
        yield client, run_id
    except BaseException:
        client.set_terminated(run_id, status="FAILED")
        raise
    client.set_terminated(run_id, status="FINISHED")


def launched_as_rank_zero() -> bool:
    """False in a process that a distributed launcher started for a rank other than 0 (any of the
    launchers' rank variables set and not 0); True in a plain process. Known before the Trainer exists,
    unlike ``trainer.is_global_zero``."""
    return all(os.environ.get(key, "0").strip() in ("", "0") for key in _RANK_VARIABLES)


@contextlib.contextmanager
def rank_zero_stage_run(ctx: StageContext, stage: str, run_id: str | None = None
                        ) -> Iterator[tuple[MlflowClient | None, str | None]]:
    """:func:`stage_run` for a stage that a distributed strategy may run in several processes. Rank 0 (or
    the only process) opens the run and, while it is open, names it in ``PNMP_MLFLOW_RUN_ID``, which the
    processes that Lightning's ``ddp`` strategy starts for the other ranks inherit. Those get ``(None,
    that id)``: they create, resume and end no run, and leave the run's files to rank 0 (their
    MLFlowLogger logs nothing: Lightning logs from rank 0 only). Under a launcher that starts every rank
    itself (torchrun, SLURM) the other ranks get ``(None, None)``."""
    if not launched_as_rank_zero():
        yield None, os.environ.get(RUN_ID_ENV)
        return
    with stage_run(ctx, stage, run_id=run_id) as (client, run_id):
        previous = os.environ.get(RUN_ID_ENV)
        os.environ[RUN_ID_ENV] = run_id
        try:
            yield client, run_id
        finally:
            if previous is None:
                os.environ.pop(RUN_ID_ENV, None)
            else:
                os.environ[RUN_ID_ENV] = previous


def log_metrics(client: MlflowClient, run_id: str, metrics: dict[str, float], step: int = 0) -> None:
    now = int(time.time() * 1000)
    items = [mlflow.entities.Metric(k, float(v), now, step) for k, v in metrics.items()]
    client.log_batch(run_id, metrics=items)
