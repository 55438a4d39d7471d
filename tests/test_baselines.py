"""Each baseline on a tiny scene: a path it finds passes the shared success check, and a query that
cannot be solved fails cleanly within its time limit."""

from __future__ import annotations

import time

import numpy as np
import pytest

from conftest import ENCLOSED
from pnmp.baselines import make_baseline
from pnmp.config import BaselineConfig
from pnmp_app.conf import load_baseline_config, load_run_config, load_scene_config
from pnmp.planning.evaluation import judge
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
