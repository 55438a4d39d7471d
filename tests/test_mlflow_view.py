"""What the MLflow UI shows of the stages: experiments of the machine-learning kind with the headline view,
described runs, the same artifact names for every method, the run's link at the end of a stage, and a train
stage's output without Lightning's noise."""

from __future__ import annotations

import json
import logging
import re
import subprocess
import warnings

import pytest
from mlflow.tracking import MlflowClient
from typer.testing import CliRunner

from pnmp_app.cli import app
from pnmp_app.mlflow_view import EXPERIMENT_KIND_TAG, VIEW_TAG, experiment_tags, run_url
from pnmp_app.tracking import experiment_id, tracking_uri

RANK_ZERO_LOGGERS = ("lightning.pytorch.utilities.rank_zero", "lightning_fabric.utilities.rank_zero")
LINK = re.compile(r"^MLflow run: http://127\.0\.0\.1:5000/#/experiments/(\d+)/runs/(\w+)\?workflowType=machine_learning "
                  r"\(open the UI with `pnmp ui`\)$", re.M)


def _cli(*args: str) -> str:
    """``pnmp args`` in this process; its stdout."""
    return _invoke(*args).stdout


def _invoke(*args: str):
    result = CliRunner().invoke(app, list(args))
    assert result.exit_code == 0, result.output
    return result


class _Records(logging.Handler):
    def __init__(self):
        super().__init__()
        self.messages: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.messages.append(record.getMessage())


def test_experiments_are_of_the_machine_learning_kind_with_the_headline_columns():
    client = MlflowClient(tracking_uri())
    new = client.get_experiment(experiment_id(client, "fresh"))
    assert new.tags[EXPERIMENT_KIND_TAG] == "custom_model_development"
    view = json.loads(new.tags[VIEW_TAG])
    assert view["selectedColumns"][:3] == ["metrics.`success_rate`", "metrics.`hard_success_rate`",
                                           "metrics.`time_s_median`"]
    assert "tags.`success_rate_95ci`" in view["selectedColumns"]
    old = client.create_experiment("made before")   # an existing experiment without the tags gets them
    assert experiment_id(client, "made before") == old
    assert {k: client.get_experiment(old).tags.get(k) for k in experiment_tags()} == experiment_tags()


def test_pnmp_ui_names_each_experiments_runs_table(monkeypatch):
    client = MlflowClient(tracking_uri())
    old = client.create_experiment("wall")
    monkeypatch.setattr(subprocess, "call", lambda cmd, env: 0)   # no UI started
    out = _cli("ui", "--port", "5001")
    assert out.splitlines() == [f"wall: http://127.0.0.1:5001/#/experiments/{old}/runs?workflowType=machine_learning"
                                f"&viewStateShareKey=pnmp-headline"]
    assert client.get_experiment(old).tags[VIEW_TAG] == experiment_tags()[VIEW_TAG]   # the view the link names


def test_a_stage_prints_its_run_link_and_describes_its_run(wall_scene):
    client = MlflowClient(tracking_uri())
    links = []
    for stage in ("sample", "label"):
        links += LINK.findall(_cli(stage, "--scene", str(wall_scene), "--preset", "smoke"))
    assert len(links) == 2 and links[0] != links[1]   # each command its own run's link, once
    for (exp, run_id), stage in zip(links, ("sample", "label")):
        run = client.get_run(run_id)
        assert run.info.experiment_id == exp and run.data.tags["stage"] == stage
        assert run.data.tags["mlflow.note.content"] == f"pnmp {stage}: wall's data, smoke preset"
    assert run_url("http://tracking:5000/", "3", "ab") == "http://tracking:5000/#/experiments/3/runs/ab?workflowType=machine_learning"


@pytest.mark.slow
def test_every_method_logs_its_picture_as_plots_paths_png_and_training_is_quiet(wall_scene):
    for stage in ("sample", "label", "queries"):
        _cli(stage, "--scene", str(wall_scene), "--preset", "smoke")
    records = _Records()
    for name in RANK_ZERO_LOGGERS:   # where Lightning's rank_zero_info logs
        logging.getLogger(name).addHandler(records)
    try:
        with warnings.catch_warnings(record=True) as caught:
            train = _invoke("train", "--scene", str(wall_scene), "--preset", "smoke")
    finally:
        for name in RANK_ZERO_LOGGERS:
            logging.getLogger(name).removeHandler(records)
    assert not records.messages, records.messages   # no tip (litlogger), no "GPU available": the stage's own lines
    assert "GPU available" not in train.stdout + train.stderr
    assert not [w for w in caught if "LeafSpec" in str(w.message)]
    assert re.search(r"^training pntfields on wall \(loss .*, \d+ rollbacks?\): 4/4 \(", train.stdout, re.M), train.stdout
    assert len(LINK.findall(train.stdout)) == 1, train.stdout
    _cli("evaluate", "--scene", str(wall_scene), "--preset", "smoke")
    _cli("baseline", "--scene", str(wall_scene), "--preset", "smoke", "--baseline", "straight_line")

    client = MlflowClient(tracking_uri())
    runs = {r.data.tags["stage"]: r for r in client.search_runs([client.get_experiment_by_name("wall").experiment_id])}
    assert runs["train"].data.tags["mlflow.note.content"].startswith("training of pntfields on wall: 4 epochs")
    assert runs["evaluate"].data.tags["mlflow.note.content"] == "P-NTFields evaluated on wall: 10 held-out queries, smoke preset"
    for stage in ("evaluate", "baseline"):
        run_id = runs[stage].info.run_id
        logged = {a.path for folder in ("plots", "metrics", "paths") for a in client.list_artifacts(run_id, folder)}
        assert logged == {"plots/paths.png", "metrics/metrics.json", "paths/paths.npz"}, stage
        assert {"success_rate", "time_s_median", "length_mean"} <= set(runs[stage].data.metrics)
