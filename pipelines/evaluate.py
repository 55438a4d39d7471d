"""Stage ``evaluate``: plan held-out (or user) queries with the trained model; metrics and a path picture."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from pipelines.context import StageContext, device
from pipelines.tracking import log_metrics, stage_run
from pnmp.atomic import write_json
from pnmp.data.sampling import sample_queries
from pnmp.model.checkpoint import load_time_field
from pnmp.planning.evaluation import evaluate_neural
from pnmp.planning.queries import load_queries
from pnmp.viz.paths import path_picture
from pnmp.viz.save import save_png


def query_set(ctx: StageContext, queries_file: str | None) -> dict[str, np.ndarray]:
    if queries_file:
        return load_queries(queries_file, ctx.scene)
    cfg = ctx.run.evaluate
    clearance = cfg.clearance if cfg.clearance is not None else ctx.scene.d_max
    return sample_queries(ctx.scene, cfg.queries_per_env, cfg.seed, clearance)


def run(ctx: StageContext, queries_file: str | None = None) -> dict[str, float]:
    queries = query_set(ctx, queries_file)
    field, meta = load_time_field(ctx.model_file, device())
    with stage_run(ctx, "evaluate") as (client, run_id):
        ev = evaluate_neural(ctx.scene, field, queries, ctx.scene.config.planner, ctx.run.evaluate.single_query_samples,
                             progress=True)
        metrics = {**ev.metrics, "train_time_s": float(meta.get("train_time_s", float("nan")))}
        metrics_file = ctx.metrics_dir / f"{ctx.method}.json"
        write_json(metrics_file, {"scene": ctx.scene.name, "method": ctx.method, "preset": ctx.run.preset,
                                  "queries": queries_file or "held-out", **metrics})
        log_metrics(client, run_id, metrics)
        client.log_artifact(run_id, str(metrics_file), "metrics")
        picture = save_paths_picture(ctx, queries, ev)
        client.log_artifact(run_id, str(picture), "plots")
    print(f"wrote {metrics_file}: success rate {metrics['success_rate']:.3f} "
          f"(straight line {metrics['straight_line_success_rate']:.3f}) on {len(queries['env'])} queries")
    return metrics


def save_paths_picture(ctx: StageContext, queries: dict[str, np.ndarray], ev) -> Path:
    env0 = int(queries["env"][0])
    idx = [i for i in np.flatnonzero(queries["env"] == env0)][: ctx.run.evaluate.plot_queries]
    paths = [ev.paths[i] if ev.paths[i] is not None else np.stack([queries["starts"][i], queries["goals"][i]])
             for i in idx]
    ok = [ev.checks[i].success for i in idx]
    sr = ev.metrics["success_rate"]
    fig = path_picture(ctx.scene, env0, paths, ok, f"{ctx.method}, SR {sr:.2f} (red: failed; straight if none)")
    return save_png(fig, ctx.plots_dir / f"{ctx.method}_paths.png")
