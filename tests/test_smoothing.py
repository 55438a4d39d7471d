"""Shortcut smoothing and the repairing planner on the wall scene: smoothed paths stay successful by the shared
check, failed ones stay failed, repair joins a colliding middle with RRT-Connect, and both are reported
as metrics and rows of their own."""

from __future__ import annotations

import time

import numpy as np
import pytest

from pnmp.errors import PnmpError
from pnmp.planning.evaluation import postprocess
from pnmp.planning.judging import Evaluation, judge, summarise
from pnmp.planning.metrics import check_path
from pnmp.polyline import densify
from pnmp.planning.planner import PlanResult
from pnmp.planning.planner_config import PlannerSpec, planner_spec
from pnmp.planning.repair import RepairSpec, free_ends, repair
from pnmp.planning.smoothing import SmoothingSpec, shortcut
from pnmp_app.compare import derived_rows
from pnmp_app.conf import load_run_config, load_scene, load_scene_config

START, GOAL = np.array([-0.3, -0.2]), np.array([0.3, -0.2])   # the wall x in [-0.06, 0.06], y < 0 between them
# around the wall through the door (y > 0), zig-zagging; densified to many vertices as a planner's path is
ZIGZAG = densify(np.array([START, [-0.35, 0.1], [-0.15, 0.05], [-0.1, 0.3], [0.0, 0.12], [0.1, 0.35],
                           [0.15, 0.05], [0.35, 0.1], GOAL]), 0.01)
THROUGH = densify(np.stack([START, GOAL]), 0.01)            # straight through the wall
SPEC = SmoothingSpec(time_budget_s=0.5, max_rounds=100)


@pytest.fixture
def scene(wall_scene):
    return load_scene(str(wall_scene))


def _length(path):
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())


def test_zigzag_around_the_wall_gets_shorter_and_stays_successful(scene):
    raw = check_path(scene, 0, ZIGZAG, START, GOAL)
    assert raw.success and len(ZIGZAG) > 100
    out = shortcut(scene, [ZIGZAG], np.zeros(1, int), SPEC)
    path = out.paths[0]
    check = check_path(scene, 0, path, START, GOAL)
    assert out.smoothed[0] and check.success, check.reason
    assert np.array_equal(path[0], START) and np.array_equal(path[-1], GOAL)
    # the shortest path bends at the wall's top corners (+-0.06, 0): 2 * |(0.24, 0.2)| + 0.12 = 0.745
    assert 0.745 < check.length < 0.8 < raw.length and len(path) < 12


def test_random_paths_hugging_the_corners_stay_successful(scene):
    """Random shortcuts cut corners closely: the pieces of segments they leave from and join are tested too
    (without that, about one path in six of these clipped a corner between the tested points)."""
    rng = np.random.default_rng(1)
    paths, starts, goals = [], [], []
    while len(paths) < 60:
        s, g = rng.uniform([-0.45, -0.45], [-0.1, -0.05]), rng.uniform([0.1, -0.45], [0.45, -0.05])
        corners = rng.uniform([-0.12, 0.005], [-0.065, 0.05]), rng.uniform([0.065, 0.005], [0.12, 0.05])
        path = densify(np.array([s, *corners, g]), 0.015)
        if check_path(scene, 0, path, s, g).success:
            paths, starts, goals = [*paths, path], [*starts, s], [*goals, g]
    queries = {"starts": np.array(starts), "goals": np.array(goals), "env": np.zeros(60, int)}
    out = shortcut(scene, paths, queries["env"], SmoothingSpec(time_budget_s=1.0, max_rounds=300))
    checks = judge(scene, queries, out.paths)
    assert all(c.success for c in checks), [c.reason for c in checks if not c.success]
    assert np.mean([c.length for c in checks]) < np.mean([_length(p) for p in paths]) - 0.05


def test_a_path_with_a_visible_goal_collapses_to_two_points(scene):
    start, goal = np.array([-0.4, 0.3]), np.array([0.4, 0.3])   # above the wall
    wiggle = np.stack([np.linspace(-0.4, 0.4, 41), 0.3 + 0.08 * np.sin(np.linspace(0, 6 * np.pi, 41))], 1)
    wiggle[-1] = goal
    out = shortcut(scene, [wiggle], np.zeros(1, int), SmoothingSpec(max_rounds=0))   # the greedy pass alone
    assert np.array_equal(out.paths[0], np.stack([start, goal]))
    assert check_path(scene, 0, out.paths[0], start, goal).success


def test_a_colliding_path_is_never_made_successful(scene):
    start, goal = np.array([-0.3, 0.2]), np.array([0.3, 0.2])
    dip = densify(np.array([start, [0.0, -0.1], goal]), 0.01)   # one detour into the wall; the straight line is free
    paths = [dip, THROUGH, None, ZIGZAG]
    starts, goals = np.array([start, START, START, START]), np.array([goal, GOAL, GOAL, GOAL])
    queries = {"starts": starts, "goals": goals, "env": np.zeros(4, int)}
    before = [c.success for c in judge(scene, queries, paths)]
    out = shortcut(scene, paths, queries["env"], SPEC)   # batched: failed, failed, none and a good one together
    after = [c.success for c in judge(scene, queries, out.paths)]
    assert before == after == [False, False, False, True]
    assert out.paths[0] is dip and out.paths[1] is THROUGH and out.paths[2] is None
    assert list(out.smoothed) == [False, False, False, True]


