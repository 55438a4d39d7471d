"""A real `mlflow server` on 127.0.0.1: a training run's metrics, images and checkpoint read back over REST."""

from __future__ import annotations

import json
import urllib.parse
import urllib.request

import pytest

from pnmp_app import label, sample, train
from pnmp_app.context import make_context
from pnmp.model.checkpoint import load_time_field


def _get(base: str, endpoint: str, **query) -> dict:
    with urllib.request.urlopen(f"{base}{endpoint}?{urllib.parse.urlencode(query)}", timeout=30) as r:
        return json.loads(r.read())


def _post(base: str, endpoint: str, body: dict) -> dict:
    req = urllib.request.Request(f"{base}{endpoint}", data=json.dumps(body).encode(),
                                 headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=30) as r:
        return json.loads(r.read())


@pytest.mark.slow
def test_training_run_is_readable_through_the_server(mlflow_server, wall_scene, tmp_path, monkeypatch):
    base = mlflow_server.url
    monkeypatch.setenv("MLFLOW_TRACKING_URI", base)
    ctx = make_context(str(wall_scene), "smoke", "pntfields", root=tmp_path / "out")
    for stage in (sample, label, train):
        stage.run(ctx)

    exp = _get(base, "/api/2.0/mlflow/experiments/get-by-name", experiment_name="wall")["experiment"]
    runs = _post(base, "/api/2.0/mlflow/runs/search",
                 {"experiment_ids": [exp["experiment_id"]], "filter": "tags.stage = 'train'"})["runs"]
    assert len(runs) == 1
    run = runs[0]
    run_id = run["info"]["run_id"]
    assert run["info"]["status"] == "FINISHED"
    tags = {t["key"]: t["value"] for t in run["data"]["tags"]}
    assert tags["method"] == "pntfields" and tags["scene"] == "wall" and tags["preset"] == "smoke"
    params = {p["key"]: p["value"] for p in run["data"]["params"]}
    assert params["train.batch_size"] == "256"

    histories = {key: _get(base, "/api/2.0/mlflow/metrics/get-history", run_id=run_id, metric_key=key)["metrics"]
                 for key in ("train/loss", "train/alpha", "train/lr", "train/rollbacks")}
    rollbacks = int(max(m["value"] for m in histories["train/rollbacks"]))
    for key, history in histories.items():   # one value per epoch run, rolled-back epochs included
        assert sorted(m["step"] for m in history) == list(range(ctx.run.train.epochs + rollbacks)), key

    fields = _get(base, "/api/2.0/mlflow/artifacts/list", run_id=run_id, path="fields")["files"]
    assert any(f["path"].endswith(".png") and int(f["file_size"]) > 1000 for f in fields)
    ckpts = {f["path"] for f in _get(base, "/api/2.0/mlflow/artifacts/list", run_id=run_id,
                                     path="checkpoints")["files"]}
    assert {"checkpoints/model.pt", "checkpoints/last.ckpt"} <= ckpts

    url = f"{base}/get-artifact?" + urllib.parse.urlencode({"path": "checkpoints/model.pt", "run_uuid": run_id})
    downloaded = tmp_path / "downloaded.pt"
    with urllib.request.urlopen(url, timeout=30) as r:
        downloaded.write_bytes(r.read())
    field, meta = load_time_field(downloaded)
    assert field.dim == 2 and meta["run_id"] == run_id
