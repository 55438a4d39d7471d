"""Stage ``evaluate``: plan the held-out queries (``pnmp queries``; or a user's) with the trained model;
metrics and a path picture."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from pnmp_app.context import StageContext
from pnmp_app.trained import answering_model, trained_field
from pnmp_app.results_files import held_out, save_results
from pnmp_app.tracking import log_metrics, stage_run
from pnmp.atomic import write_json
from pnmp_app.baseline_conf import fmm_grid
from pnmp_app.queries import QuerySet, unfiltered_metrics, unfiltered_note
from pnmp_app.summary import write_summary
from pnmp.model.network import TimeField
from pnmp.planning.evaluation import evaluate_neural
from pnmp.planning.judging import Evaluation
from pnmp.planning.field_error import ReferenceTimes, field_error, field_error_supported, fmm_reference
from pnmp.planning.planner_config import PlannerSpec, planner_spec


def query_set(ctx: StageContext, queries_file: str | None) -> dict[str, np.ndarray]:
    """The queries that ``success_rate`` is measured on (:func:`held_out`'s kept ones)."""
    return held_out(ctx, queries_file).queries


def field_reference(ctx: StageContext) -> list[ReferenceTimes] | None:
    """FMM's times that the field error compares with, or None where FMM cannot grid the scene."""
    return fmm_reference(ctx.scene, ctx.run.field_error, fmm_grid(ctx)) if field_error_supported(ctx.scene) else None


def run_planner(ctx: StageContext) -> PlannerSpec:
    """The scene's planner with the method's and then the run's ``evaluate.planner`` changes; a bad key is a
    one-line error naming the file."""
    return planner_spec(ctx.scene.config, ctx.scene.source, ctx.run)


def without_repair(planner: PlannerSpec, smoothing: bool = True) -> PlannerSpec:
    """``planner`` without the repairing planner (and without smoothing when ``smoothing`` is False): what
    success alone needs, since neither changes the method's own verdicts."""
    smooth = smoothing and planner.smoothing.enabled
    return planner.model_copy(update={"repair": planner.repair.model_copy(update={"enabled": False}),
                                      "smoothing": planner.smoothing.model_copy(update={"enabled": smooth})})


def measure(ctx: StageContext, field: TimeField, queries: dict[str, np.ndarray], single_query_samples: int,
            reference: list[ReferenceTimes] | None, progress: bool = False,
            planner: PlannerSpec | None = None) -> tuple[Evaluation, dict[str, float]]:
    """Plan ``queries`` with ``field`` by ``planner`` (default: the run's) and judge the paths
    (``evaluate_neural``), plus the field error ``field_mae`` against ``reference`` when given."""
    ev = evaluate_neural(ctx.scene, field, queries, planner or run_planner(ctx), single_query_samples, progress)
    metrics = dict(ev.metrics)
    if reference is not None:
        metrics["field_mae"] = field_error(field, reference)
    return ev, metrics


def dropped_success(ctx: StageContext, field: TimeField, qs: QuerySet) -> np.ndarray:
    """Which of the set's dropped candidates ``field`` solves (for ``success_rate_unfiltered``)."""
    if qs.dropped is None or not len(qs.dropped["env"]):
        return np.zeros(0, bool)
    ev, _ = measure(ctx, field, qs.dropped, 0, None, planner=without_repair(run_planner(ctx), smoothing=False))
    return np.array([c.success for c in ev.checks])


def run(ctx: StageContext, queries_file: str | None = None, model: str | None = None) -> dict[str, float]:
    """Plan the held-out queries (or ``queries_file``'s) with the method's model, or with the
    environment-conditioned model ``model`` trained on any scene (its results under ``<method>@<that scene>``)."""
    run_planner(ctx)   # the planner's settings checked before the queries and the model
    qs = held_out(ctx, queries_file) if queries_file else None   # a user's file is checked before the model
    field, meta = trained_field(ctx, Path(model) if model else None, foreign=model is not None)
    qs = qs or held_out(ctx, None)
    queries = qs.queries
    answered = answering_model(model, meta)
    by = f" by {model} (trained on {answered['trained_on']}, {answered['trained_envs']} environments)" if model else ""
    note = (f"{ctx.run.method.label or ctx.method} evaluated on {ctx.scene.name}{by}: {len(queries['env'])} "
            f"{'queries from ' + queries_file if queries_file else 'held-out queries'}, {ctx.run.preset} preset")
    with stage_run(ctx, "evaluate", note=note) as (client, run_id):
        reference = field_reference(ctx) if queries_file is None else None
        ev, metrics = measure(ctx, field, queries, ctx.run.evaluate.single_query_samples, reference, progress=True)
        solved = np.array([c.success for c in ev.checks])
        metrics.update(unfiltered_metrics(qs, solved, dropped_success(ctx, field, qs)))
        metrics["train_time_s"] = float(meta.get("train_time_s", float("nan")))
        if meta.get("encoding_s") is not None:   # an environment-conditioned model's grids, per environment
            metrics["encoding_s"] = float(meta["encoding_s"])
        user = {"invalid_queries": list(qs.invalid)} if queries_file else {}   # requests not planned, and why
        if queries_file:
            metrics["n_queries_invalid"] = float(len(qs.invalid))
        name = ctx.result_name(queries_file, answered.get("trained_on"))
        if run_id is not None:
            for key, value in answered.items():
                client.set_tag(run_id, key, str(value))
        metrics_file = ctx.metrics_file(name)
        write_json(metrics_file, {"scene": ctx.scene.name, "method": ctx.method, "label": ctx.run.method.label or ctx.method,
                                  "kind": "learned", "supported": True, "preset": ctx.run.preset,
                                  "data_stages": ctx.data_stages(), **user, **answered,
                                  "queries": queries_file or "held-out", **metrics})
        if queries_file is None and model is None:   # the held-out queries' row of `dvc metrics show`
            write_summary(ctx, name, metrics)
        log_metrics(client, run_id, metrics)
        save_results(ctx, client, run_id, name, queries, ev)
    for line in qs.invalid:
        print(f"invalid, not planned: {line}")
    print(f"wrote {metrics_file}: success rate {metrics['success_rate']:.3f} "
          f"(straight line {metrics['straight_line_success_rate']:.3f}) on {len(queries['env'])} queries"
          f"{unfiltered_note(metrics)}{f'; {len(qs.invalid)} invalid' if qs.invalid else ''}")
    return metrics