def test_the_time_budget_is_respected(scene):
    long = densify(ZIGZAG, 0.001)   # thousands of vertices
    q = 10
    spec = SmoothingSpec(time_budget_s=0.002, max_rounds=1_000_000)
    t0 = time.perf_counter()
    out = shortcut(scene, [long] * q, np.zeros(q, int), spec, valid=np.ones(q, bool))   # as evaluation does
    assert time.perf_counter() - t0 < q * spec.time_budget_s + 0.2   # the budget plus about one round's test
    queries = {"starts": np.tile(START, (q, 1)), "goals": np.tile(GOAL, (q, 1)), "env": np.zeros(q, int)}
    assert all(c.success for c in judge(scene, queries, out.paths))


def test_repair_joins_a_colliding_middle_with_rrt_connect(scene):
    assert free_ends(np.array([True, True, False, True, False, True])) == (2, 5)
    paths = [THROUGH, ZIGZAG]
    out = repair(scene, paths, np.array([START, START]), np.array([GOAL, GOAL]), np.zeros(2, int),
                 np.array([True, False]), RepairSpec(time_limit_s=1.0), SPEC)
    check = check_path(scene, 0, out.paths[0], START, GOAL)
    assert check.success, check.reason
    assert out.by_rrt[0] and out.joined[0] and out.paths[1] is ZIGZAG and list(out.tried) == [True, False]
    assert out.paths[0][:, 1].max() > 0   # through the door
    assert out.seconds[0] > 0 and out.seconds[1] == 0


def test_postprocess_reports_smoothed_and_repaired_rows(scene):
    paths = [ZIGZAG, THROUGH, ZIGZAG[::-1]]
    queries = {"starts": np.array([START, START, GOAL]), "goals": np.array([GOAL, GOAL, START]), "env": np.zeros(3, int)}
    planned = PlanResult(paths, np.array([True, True, False]), np.zeros(3, int), np.zeros(3, int))
    shown = [paths[0], paths[1], None]   # the third did not finish: evaluation sees no path
    checks = judge(scene, queries, shown)
    single = np.array([0.01, 0.02, np.nan])   # the third query not planned alone
    smoothing = np.array([0.004, 0.006, np.nan])   # and each path smoothed right after its planning
    metrics = {**summarise(checks, queries["env"], single), "time_s_batched_per_query": 0.01}
    spec = PlannerSpec(smoothing=SPEC, repair=RepairSpec(enabled=True, time_limit_s=1.0))
    ev = postprocess(scene, queries, Evaluation(metrics, shown, checks, planned, single, smoothing_times=smoothing), spec)
    m = ev.metrics
    assert m["success_rate"] == pytest.approx(1 / 3) and m["length_mean"] < 0.8 < m["length_mean_raw"]
    assert m["time_s_mean_raw"] == pytest.approx(0.015) and m["smoothing_time_s_mean"] == pytest.approx(0.005)
    assert m["time_s_mean"] == pytest.approx(0.02)   # planning and smoothing, per query timed alone
    with pytest.raises(ValueError, match="without their smoothing"):
        postprocess(scene, queries, Evaluation(metrics, shown, checks, planned, single), spec)
    assert m["time_s_batched_per_query"] > 0.01 and m["smoothing_reverted"] == 0
    assert m["repair_success_rate"] == 1 and m["repair_needed_rate"] == pytest.approx(2 / 3)
    assert m["repair_fixed_rate"] == 1 and m["repair_length_mean"] < 0.8 and 0 < m["repair_time_share"] < 1
    assert check_path(scene, 0, ev.paths[0], START, GOAL).success and ev.paths[1] is THROUGH   # the row stays pure
    rows = derived_rows({"method": "m", "label": "M", "kind": "learned", "field_mae": 0.1, **m})
    assert len(rows) == 1 and rows[0]["method"] == "m+repair" and rows[0]["label"] == "M + repair"
    assert rows[0]["success_rate"] == 1 and rows[0]["field_mae"] == 0.1 and rows[0]["time_s_mean"] > m["time_s_mean"]
    assert derived_rows({"method": "m", "label": "M", **metrics}) == []


def test_smoothing_and_repair_are_set_per_method_and_by_set(wall_scene):
    config, path = load_scene_config(str(wall_scene))
    run = load_run_config(config, path, "smoke", "bellman", ["method.planner.smoothing.time_budget_s=0.05",
                                                             "evaluate.planner.smoothing.enabled=false",
                                                             "evaluate.planner.repair.enabled=true"])
    spec = planner_spec(config, path, run)
    assert spec.smoothing == SmoothingSpec(enabled=False, time_budget_s=0.05) and spec.repair.enabled
    assert spec.step.fallback.directions == 8   # the method's other planner keys kept
    assert PlannerSpec().smoothing.enabled and not PlannerSpec().repair.enabled
    run = load_run_config(config, path, "smoke", "bellman", ["evaluate.planner.smoothing.rounds=3"])
    with pytest.raises(PnmpError, match=r"smoothing\.rounds: unknown key"):
        planner_spec(config, path, run)
