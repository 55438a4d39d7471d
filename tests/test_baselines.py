"""Each baseline on a tiny scene: a path it finds passes the shared success check, and a query that
cannot be solved fails cleanly within its time limit."""

from __future__ import annotations

import time

import numpy as np
import pytest

from conftest import ENCLOSED
from pnmp.baselines import make_baseline
from pnmp.baselines.baseline_config import BaselineConfig
from pnmp_app.baseline_conf import load_baseline_config
from pnmp_app.conf import load_run_config, load_scene_config
from pnmp.planning.judging import judge
from pnmp_app.conf import load_scene

FAST = {"rrt_connect": {"time_limit": 1.0}, "rrt_star": {"time_limit": 0.5},
        "prm_star": {"roadmap_time": 0.3, "time_limit": 1.0}, "fmm": {"grid_2d": 129}, "straight_line": {}}


def _queries(pairs):
    return {"starts": np.array([p[0] for p in pairs], float), "goals": np.array([p[1] for p in pairs], float),
            "env": np.zeros(len(pairs), dtype=np.int64)}


def _baseline(name: str, scene_path):
    config, path = load_scene_config(str(scene_path))
    run = load_run_config(config, path, "smoke", "pntfields", [])
    cfg, source = load_baseline_config(name, run)
    return make_baseline(cfg.type, {**cfg.params, **FAST[name]}, source)


@pytest.mark.parametrize("name", ["fmm", "rrt_connect", "rrt_star", "prm_star"])
def test_baseline_finds_a_path_through_the_door(name, wall_scene):
    scene = load_scene(str(wall_scene))
    queries = _queries([([-0.3, -0.2], [0.3, -0.2]), ([-0.35, 0.1], [0.3, -0.35])])
    assert not any(c.success for c in judge(scene, queries, [np.stack(q) for q in zip(queries["starts"], queries["goals"])]))
    baseline, params = _baseline(name, wall_scene)
    result = baseline.solve(scene, queries, params, progress=False)
    checks = judge(scene, queries, result.paths)
    assert all(c.success for c in checks), [c.reason for c in checks]
    assert all(np.max(p[:, 1]) > 0 for p in result.paths)     # through the door, not the wall
    assert np.all(result.times > 0)


@pytest.mark.parametrize("name", ["straight_line", "fmm", "rrt_connect", "rrt_star", "prm_star"])
def test_impossible_query_fails_within_its_time_limit(name, tmp_path):
    scene_path = tmp_path / "enclosed.yaml"
    scene_path.write_text(ENCLOSED)
    scene = load_scene(str(scene_path))
    queries = _queries([([-0.3, 0.3], [0.3, 0.3])])
    baseline, params = _baseline(name, scene_path)
    t0 = time.perf_counter()
    result = baseline.solve(scene, queries, params, progress=False)
    wall = time.perf_counter() - t0
    assert not judge(scene, queries, result.paths)[0].success
    limit = getattr(params, "time_limit", 0.0) + getattr(params, "roadmap_time", 0.0)
    assert result.times[0] <= limit + 0.5
    assert wall < limit + 30          # process start-up included


def test_unknown_baseline_params_are_one_line_errors(wall_scene):
    from pnmp.errors import PnmpError

    with pytest.raises(PnmpError, match=r"conf/baselines/rrt_star.yaml.*params: planner"):
        make_baseline("ompl", {"planner": "LazyPRMstar"}, "conf/baselines/rrt_star.yaml")
    with pytest.raises(PnmpError, match="unknown baseline 'nope'"):
        make_baseline("nope", {}, "x.yaml")
    assert BaselineConfig(name="x", type="fmm").params == {}


def test_motion_states_are_tested_coarse_to_fine():
    from pnmp.ompl_planning import coarse_to_fine

    order = coarse_to_fine(7)
    assert order.tolist() == [4, 2, 6, 1, 3, 5, 7]
    assert sorted(coarse_to_fine(100).tolist()) == list(range(1, 101))


@pytest.mark.slow
def test_a_baseline_and_the_comparison_take_a_users_query_file(wall_scene, tmp_path):
    """``pnmp baseline --queries`` plans a user's file as ``evaluate --queries`` does, writing
    ``<baseline>@<file stem>`` beside (not over) the held-out results, and ``pnmp compare --queries`` lines
    the rows up in ``reports/<scene>/<file stem>/``."""
    import json

    from typer.testing import CliRunner

    from pnmp_app.cli import app

    queries = tmp_path / "door.json"   # beside the wall, through the door, and one the straight line cannot do
    queries.write_text(json.dumps({"starts": [[0.3, -0.3], [-0.3, 0.3], [-0.3, -0.3]],
                                   "goals": [[0.3, 0.1], [0.3, 0.3], [0.3, -0.3]]}))
    common = ["--scene", str(wall_scene), "--preset", "smoke", "--queries", str(queries)]
    for name in ("straight_line", "rrt_connect"):
        result = CliRunner().invoke(app, ["baseline", "-b", name, *common])
        assert result.exit_code == 0, result.output
    metrics = {n: json.loads((tmp_path / "metrics" / "wall" / f"{n}@door.json").read_text())
               for n in ("straight_line", "rrt_connect")}
    assert metrics["straight_line"]["n_queries"] == 3 and metrics["straight_line"]["success_rate"] == pytest.approx(2 / 3)
    assert metrics["rrt_connect"]["success_rate"] == 1.0 and metrics["rrt_connect"]["queries"] == str(queries)
    assert not (tmp_path / "metrics" / "wall" / "rrt_connect.json").exists()   # the held-out row is not touched
    assert not (tmp_path / "summary" / "wall").exists()

    result = CliRunner().invoke(app, ["compare", *common, "-m", "straight_line", "-m", "rrt_connect"])
    assert result.exit_code == 0, result.output
    report = json.loads((tmp_path / "reports" / "wall" / "door" / "comparison.json").read_text())
    assert report["queries"] == str(queries)
    assert [(r["method"], r["results"], r["success_rate"]) for r in report["methods"]] == [
        ("straight_line", "straight_line@door", pytest.approx(2 / 3)), ("rrt_connect", "rrt_connect@door", 1.0)]
    assert "every method on the same 3 queries" in (tmp_path / "reports" / "wall" / "door" / "comparison.md").read_text()
    missing = CliRunner().invoke(app, ["compare", *common, "-m", "fmm"])
    assert missing.exit_code == 2 and "run its evaluate or baseline stage --queries" in missing.stderr
