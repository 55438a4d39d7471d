"""`dvc repro` of the smoke preset in a temporary git repository (every stage kind: data, FMM data,
training, evaluation, baselines, comparison), then `dvc status` is clean and the notebook draws the runs."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from conftest import copy_store
from pnmp.planning.significance import wilson_interval

REPO = Path(__file__).resolve().parent.parent


def _sh(args: list[str], cwd: Path, env: dict) -> str:
    out = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=1200)
    assert out.returncode == 0, f"{' '.join(args)} failed:\n{out.stdout}\n{out.stderr}"
    return out.stdout


@pytest.mark.slow
def test_dvc_repro_smoke(tmp_path, empty_store):
    project = tmp_path / "project"
    project.mkdir()
    copy_store(empty_store, project / "mlflow.db")   # the stages log to the project's own store
    for name in ("conf", "pnmp", "pipelines", "notebooks"):   # with __pycache__: numba's compiled kernels,
        shutil.copytree(REPO / name, project / name)            # valid for copies that keep the sources' mtimes
    for name in ("dvc.yaml", ".gitignore"):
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
    os.environ["MLFLOW_TRACKING_URI"] = f"sqlite:///{project / 'mlflow.db'}"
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
