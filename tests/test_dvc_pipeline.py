"""`dvc repro` of the smoke preset in a temporary git repository (every stage kind: data, FMM data,
training, evaluation, baselines, comparison), then `dvc status` is clean and the notebook draws the runs."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from conftest import copy_store
from pnmp_app.cli import app
from pnmp.planning.significance import wilson_interval

REPO = Path(__file__).resolve().parent.parent


def _sh(args: list[str], cwd: Path, env: dict) -> str:
    out = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=1200)
    assert out.returncode == 0, f"{' '.join(args)} failed:\n{out.stdout}\n{out.stderr}"
    return out.stdout


@pytest.mark.slow
@pytest.mark.long
def test_dvc_repro_smoke(tmp_path, empty_store, monkeypatch, request):
    project = tmp_path / "project"
    project.mkdir()
    copy_store(empty_store, project / "mlflow.db")   # the stages log to the project's own store
    for name in ("conf", "pnmp", "pipelines", "notebooks"):   # with __pycache__: numba's compiled kernels,
        shutil.copytree(REPO / name, project / name)            # valid for copies that keep the sources' mtimes
    for name in ("dvc.yaml", ".gitignore", ".dvcignore"):
        shutil.copy(REPO / name, project / name)
    shutil.copy(REPO / "params.yaml", project / "params.yaml")
    env = {k: v for k, v in os.environ.items() if not k.startswith(("MLFLOW_", "PNMP_"))}
    env["DVC_NO_ANALYTICS"] = "1"
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    _sh(["git", "init", "-q"], project, env)
    _sh(["git", "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "--allow-empty", "-m", "init"], project, env)
    _sh([sys.executable, "-m", "dvc", "init", "-q"], project, env)
    shutil.copytree(REPO / ".dvc" / "plots", project / ".dvc" / "plots")   # the plot templates dvc.yaml names
    default = _sh([sys.executable, "-m", "dvc", "stage", "list", "--name-only"], project, env).split()
    assert {"train@c3d-bellman-0", "evaluate@demo2d-pntfields_no_schedule-0", "baseline@c3d-fmm", "compare@c3d"} <= set(default)
    assert not any(s.startswith(("fmm_data", "train_expert", "progress")) for s in default)   # empty lists: no stages

    # one kernel cache for the project and the queued experiments' temporary checkouts, seeded with the
    # package's compiled kernels in its layout (pnmp/kernel_cache.py), once the session has compiled them
    request.getfixturevalue("compiled_kernels")
    env.update(NUMBA_CACHE_DIR=str(tmp_path / "kernels"), NUMBA_CACHE_LOCATOR_CLASSES="pnmp.kernel_cache.PackagePathLocator")
    for kernel in [*(REPO / "pnmp").rglob("__pycache__/*.nbi"), *(REPO / "pnmp").rglob("__pycache__/*.nbc")]:
        seeded = tmp_path / "kernels" / kernel.parent.parent.relative_to(REPO) / kernel.name
        seeded.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(kernel, seeded)

    # The smoke pipeline: the learned method is the expert one, whose stages (fmm_data, train_expert,
    # evaluate_expert) are the same commands as train and evaluate (which the default list above resolves).
    params = yaml.safe_load((REPO / "params.yaml").read_text())
    params.update(preset="smoke", scenes=["demo2d"], methods=[], expert_methods=["supervised_fmm"],
                  baselines=["rrt_connect"])
    (project / "params.yaml").write_text(yaml.safe_dump(params))
    _sh([sys.executable, "-m", "dvc", "repro"], project, env)

    learned = "supervised_fmm"
    metrics = json.loads((project / "metrics" / "demo2d" / f"{learned}.json").read_text())
    assert metrics["n_queries"] == 10 and metrics["success_rate"] == metrics["success_rate_env0"]   # one environment
    cached = json.loads((project / "metrics" / "demo2d" / "queries.json").read_text())   # the queries stage's set
    assert metrics["queries_candidates"] == cached["queries_candidates"] >= 10 and "success_rate_unfiltered" in metrics
    assert (project / "plots" / "demo2d" / f"{learned}_paths.png").stat().st_size > 1000
    status = _sh([sys.executable, "-m", "dvc", "status"], project, env)
    assert "up to date" in status, status
    lock = yaml.safe_load((project / "dvc.lock").read_text())
    assert {"sample@demo2d", "label@demo2d", "queries@demo2d", "fmm_data@demo2d-supervised_fmm",
            "train_expert@demo2d-supervised_fmm", "evaluate_expert@demo2d-supervised_fmm", "baseline@demo2d-rrt_connect",
            "compare@demo2d"} == set(lock["stages"])
    # every key of the preset and method files is a param of the stages that read them
    trained = lock["stages"]["train_expert@demo2d-supervised_fmm"]["params"]
    assert trained["conf/presets/smoke.yaml"]["train"]["epochs"] == 4 and "conf/methods/supervised_fmm.yaml" in trained

    shown = json.loads(_sh([sys.executable, "-m", "dvc", "metrics", "show", "--json"], project, env))
    rows = shown[0]["data"]["metrics"] if isinstance(shown, list) else next(iter(shown.values()))["data"]
    headline = {Path(path).stem: entry["data"] for path, entry in rows.items()}
    assert set(headline) == {learned, "rrt_connect"}   # one row per method, nothing else
    assert headline[learned]["success_rate"] == metrics["success_rate"]
    assert headline["rrt_connect"]["time_ms_median"] > 0 and set(headline["rrt_connect"]) == {
        "success_rate", "success_rate_ci_low", "success_rate_ci_high", "hard_success_rate", "time_ms_median",
        "length_mean"}
    _sh([sys.executable, "-m", "dvc", "plots", "show", "-o", "dvc_plots"], project, env)
    page = (project / "dvc_plots" / "index.html").read_text()
    assert "success rate against training time" in page and "success rate on the held-out queries" in page

    report = project / "reports" / "demo2d"
    table = json.loads((report / "comparison.json").read_text())["methods"]
    assert [r["method"] for r in table] == [learned] + params["baselines"]
    assert all(r["n_queries"] == 10 for r in table)
    assert all(r["field_mae"] > 0 for r in table if r["kind"] == "learned")
    outcomes = {m: np.load(project / "paths" / "demo2d" / f"{m}.npz") for m in (learned, "rrt_connect")}
    both = outcomes[learned]["solved"] & outcomes["rrt_connect"]["solved"]
    ratio = outcomes[learned]["length"][both].mean() / outcomes["rrt_connect"]["length"][both].mean()
    row = next(r for r in table if r["method"] == learned)
    assert row["both_solved"] == both.sum() > 0 and row["length_ratio_to_rrt_connect"] == pytest.approx(ratio)
    solved = int(outcomes[learned]["solved"].sum())
    assert (row["success_rate_ci_low"], row["success_rate_ci_high"]) == pytest.approx(wilson_interval(solved, 10))
    assert "| RRT-Connect + simplify |" in (report / "comparison.md").read_text()
    assert "candidates per environment that rrt_connect connects within 0.5 s" in (report / "comparison.md").read_text()
    assert (report / "comparison.csv").read_text().count("\n") == 1 + len(table)
    for picture in ("paths.png", "sr_vs_time.png"):
        assert (report / picture).stat().st_size > 5000

    import nbclient
    import nbformat

    notebook = nbformat.read(project / "notebooks" / "compare.ipynb", as_version=4)
    monkeypatch.setenv("MLFLOW_TRACKING_URI", f"sqlite:///{project / 'mlflow.db'}")   # the notebook kernel's store
    nbclient.NotebookClient(notebook, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": str(project / "notebooks")}}).execute()
    shown = "".join(str(o.get("data", {}).get("text/plain", "")) for c in notebook.cells for o in c.get("outputs", []))
    assert "rrt_connect" in shown and "supervised_fmm" in shown

    from mlflow.tracking import MlflowClient

    client = MlflowClient(f"sqlite:///{project / 'mlflow.db'}")
    runs = client.search_runs([client.get_experiment_by_name("demo2d").experiment_id])
    by_stage = {r.data.tags["dvc_stage"]: r for r in runs}
    assert {"train_expert@demo2d-supervised_fmm", "baseline@demo2d-rrt_connect", "compare@demo2d"} <= set(by_stage)
    rrt = by_stage["baseline@demo2d-rrt_connect"].data
    assert rrt.tags["method"] == "rrt_connect" and rrt.params["baseline.type"] == "ompl" and "train.epochs" not in rrt.params
    assert set(rrt.metrics) >= {"success_rate", "time_s_median", "length_mean", "margin_mean"}

    # A 2 x 2 grid (two methods, two seeds each) through DVC's queue with two workers, queued on a commit of
    # the data's lock and results (the run cache holds no stage with an uncached output) so that its
    # experiments skip the data stages and baselines (their MLflow runs below: train and evaluate only), then
    # `pnmp grid`: one row per method over its seeds.
    git = ["git", "-c", "user.name=t", "-c", "user.email=t@t"]
    _sh([*git, "add", "-A"], project, env)
    _sh([*git, "commit", "-q", "-m", "the smoke pipeline's results"], project, env)
    for method in ("bellman", "pntfields"):
        _sh([sys.executable, "-m", "dvc", "exp", "run", "evaluate", "--queue", "-n", f"grid-{method}",   # up to evaluate:
             "-S", f"methods=[{method}]", "-S", "seeds=[0,1]", "-S", "expert_methods=[]"], project, env)   # pnmp grid compares
    _sh([sys.executable, "-m", "dvc", "queue", "start", "-j", "2"], project, env)
    for method in ("bellman", "pntfields"):
        _follow(project, env, f"grid-{method}")
    deadline = time.monotonic() + 60   # the queue records an ended experiment's result within seconds
    while "Queued" in (status := _sh([sys.executable, "-m", "dvc", "queue", "status"], project, env)) or "Running" in status:
        assert time.monotonic() < deadline, status
        time.sleep(2)
    if status.count("Success") != 2:
        failed = [line.split()[1] for line in status.splitlines() if "Failed" in line]
        logs = [_sh([sys.executable, "-m", "dvc", "queue", "logs", name], project, env) for name in failed]
        pytest.fail(f"{status}\n" + "\n".join(log[-3000:] for log in logs))
    for name in [k for k in os.environ if k.startswith(("MLFLOW_", "PNMP_"))]:   # the project's store and conf,
        monkeypatch.delenv(name)                                                    # as the stages had them
    monkeypatch.chdir(project)
    printed = CliRunner().invoke(app, ["grid", "--name", "g", "-e", "grid-bellman", "-e", "grid-pntfields"])
    assert printed.exit_code == 0 and "tagged grid=g" in printed.stdout, printed.output
    table = json.loads((project / "grids" / "g" / "reports" / "demo2d" / "comparison.json").read_text())
    rows = {r["method"]: r for r in table["methods"]}
    assert list(rows) == ["bellman", "pntfields", "rrt_connect"]
    for method in ("bellman", "pntfields"):
        ref = next(r for r in _exp_refs(project, env) if r.endswith(f"grid-{method}"))
        per_seed = [json.loads(_sh(["git", "show", f"{ref}:metrics/demo2d/{method}.seed{k}.json"], project, env))
                    for k in (0, 1)]
        row = rows[method]
        assert row["seeds"] == [0, 1] and row["success_rate_per_seed"] == [m["success_rate"] for m in per_seed]
        assert row["success_rate"] == pytest.approx(np.mean([m["success_rate"] for m in per_seed]))
        assert row["train_time_s_per_seed"] == [m["train_time_s"] for m in per_seed]
    assert per_seed[0]["field_mae"] != per_seed[1]["field_mae"]   # two seeds, two trainings
    pairs = {(t["first"], t["second"]) for t in table["paired_tests"]}
    assert pairs == {("bellman", "pntfields"), ("bellman", "rrt_connect"), ("pntfields", "rrt_connect")}
    client = MlflowClient(f"sqlite:///{project / 'mlflow.db'}")   # the queued experiments logged to the project's store
    grid_runs = client.search_runs([client.get_experiment_by_name("demo2d").experiment_id], "tags.grid = 'g'")
    stages = sorted((r.data.tags["method"], r.data.tags["stage"]) for r in grid_runs)
    assert stages == sorted([(f"{m}.seed{k}", s) for m in ("bellman", "pntfields") for k in (0, 1)
                             for s in ("train", "evaluate")] + [("compare", "compare")])


def _follow(project: Path, env: dict, name: str, timeout: float = 900) -> None:
    """Until queued experiment ``name`` ends: ``dvc queue logs --follow`` (one process reading its log, where
    polling ``dvc queue status`` costs a DVC process a second), retried while the queue has not started it."""
    deadline = time.monotonic() + timeout
    while True:
        out = subprocess.run([sys.executable, "-m", "dvc", "queue", "logs", "--follow", name], cwd=project, env=env,
                             capture_output=True, text=True, timeout=timeout)
        if out.returncode == 0 or "has not been started" not in out.stderr + out.stdout:
            return
        assert time.monotonic() < deadline, out.stderr
        time.sleep(1)


def _exp_refs(project: Path, env: dict) -> list[str]:
    return _sh(["git", "for-each-ref", "--format=%(refname)", "refs/exps/"], project, env).split()
