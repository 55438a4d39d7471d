"""Stage ``baseline``: one classical planner on the same held-out queries as the learned methods, judged
by the same success check; metrics, the plotted paths and a picture, logged to MLflow."""

from __future__ import annotations

import numpy as np
from pydantic import BaseModel

from pnmp_app.context import StageContext, result_name
from pnmp_app.results_files import held_out, save_results
from pnmp_app.tracking import log_metrics, stage_run
from pnmp.atomic import write_json
from pnmp.baselines import Baseline, make_baseline
from pnmp_app.baseline_conf import load_baseline_config
from pnmp.planning.judging import Evaluation, judge, straight_solved, summarise
from pnmp_app.queries import QuerySet, unfiltered_metrics, unfiltered_note
from pnmp_app.summary import write_summary


def dropped_success(ctx: StageContext, baseline: Baseline, params: BaseModel, qs: QuerySet) -> np.ndarray:
    """Which of the set's dropped candidates the baseline solves (for ``success_rate_unfiltered``); none
    for a user's query file."""
    if qs.dropped is None or not len(qs.dropped["env"]):
        return np.zeros(0, bool)
    result = baseline.solve(ctx.scene, qs.dropped, params, progress=True)
    return np.array([c.success for c in judge(ctx.scene, qs.dropped, result.paths)])


def run(ctx: StageContext, name: str, queries_file: str | None = None) -> dict[str, float]:
    """The baseline ``name`` on the held-out queries, or on a user's query file (points or MoveIt requests,
    as ``evaluate --queries`` takes), whose results are ``<name>@<file stem>``."""
    cfg, source = load_baseline_config(name, ctx.run)
    baseline, params = make_baseline(cfg.type, cfg.params, source)
    result_as = result_name(name, queries_file)
    header = {"scene": ctx.scene.name, "method": name, "label": cfg.label or name, "kind": "baseline",
              "preset": ctx.run.preset, "queries": queries_file or "held-out"}
    reason = baseline.supports(ctx.scene)
    if reason is not None:
        write_json(ctx.metrics_file(result_as), {**header, "supported": False, "reason": reason})
        if queries_file is None:
            write_summary(ctx, name, {})
        print(f"skipped {name} on {ctx.scene.name}: {reason}")
        return {}
    qs = held_out(ctx, queries_file)
    queries = qs.queries
    logged = {"preset": ctx.run.preset, "evaluate": ctx.run.evaluate.model_dump(),
              "baseline": {"name": name, "type": cfg.type, "params": params.model_dump()}}
    note = (f"{cfg.label or name} (baseline) on {ctx.scene.name}: {len(queries['env'])} "
            f"{'queries from ' + queries_file if queries_file else 'held-out queries'}, {ctx.run.preset} preset")
    with stage_run(ctx, "baseline", method=name, params=logged, note=note) as (client, run_id):
        result = baseline.solve(ctx.scene, queries, params, progress=True)
        checks = judge(ctx.scene, queries, result.paths)
        hard = ~straight_solved(ctx.scene, queries)
        metrics = {**summarise(checks, queries["env"], result.times, hard), **result.extra}
        metrics.update(unfiltered_metrics(qs, np.array([c.success for c in checks]),
                                          dropped_success(ctx, baseline, params, qs)))
        user = {"invalid_queries": list(qs.invalid), "n_queries_invalid": float(len(qs.invalid))} if queries_file else {}
        write_json(ctx.metrics_file(result_as), {**header, "supported": True, **user, **metrics})
        if queries_file is None:   # the held-out queries' row of `dvc metrics show`
            write_summary(ctx, name, metrics)
        log_metrics(client, run_id, metrics)
        save_results(ctx, client, run_id, result_as, queries, Evaluation(metrics, result.paths, checks))
    for line in qs.invalid:
        print(f"invalid, not planned: {line}")
    print(f"wrote {ctx.metrics_file(result_as)}: {name} success rate {metrics['success_rate']:.3f}"
          f"{unfiltered_note(metrics)}, median {metrics['time_s_median'] * 1e3:.1f} ms per query"
          f"{f'; {len(qs.invalid)} invalid' if qs.invalid else ''}")
    return metrics
