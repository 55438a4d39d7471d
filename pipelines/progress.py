"""Stage ``progress``: success rate against training wall-clock time, from the field snapshots that
training writes every ``train.snapshot_every_s`` seconds (``pnmp.training.snapshots``).

Every snapshot is measured by the evaluate stage's own :func:`pipelines.evaluate.measure` on the same
held-out queries and the same FMM reference for the field error, smoothing included and the repairing
planner left out; per-query latency is the batched time (single-query timing is the evaluate stage's
job). Rows go to ``metrics/<scene>/<method>_progress.json`` and to MLflow as ``<metric>_vs_train_s`` at
step = training seconds, in a ``<method>/progress`` run.
"""

from __future__ import annotations

from pathlib import Path

from pnmp.bars import track
from pnmp_app.context import StageContext
from pnmp_app.trained import trained_field
from pnmp_app.evaluate import field_reference, measure, query_set, run_planner, without_repair
from pnmp_app.tracking import log_artifact_as, log_metrics, stage_run
from pnmp.atomic import write_json
from pnmp.errors import PnmpError
from pnmp.model.checkpoint import snapshot_files

SNAPSHOT_KEYS = ("train_time_s", "epochs", "global_step", "alpha")
METRIC_KEYS = ("success_rate", "field_mae", "length_mean", "margin_mean", "reached_rate", "time_s_batched_per_query")
LOGGED = ("success_rate", "field_mae", "length_mean")


def snapshots(ctx: StageContext) -> list[Path]:
    """The scene's and method's snapshot files, in order of training time; a one-line error when none."""
    files = snapshot_files(ctx.snapshot_dir)
    if not files:
        raise PnmpError(f"{ctx.snapshot_dir}: no field snapshots (train with --set train.snapshot_every_s=SECONDS "
                        f"or a preset that sets it)")
    return files


def run(ctx: StageContext) -> list[dict[str, float]]:
    files = snapshots(ctx)
    queries = query_set(ctx, None)
    reference = field_reference(ctx)
    rows = []
    note = (f"{ctx.method}'s {len(files)} training snapshots evaluated on {ctx.scene.name}: "
            f"{len(queries['env'])} held-out queries, {ctx.run.preset} preset")
    with stage_run(ctx, "progress", note=note) as (client, run_id):
        for path in track(files, description=f"evaluating {len(files)} snapshots of {ctx.method}"):
            field, meta = trained_field(ctx, path)
            ev, metrics = measure(ctx, field, queries, 0, reference, planner=without_repair(run_planner(ctx)))
            row = {"snapshot": path.name, **{k: meta[k] for k in SNAPSHOT_KEYS},
                   **{k: metrics[k] for k in METRIC_KEYS if k in metrics}}
            rows.append(row)
            step = int(round(row["train_time_s"]))
            log_metrics(client, run_id, {f"{k}_vs_train_s": row[k] for k in LOGGED if k in row}, step=step)
        out = ctx.progress_file(ctx.method)
        write_json(out, {"scene": ctx.scene.name, "method": ctx.method, "label": ctx.run.method.label or ctx.method,
                         "preset": ctx.run.preset, "n_queries": len(queries["env"]),
                         "straight_line_success_rate": ev.metrics["straight_line_success_rate"], "snapshots": rows})
        log_artifact_as(client, run_id, out, "metrics/progress.json")
    best = max(rows, key=lambda r: r["success_rate"])
    print(f"wrote {out}: {len(rows)} snapshots, success rate {rows[0]['success_rate']:.3f} at "
          f"{rows[0]['train_time_s']:.0f} s to {rows[-1]['success_rate']:.3f} at {rows[-1]['train_time_s']:.0f} s "
          f"(best {best['success_rate']:.3f} at {best['train_time_s']:.0f} s)")
    return rows
