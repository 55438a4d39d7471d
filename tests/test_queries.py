"""Feasible query sets (``pnmp queries``): a candidate that no planner can connect is dropped and counted, a
connected one is kept with its witness length, the set does not depend on the number of workers, and the
stages read the cached file (or say in one line how to write it)."""

from __future__ import annotations

import numpy as np
import pytest
from typer.testing import CliRunner

from conftest import ENCLOSED
from pnmp.ompl_planning import solve_seeded
from pnmp.data.sampling import candidate_queries, sample_queries
from pnmp.errors import PnmpError
from pnmp.planning.judging import judge
from pnmp.planning.feasible import candidate_seed, feasible_queries
from pnmp.planning.metrics import check_path, segments_free
from pnmp_app import baseline, queries
from pnmp_app.cli import app
from pnmp_app.context import make_context

SETS = ["evaluate.clearance=0.02", "evaluate.seed=0"]   # ends inside the room too; kept paths with detours


def _inside(q: np.ndarray) -> np.ndarray:
    return np.all(np.abs(q - 0.3) < 0.13, axis=1)


@pytest.fixture
def enclosed(tmp_path):
    path = tmp_path / "enclosed.yaml"
    path.write_text(ENCLOSED)
    return path


def _data(ctx) -> dict[str, np.ndarray]:
    with np.load(ctx.queries_file) as data:
        return {k: data[k] for k in data.files}


def test_unconnected_candidates_are_dropped_and_counted_and_kept_ones_carry_their_witness(enclosed):
    ctx = make_context(str(enclosed), "smoke", None, SETS)
    n = ctx.run.evaluate.queries_per_env
    metrics = queries.run(ctx)
    data = _data(ctx)
    k = len(data["env"])
    starts, goals = candidate_queries(ctx.scene, 0, n, 4 * n, 0, 0.02)
    np.testing.assert_array_equal(data["starts"], starts[:k])   # the candidates in draw order
    np.testing.assert_array_equal(data["goals"], goals[:k])
    same_side = _inside(starts[:k]) == _inside(goals[:k])
    np.testing.assert_array_equal(data["kept"], same_side)      # dropped exactly when no path exists
    assert data["kept"].sum() == n and data["kept"][-1] and (~same_side).any()
    np.testing.assert_array_equal(data["unfiltered"], np.arange(k) < n)
    assert metrics["queries_dropped"] == (~same_side).sum() and metrics["queries_candidates"] == k
    assert metrics["queries_dropped_unfiltered"] == (~same_side[:n]).sum()
    assert np.isnan(data["witness_length"][~data["kept"]]).all()

    params = queries.witness_params(ctx)
    straight = segments_free(ctx.scene, np.zeros(k, np.int64), starts[:k], goals[:k])
    for i in np.flatnonzero(data["kept"]):
        direct = np.linalg.norm(goals[i] - starts[i])
        if straight[i]:                                          # simplified to the segment itself
            assert data["witness_length"][i] == pytest.approx(direct, rel=1e-9)
        else:
            assert data["witness_length"][i] > direct
    i = int(np.flatnonzero(data["kept"] & ~straight)[0])        # the same seeded planner, the same path
    path, _ = solve_seeded(ctx.scene, 0, starts[i], goals[i], params, candidate_seed(params.seed, 0, i))
    check = check_path(ctx.scene, 0, path, starts[i], goals[i])
    assert check.success and check.length == data["witness_length"][i]


def test_the_kept_queries_do_not_depend_on_the_number_of_workers(enclosed):
    ctx = make_context(str(enclosed), "smoke", None, SETS)
    starts, goals = candidate_queries(ctx.scene, 0, 4, 16, 7, 0.02)
    params = queries.witness_params(ctx)
    one, two = (feasible_queries(ctx.scene, [starts], [goals], 4, params.model_copy(update={"workers": w}))[0]
                for w in (1, 2))
    np.testing.assert_array_equal(one.connected, two.connected)
    np.testing.assert_array_equal(one.length, two.length)
    np.testing.assert_array_equal(one.connected, (_inside(starts) == _inside(goals))[: len(one.connected)])


