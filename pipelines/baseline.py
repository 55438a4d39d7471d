"""Stage ``baseline``: one classical planner on the same held-out queries as the learned methods, judged
by the same success check; metrics, the plotted paths and a picture, logged to MLflow."""

from __future__ import annotations

import numpy as np
from pydantic import BaseModel

from pnmp_app.context import StageContext
from pnmp_app.evaluate import held_out, save_results
from pnmp_app.tracking import log_metrics, stage_run
from pnmp.atomic import write_json
from pnmp.baselines import Baseline, make_baseline
from pnmp_app.conf import load_baseline_config
from pnmp.planning.evaluation import Evaluation, judge, summarise
from pnmp_app.queries import QuerySet, unfiltered_metrics, unfiltered_note
from pnmp_app.summary import write_summary


def dropped_success(ctx: StageContext, baseline: Baseline, params: BaseModel, qs: QuerySet) -> np.ndarray:
    """Which of the set's dropped candidates the baseline solves (for ``success_rate_unfiltered``)."""
    if not len(qs.dropped["env"]):
        return np.zeros(0, bool)
    result = baseline.solve(ctx.scene, qs.dropped, params, progress=True)
    return np.array([c.success for c in judge(ctx.scene, qs.dropped, result.paths)])


def run(ctx: StageContext, name: str) -> dict[str, float]:
    cfg, source = load_baseline_config(name, ctx.run)
    baseline, params = make_baseline(cfg.type, cfg.params, source)
    header = {"scene": ctx.scene.name, "method": name, "label": cfg.label or name, "kind": "baseline",
              "preset": ctx.run.preset}
    reason = baseline.supports(ctx.scene)
    if reason is not None:
        write_json(ctx.metrics_file(name), {**header, "supported": False, "reason": reason})
        write_summary(ctx, name, {})
        print(f"skipped {name} on {ctx.scene.name}: {reason}")
        return {}
    qs = held_out(ctx, None)
    queries = qs.queries
    logged = {"preset": ctx.run.preset, "evaluate": ctx.run.evaluate.model_dump(),
              "baseline": {"name": name, "type": cfg.type, "params": params.model_dump()}}
    note = (f"{cfg.label or name} (baseline) on {ctx.scene.name}: {len(queries['env'])} held-out queries, "
            f"{ctx.run.preset} preset")
    with stage_run(ctx, "baseline", method=name, params=logged, note=note) as (client, run_id):
        result = baseline.solve(ctx.scene, queries, params, progress=True)
        checks = judge(ctx.scene, queries, result.paths)
        metrics = {**summarise(checks, queries["env"], result.times), **result.extra}
        metrics.update(unfiltered_metrics(qs, np.array([c.success for c in checks]),
                                          dropped_success(ctx, baseline, params, qs)))
        write_json(ctx.metrics_file(name), {**header, "supported": True, **metrics})
        write_summary(ctx, name, metrics)
        log_metrics(client, run_id, metrics)
        save_results(ctx, client, run_id, name, queries, Evaluation(metrics, result.paths, checks))
    print(f"wrote {ctx.metrics_file(name)}: {name} success rate {metrics['success_rate']:.3f}"
          f"{unfiltered_note(metrics)}, median {metrics['time_s_median'] * 1e3:.1f} ms per query")
    return metrics
