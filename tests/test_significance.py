"""Success-rate intervals, the hard subset and paired tests: against values worked out by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pnmp.planning.judging import summarise
from pnmp.planning.metrics import PathCheck
from pnmp.planning.significance import fair_coin_two_sided_p, intervals_overlap, mcnemar_p, wilson_interval


def test_wilson_interval_matches_the_closed_form():
    # 5 of 10: centre 0.5, half width z / (1 + z^2/10) sqrt(0.025 + z^2/400) = 0.2634
    assert wilson_interval(5, 10) == pytest.approx((0.2366, 0.7634), abs=1e-4)
    # 0 of 10 is not the empty interval [0, 0] of p +- z sqrt(p(1-p)/n): its upper end is z^2/(n + z^2)
    low, high = wilson_interval(0, 10)
    assert low == 0 and high == pytest.approx(1.959964**2 / (10 + 1.959964**2))
    assert wilson_interval(10, 10) == pytest.approx((1 - high, 1.0))
    narrow = wilson_interval(190, 200)
    assert narrow[0] < 0.95 < narrow[1] and narrow[1] - narrow[0] < 0.07   # the issue's +-0.03 at n = 200
    assert all(math.isnan(v) for v in wilson_interval(0, 0))
    assert intervals_overlap((0.1, 0.3), (0.3, 0.5)) and not intervals_overlap((0.1, 0.29), (0.3, 0.5))


def test_mcnemar_counts_only_the_queries_where_the_methods_differ():
    a = np.array([True] * 8 + [True] * 92)
    b = np.array([False] * 8 + [True] * 92)
    assert mcnemar_p(a, b) == pytest.approx(2 * 0.5**8)   # 8 discordant queries, all one way
    assert mcnemar_p(a, a) == 1.0 and mcnemar_p(b, a) == mcnemar_p(a, b)
    mixed = a.copy()
    mixed[60:62] = False   # b now solves 2 queries that this one does not: 8 against 2 discordant
    assert mcnemar_p(mixed, b) == pytest.approx(2 * (1 + 10 + 45) / 2**10)   # 2 P(X <= 2), X ~ B(10, 1/2)
    with pytest.raises(ValueError, match="not paired"):
        mcnemar_p(a, b[:10])


def test_the_fair_coin_p_value_is_scipys_exact_binomial_test():
    from scipy.stats import binomtest

    for n in (1, 2, 7, 10, 51, 400):
        for k in {0, 1, n // 3, n // 2, n - 1, n}:
            assert fair_coin_two_sided_p(k, n) == pytest.approx(binomtest(k, n, 0.5).pvalue, rel=1e-9, abs=1e-300)


def test_summarise_reports_the_hard_subset_and_the_spread_over_environments():
    ok = [True, True, False, True, True, True]
    checks = [PathCheck(s, 1.0 + i, 0.1, "ok" if s else "collides") for i, s in enumerate(ok)]
    env = np.array([0, 0, 0, 1, 1, 1])
    hard = np.array([False, True, True, False, False, True])
    times = np.array([0.001, 0.004, 0.006, np.nan, 0.002, 0.008])   # query 3 not timed
    m = summarise(checks, env, times, hard, first=3)
    assert m["success_rate"] == pytest.approx(5 / 6)
    assert (m["success_rate_ci_low"], m["success_rate_ci_high"]) == pytest.approx(wilson_interval(5, 6))
    assert m["success_rate_env_std"] == pytest.approx(np.std([2 / 3, 1.0]))
    assert m["time_s_median"] == pytest.approx(0.004)   # the first three queries' times only
    assert m["hard_n_queries"] == 3 and m["hard_success_rate"] == pytest.approx(2 / 3)
    assert m["hard_length_mean"] == pytest.approx((2.0 + 6.0) / 2)   # queries 1 and 5 solved
    assert m["hard_time_s_median"] == pytest.approx(0.006)   # every timed hard query: 1, 2 and 5
    assert not any(k.startswith("hard_success_rate_env") for k in m)


def test_the_comparison_does_not_rank_rows_whose_intervals_overlap():
    from pnmp_app.compare import ranking_note

    def row(method: str, k: int, n: int = 200) -> dict:
        low, high = wilson_interval(k, n)
        return {"method": method, "label": method.upper(), "success_rate": k / n, "success_rate_ci_low": low,
                "success_rate_ci_high": high}

    rows = [row("a", 190), row("b", 188), row("c", 150)]
    tests = [{"first": "a", "second": "c", "only_first": 40, "only_second": 0, "p_value": 1e-12,
              "intervals_overlap": False}]
    text = "\n".join(ranking_note(rows, tests))
    assert "Highest SR: A, 0.950" in text and "overlaps those of B: not ranked apart" in text
    assert "C" not in text.split("overlaps")[1].split("\n")[0]   # 0.75 is ranked below
    assert "| A | C | 40 | 0 | 1e-12 | no |" in text
    assert ranking_note(rows[:1], []) == []


def test_mlflow_runs_carry_the_rate_with_its_interval_as_a_tag(tmp_path):
    from mlflow import MlflowClient

    from pnmp_app.tracking import Tracker, log_metrics

    uri = f"sqlite:///{tmp_path / 'mlflow.db'}"
    client = MlflowClient(uri)
    run = client.create_run(client.create_experiment("intervals"))
    low, high = wilson_interval(190, 200)
    log_metrics(Tracker(uri), run.info.run_id, {"success_rate": 0.95, "success_rate_ci_low": low,
                                                "success_rate_ci_high": high, "n_queries": 200.0})
    logged = client.get_run(run.info.run_id).data
    assert logged.tags["success_rate_95ci"] == f"0.950 [{low:.3f}, {high:.3f}]"
    assert logged.metrics["success_rate_ci_low"] == pytest.approx(low)
