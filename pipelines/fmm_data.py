"""Stage ``fmm_data``: expert FMM travel times for the methods that train on them, and the time they cost."""

from __future__ import annotations

import time

from pnmp_app.context import StageContext
from pnmp_app.data_files import write_data
from pnmp_app.baseline_conf import fmm_grid
from pnmp_app.tracking import log_metrics, stage_run
from pnmp.atomic import write_json
from pnmp.data.fmm_pairs import fmm_pairs
from pnmp.errors import PnmpError


def run(ctx: StageContext) -> None:
    if ctx.scene.dim not in (2, 3):   # FMM's grids
        raise PnmpError(f"--scene: {ctx.scene.name} has dimension {ctx.scene.dim}; FMM labels need 2-D or 3-D")
    t0 = time.perf_counter()   # labelled before the MLflow run starts: a scene with no free node leaves no run behind
    arrays = fmm_pairs(ctx.scene, ctx.run.supervised, fmm_grid(ctx), progress=True)
    seconds = time.perf_counter() - t0
    with stage_run(ctx, "fmm_data", method="data") as (client, run_id):
        write_data(ctx, "fmm_data", arrays)
        metrics = {"fmm_data_time_s": seconds, "n_pairs": len(arrays["env"])}
        log_metrics(client, run_id, metrics)
        write_json(ctx.stats_file("fmm_data"), {"scene": ctx.scene.name, "kind": "data", **metrics})
    print(f"wrote {ctx.fmm_pairs_file}: {len(arrays['env'])} FMM-labelled pairs in {seconds:.1f} s")
