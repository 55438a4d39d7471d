"""A tiny model trained here plans around a wall that the straight line hits.

The method is `bellman`: at this budget P-NTFields' field takes the door on three data seeds of six (the
others plan into the wall) and its SR moves from 0.85 to 0.975 with the seed, so a test of it passes or
fails by the seed; `bellman` took the door and solved all 40 queries on each of the six
(benchmarks/tiny_models.py; docs/results.md, "The tests' tiny models")."""

from __future__ import annotations

import pytest

import json

import numpy as np
from typer.testing import CliRunner

from pnmp_app import evaluate, label, queries, sample, train
from pnmp_app.context import make_context
from pnmp_app.cli import app
from pnmp.planning.metrics import check_path

METHOD = "bellman"
START, GOAL = np.array([-0.3, -0.2]), np.array([0.3, -0.2])   # either side of the wall, below its door
# The cpu preset, shortened, with a quarter of its network (34k parameters, a third of the time per step).
TINY = [
    "data.pairs_per_env=40000", "train.epochs=90", "train.steps_per_epoch=4", "train.batch_size=1000",
    "train.field_images_every=1000",
    "model.fourier_features=32", "model.encoder_width=32",
    "evaluate.queries_per_env=40", "evaluate.single_query_samples=3",
    "evaluate.feasible.time_limit=2", "evaluate.feasible.workers=1",
]


@pytest.mark.slow
def test_trained_model_plans_around_the_wall(wall_scene, tmp_path):
    ctx = make_context(str(wall_scene), "cpu", METHOD, TINY, root=tmp_path)
    for stage in (sample, label, train, queries):
        stage.run(ctx)

    start, goal = START, GOAL
    assert not check_path(ctx.scene, 0, np.stack([start, goal]), start, goal).success

    result = CliRunner().invoke(app, ["plan", "--scene", str(wall_scene), "--preset", "cpu", "--method", METHOD,
                                      *[a for s in TINY for a in ("--set", s)],
                                      "--start=-0.3,-0.2", "--goal=0.3,-0.2", "--plot", str(tmp_path / "p.png")])
    assert result.exit_code == 0, result.output
    out = json.loads(result.stdout)
    path = np.array(out["path"])
    assert out["success"], out["reason"]
    assert path[:, 1].max() > 0.0          # it went through the door
    assert out["margin"] > 0 and out["length"] > 0.7
    assert (tmp_path / "p.png").stat().st_size > 1000

    metrics = evaluate.run(ctx)
    assert metrics["success_rate"] >= 0.9
    assert metrics["success_rate"] > metrics["straight_line_success_rate"]
    saved = json.loads((tmp_path / "metrics" / "wall" / f"{METHOD}.json").read_text())
    for key in ("success_rate", "n_queries", "time_s_mean", "time_s_median", "length_mean", "margin_mean"):
        assert key in saved
    cached = json.loads((tmp_path / "metrics" / "wall" / "queries.json").read_text())   # the stage's own queries
    assert saved["n_queries"] == cached["n_queries"] == 40
    assert saved["queries_candidates"] == cached["queries_candidates"] and "success_rate_unfiltered" in saved
