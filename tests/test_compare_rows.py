"""The comparison's rows of a model trained on another scene: labelled unseen, its seen row beside it on
other queries (no paired test with it), the baselines on the same queries; and a malformed row name refused
in one line."""

from __future__ import annotations

import json

import numpy as np
from typer.testing import CliRunner

from pnmp.planning.path_store import save_paths
from pnmp.planning.significance import wilson_interval
from pnmp_app.cli import app
from pnmp_app.compare import markdown_table, table
from pnmp_app.compare_rows import default_rows
from pnmp_app.context import make_context

SCENE = """name: unseen
dim: 2
d_max: 0.1
d_min: 0.01
obstacles: [{type: box, center: [0.0, 0.0], size: [0.2, 0.2]}]
"""
N = 40


def write_result(root, scene, name, label, kind, solved, length=None, **extra) -> dict:
    """A row's metrics file (SR and its interval, the hard subset's SR given by ``extra``) and, with
    ``length``, its paths file of every query's outcome."""
    low, high = wilson_interval(int(solved.sum()), len(solved))
    data = {"scene": scene, "method": name, "label": label, "kind": kind, "supported": True, "queries": "held-out",
            "n_queries": float(len(solved)), "success_rate": float(solved.mean()), "success_rate_ci_low": low,
            "success_rate_ci_high": high, "time_s_median": 0.01, **extra}
    (root / "metrics" / scene).mkdir(parents=True, exist_ok=True)
    (root / "metrics" / scene / f"{name}.json").write_text(json.dumps(data))
    if length is not None:
        save_paths(root / "paths" / scene / f"{name}.npz", np.array([0]), [None], [False], solved, length)
    return data


def test_a_model_of_another_scene_is_an_unseen_row_beside_its_seen_row(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "unseen.yaml").write_text(SCENE)
    rng = np.random.default_rng(0)
    straight = rng.random(N) < 0.6
    hard = ~straight
    model = rng.random(N) < 0.8
    rrt = np.ones(N, bool)
    rrt[3] = False
    lengths = {k: rng.uniform(0.5, 1.5, N) for k in ("model", "rrt", "straight")}
    for name, label, kind, solved, key, extra in (
            ("m@fam", "M", "learned", model, "model", {"trained_on": "fam", "model": "models/fam/m/model.pt"}),
            ("rrt_connect", "RRT-Connect", "baseline", rrt, "rrt", {}),
            ("straight_line", "straight line", "baseline", straight, "straight", {})):
        write_result(tmp_path, "unseen", name, label, kind, solved, lengths[key], **extra,
                     hard_success_rate=float(solved[hard].mean()), hard_n_queries=float(hard.sum()))
    seen = write_result(tmp_path, "fam", "m", "M", "learned", np.ones(25, bool), hard_n_queries=7.0,
                        hard_success_rate=1.0)   # the method's own model on its training worlds: higher than any
    (tmp_path / "metrics" / "unseen" / "queries.json").write_text(json.dumps({"kind": "data"}))   # not a row
    ctx = make_context(str(tmp_path / "unseen.yaml"), "smoke")

    names = default_rows(ctx)
    assert names == ["m@fam", "rrt_connect", "straight_line"]
    rows, tests = table(ctx, names)
    by_label = {r["label"]: r for r in rows}
    unseen_row, seen_row = by_label["M — trained on fam, unseen"], by_label["M — trained on fam, seen (its training worlds' queries)"]
    assert [r["label"] for r in rows].index(seen_row["label"]) == [r["label"] for r in rows].index(unseen_row["label"]) + 1
    assert unseen_row["success_rate"] == model.mean() and unseen_row["hard_success_rate"] == model[hard].mean()
    assert (seen_row["success_rate"], seen_row["n_queries"], seen_row["other_queries"]) == (1.0, 25.0, "fam")
    both = model & rrt
    assert np.isclose(unseen_row["length_ratio_to_rrt_connect"], lengths["model"][both].mean() / lengths["rrt"][both].mean())
    assert "length_ratio_to_rrt_connect" not in seen_row and "time_ratio_to_rrt_connect" not in seen_row
    pairs = {(t["first"], t["second"]): t for t in tests}
    assert set(pairs) == {("m@fam", "rrt_connect"), ("m@fam", "straight_line"), ("rrt_connect", "straight_line")}
    versus = pairs[("m@fam", "straight_line")]
    assert (versus["only_first"], versus["only_second"]) == ((model & ~straight).sum(), (~model & straight).sum())

    text = markdown_table(rows, "unseen", None, tests)
    assert f"{seen['label']} — trained on fam, seen (its training worlds' queries): 25 queries, 7 hard" in text
    assert "Highest SR: RRT-Connect" in text   # the seen row's 1.000 is on other queries: not ranked


def test_the_seen_row_needs_the_same_model(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "unseen.yaml").write_text(SCENE)
    solved = np.ones(4, bool)
    write_result(tmp_path, "unseen", "m@fam", "M", "learned", solved, np.ones(4), trained_on="fam", model="other.pt")
    write_result(tmp_path, "fam", "m", "M", "learned", solved)   # the method's own model, not other.pt
    rows, _ = table(make_context(str(tmp_path / "unseen.yaml"), "smoke"), ["m@fam"])
    assert [r["label"] for r in rows] == ["M — trained on fam, unseen"]


def test_a_malformed_row_name_is_refused_in_one_line(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "unseen.yaml").write_text(SCENE)
    for name in ("m@fam@x", "m@../fam", "@fam"):
        result = CliRunner().invoke(app, ["compare", "--scene", "unseen.yaml", "-p", "smoke", "-m", name])
        assert result.exit_code == 2
        assert result.output.strip().splitlines() == [f"error: --method: {name!r} is not a name (letters, digits, "
                                                      "'_', '.', '-', at most 100, not starting with '.' or '-'), "
                                                      "nor <method>@<training scene> of two names"]
