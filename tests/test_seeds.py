"""Training seeds: a seeded run's config and name, the pipeline's rows for several seeds, and one comparison
row per method over its seeds with paired tests on per-query outcomes."""

from __future__ import annotations

import numpy as np
import pytest

from pnmp.errors import PnmpError
from pnmp.planning.significance import mcnemar_p, paired_p, wilson_interval
from pnmp_app.compare import markdown_table, paired_tests
from pnmp_app.context import make_context, pipeline_rows
from pnmp_app.grid import rows_of
from pnmp_app.seeds import aggregate_seeds, split_seed, with_seed


def test_a_seeded_run_trains_its_own_model_under_its_own_name(wall_scene):
    ctx = with_seed(make_context(str(wall_scene), "smoke", "bellman"), 3)
    assert ctx.method == "bellman.seed3" and ctx.run.model.seed == 3 and ctx.run.train.seed == 3
    assert ctx.model_file.parent.name == "bellman.seed3" and ctx.run.data.seed == 0   # the data is shared
    assert split_seed("bellman.seed3") == ("bellman", 3) and split_seed("bellman.seed3+repair") == ("bellman+repair", 3)
    assert split_seed("bellman") == ("bellman", None) and split_seed("seeded.seedless") == ("seeded.seedless", None)


def test_the_pipeline_rows_name_every_seed_of_every_method(tmp_path):
    params = tmp_path / "params.yaml"
    params.write_text("methods: [a, b]\nseeds: [0, 7]\nexpert_methods: [e]\nbaselines: [rrt]\n")
    assert pipeline_rows("s", params) == ["a.seed0", "a.seed7", "b.seed0", "b.seed7", "e", "rrt"]
    params.write_text("methods: [a]\nseeds: [-1]\nbaselines: [rrt]\n")
    with pytest.raises(PnmpError, match=r"params.yaml: seeds: expected a list of training seeds .*got \[-1\]"):
        pipeline_rows("s", params)


def test_a_grid_of_one_experiment_per_seed_has_the_rows_of_one_experiment_over_every_seed():
    common = {"scenes": ["arm"], "baselines": ["rrt"], "expert_methods": []}
    per_seed = [{**common, "methods": [m], "seeds": [k]} for m in ("a", "b") for k in (0, 1)]
    per_method = [{**common, "methods": [m], "seeds": [0, 1]} for m in ("a", "b")]
    assert rows_of(per_seed) == rows_of(per_method) == {"arm": ["a.seed0", "a.seed1", "b.seed0", "b.seed1", "rrt"]}


def _row(method: str, solved: np.ndarray, train_time: float) -> dict:
    n, k = len(solved), int(solved.sum())
    low, high = wilson_interval(k, n)
    return {"method": method, "label": method.split(".")[0].upper(), "kind": "learned", "supported": True,
            "success_rate": k / n, "success_rate_ci_low": low, "success_rate_ci_high": high,
            "n_queries": float(n), "train_time_s": train_time, "time_s_median": 0.002}


def test_a_method_over_its_seeds_is_one_row_with_mean_std_and_paired_tests():
    rng = np.random.default_rng(0)
    a = {f"a.seed{k}": rng.random(100) < 0.9 for k in range(3)}
    b = rng.random(100) < 0.6
    rows = [_row(m, s, 100.0 + 10 * i) for i, (m, s) in enumerate(a.items())] + [_row("rrt", b, float("nan"))]
    outcomes = {**a, "rrt": b}
    merged = aggregate_seeds(rows, outcomes)
    assert [r["method"] for r in merged] == ["a", "rrt"]
    row = merged[0]
    rates = [s.mean() for s in a.values()]
    assert row["seeds"] == [0, 1, 2] and row["success_rate"] == pytest.approx(np.mean(rates))
    assert row["success_rate_std"] == pytest.approx(np.std(rates, ddof=1))
    assert row["success_rate_per_seed"] == pytest.approx(rates) and row["train_time_s_per_seed"] == [100, 110, 120]
    np.testing.assert_allclose(outcomes["a"], np.mean(list(a.values()), axis=0))   # the share of seeds per query
    tests = paired_tests(merged, outcomes)
    assert len(tests) == 1 and tests[0]["p_value"] < 1e-3   # 0.9 against 0.6 on 100 queries
    table = markdown_table(merged, "s", None, tests)
    assert "A, seeds 0, 1, 2: SR " + ", ".join(f"{r:.3f}" for r in rates) in table
    assert f"{np.mean(rates):.3f} ± {np.std(rates, ddof=1):.3f} [" in table


def test_the_paired_test_is_mcnemars_for_single_runs_and_a_sign_flip_test_over_seeds():
    a = np.array([1.0] * 30 + [0.0] * 70)
    b = np.array([1.0] * 22 + [0.0] * 78)
    assert paired_p(a, b) == mcnemar_p(a.astype(bool), b.astype(bool))
    shares = np.array([2 / 3] * 30 + [0.0] * 70)
    assert paired_p(shares, shares) == 1.0
    same = paired_p(np.array([1 / 3, 2 / 3] * 50), np.array([2 / 3, 1 / 3] * 50))   # as often better as worse
    assert same > 0.5 and paired_p(shares, np.zeros(100)) < 1e-3