@pytest.mark.slow
def test_stages_read_the_cached_set_and_report_the_unfiltered_success_rate(enclosed):
    ctx = make_context(str(enclosed), "smoke", None, SETS)
    queries.run(ctx)
    data = _data(ctx)
    metrics = baseline.run(ctx, "straight_line")
    kept = {key: data[key][data["kept"]] for key in ("starts", "goals", "env")}
    ok = [c.success for c in judge(ctx.scene, kept, [np.stack(q) for q in zip(kept["starts"], kept["goals"])])]
    assert metrics["n_queries"] == len(ok) and metrics["success_rate"] == np.mean(ok)
    old = sample_queries(ctx.scene, ctx.run.evaluate.queries_per_env, ctx.run.evaluate.seed, 0.02)
    old_ok = [c.success for c in judge(ctx.scene, old, [np.stack(q) for q in zip(old["starts"], old["goals"])])]
    assert metrics["success_rate_unfiltered"] == np.mean(old_ok)   # the figure of the set before filtering
    assert metrics["queries_dropped"] == (~data["kept"]).sum() > 0

    runner = CliRunner()
    stale = runner.invoke(app, ["baseline", "-s", str(enclosed), "-p", "smoke", "-b", "straight_line"])
    assert stale.exit_code == 2 and stale.output.count("\n") == 1
    assert "meta.settings.clearance: written for 0.02, this run needs 0.1" in stale.output
    assert f"`pnmp queries --scene {enclosed} --preset smoke`" in stale.output

    off = make_context(str(enclosed), "smoke", None, [*SETS, "evaluate.feasible.enabled=false"])
    assert queries.run(off)["queries_dropped"] == 0
    data = _data(off)
    assert data["kept"].all() and data["unfiltered"].all() and np.isnan(data["witness_length"]).all()
    np.testing.assert_array_equal(data["starts"], old["starts"])
    np.testing.assert_array_equal(data["goals"], old["goals"])


def test_a_missing_query_set_and_a_witness_that_is_no_planner_are_one_line_errors(wall_scene):
    runner = CliRunner()
    out = runner.invoke(app, ["baseline", "-b", "straight_line", "-s", str(wall_scene), "-p", "smoke"])
    assert out.exit_code == 2 and out.output.count("\n") == 1, out.output
    assert "queries.npz: the output of `pnmp queries` not found" in out.output
    assert f"(run `pnmp queries --scene {wall_scene} --preset smoke` first)" in out.output
    bad = runner.invoke(app, ["queries", "-s", str(wall_scene), "-p", "smoke", "--set", "evaluate.feasible.planner=fmm"])
    assert bad.exit_code == 2 and "evaluate.feasible.planner: 'fmm' is a baseline of type 'fmm'" in bad.output
    bad = runner.invoke(app, ["queries", "-s", str(wall_scene), "-p", "smoke", "--set", "evaluate.feasible.time_limit=0"])
    assert bad.exit_code == 2 and "evaluate.feasible.time_limit" in bad.output


def test_the_command_an_error_names_calls_the_scene_as_the_user_did(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)   # a project without data: the packaged conf/, an empty data/
    out = CliRunner().invoke(app, ["train", "-s", "demo2d", "-p", "smoke"])
    assert out.exit_code == 2 and "(run `pnmp sample --scene demo2d --preset smoke` first)" in out.output, out.output


def test_hard_only_keeps_candidates_the_straight_segment_fails_and_counts_the_draws(wall_scene):
    ctx = make_context(str(wall_scene), "smoke", None, ["evaluate.hard_only=true", "evaluate.feasible.enabled=false"])
    n = ctx.run.evaluate.queries_per_env
    metrics = queries.run(ctx)
    data = _data(ctx)
    assert len(data["env"]) == n and data["kept"].all()
    assert not segments_free(ctx.scene, data["env"], data["starts"], data["goals"]).any()   # each needs planning
    assert metrics["candidates_drawn"] > n   # the easy ones were drawn and passed over
    with pytest.raises(PnmpError, match=r"settings\.hard_only: written for True, this run needs None"):
        queries.load(make_context(str(wall_scene), "smoke", None, ["evaluate.feasible.enabled=false"]))
