"""`pnmp sample|label|queries|train|evaluate --scene manipulator` at the smoke preset, through the CLI and MLflow."""

from __future__ import annotations

import json

import numpy as np
import pytest
from mlflow.tracking import MlflowClient
from typer.testing import CliRunner

from pnmp.planning.metrics import check_path
from pnmp.planning.path_store import load_outcomes, load_paths
from pnmp_app.cli import app
from pnmp_app.conf import load_scene
from pnmp_app.tracking import tracking_uri


def _check_the_rates_against_the_stored_paths(root, metrics: dict) -> None:
    """The success rate is the share of the queries whose outcome evaluate stored; every stored path,
    judged again by the success check, has the outcome stored with it; the straight line's rate is the
    share of the held-out queries whose segment the check passes."""
    scene = load_scene("manipulator")
    solved, _ = load_outcomes(root / "paths" / "manipulator" / "pntfields.npz")
    assert len(solved) == 10 and metrics["success_rate"] == pytest.approx(solved.mean())
    with np.load(root / "data" / "manipulator" / "queries.npz") as f:
        queries = {k: f[k] for k in ("starts", "goals", "env")}
    stored = load_paths(root / "paths" / "manipulator" / "pntfields.npz")
    assert stored
    for q, (path, success) in stored.items():
        check = check_path(scene, int(queries["env"][q]), path, queries["starts"][q], queries["goals"][q])
        assert check.success == success == bool(solved[q]), q
    straight = [check_path(scene, int(e), np.stack([s, g]), s, g).success
                for s, g, e in zip(queries["starts"], queries["goals"], queries["env"])]
    assert metrics["straight_line_success_rate"] == pytest.approx(np.mean(straight))


@pytest.mark.slow
def test_manipulator_stages_run_end_to_end(tmp_path):
    runner = CliRunner()
    for stage in ("sample", "label", "queries", "train", "evaluate"):
        result = runner.invoke(app, [stage, "--scene", "manipulator", "--preset", "smoke"])
        assert result.exit_code == 0, f"{stage}: {result.output}"

    metrics = json.loads((tmp_path / "metrics" / "manipulator" / "pntfields.json").read_text())
    assert metrics["n_queries"] == 10   # the smoke preset's 10 queries shared by the 2 cabinets (robot defaults)
    _check_the_rates_against_the_stored_paths(tmp_path, metrics)
    assert (tmp_path / "plots" / "manipulator" / "pntfields_paths.png").stat().st_size > 10_000

    client = MlflowClient(tracking_uri())
    runs = client.search_runs([client.get_experiment_by_name("manipulator").experiment_id])
    by_stage = {r.data.tags["stage"]: r for r in runs}
    assert set(by_stage) == {"sample", "label", "queries", "train", "evaluate"}
    assert all(r.info.status == "FINISHED" for r in runs)
    train = by_stage["train"].info.run_id
    assert [a.path for a in client.list_artifacts(train, "fields")], "no field image logged"
    assert "success_rate" in by_stage["evaluate"].data.metrics
    speed = {k: v for k, v in by_stage["train"].data.params.items() if k.startswith("speed.")}   # the check's d_min
    assert speed["speed.d_min_source"] == "paper" and speed["speed.d_min_test"] == "none"   # speed_check: false
    label = json.loads((tmp_path / "metrics" / "manipulator" / "label.json").read_text())
    assert float(speed["speed.d_min"]) == label["d_min"] == pytest.approx(1 / 240)
    assert [a.path for a in client.list_artifacts(by_stage["evaluate"].info.run_id, "plots")]
