"""`pnmp sample|label|queries|train|evaluate --scene manipulator` at the smoke preset, through the CLI and MLflow."""

from __future__ import annotations

import json

import pytest
from mlflow.tracking import MlflowClient
from typer.testing import CliRunner

from pnmp_app.tracking import tracking_uri
from pnmp_app.cli import app


@pytest.mark.slow
def test_manipulator_stages_run_end_to_end(tmp_path):
    runner = CliRunner()
    for stage in ("sample", "label", "queries", "train", "evaluate"):
        result = runner.invoke(app, [stage, "--scene", "manipulator", "--preset", "smoke"])
        assert result.exit_code == 0, f"{stage}: {result.output}"

    metrics = json.loads((tmp_path / "metrics" / "manipulator" / "pntfields.json").read_text())
    assert metrics["n_queries"] == 8
    for key in ("success_rate", "straight_line_success_rate"):   # shares of the 8 judged queries
        assert abs(metrics[key] * 8 - round(metrics[key] * 8)) < 1e-9, (key, metrics[key])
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
