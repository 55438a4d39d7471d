"""Stage ``label``: ground-truth speeds S*(q) at both ends of every pair."""

from __future__ import annotations

import time

import numpy as np

from pnmp_app.context import StageContext
from pnmp_app.data_files import read_data, write_data
from pnmp_app.tracking import log_metrics, stage_run
from pnmp.atomic import write_json
from pnmp.data.labels import label_pairs


def run(ctx: StageContext) -> None:
    pairs = read_data(ctx, "sample")
    speed = ctx.scene.speed_model
    print(f"{ctx.scene.name}: {speed.describe()}")
    with stage_run(ctx, "label", method="data") as (client, run_id):
        t0 = time.perf_counter()
        labels = label_pairs(ctx.scene, pairs["starts"], pairs["goals"], pairs["env"])
        seconds = time.perf_counter() - t0
        write_data(ctx, "label", labels)
        n = 2 * len(pairs["env"])
        speeds = np.concatenate([labels["speed_start"], labels["speed_goal"]])
        metrics = {
            "label_time_s": seconds, "label_points_per_s": n / max(seconds, 1e-9),
            "d_min": speed.d_min, "d_min_ratio": speed.d_min / speed.d_max,
            "speed_mean": float(speeds.mean()),
            "fraction_at_min_speed": float(np.mean(speeds <= ctx.scene.d_min / ctx.scene.d_max + 1e-6)),
        }
        log_metrics(client, run_id, metrics)
        write_json(ctx.stats_file("label"), {"scene": ctx.scene.name, "kind": "data", **metrics})
    print(f"wrote {ctx.labels_file}: {n} speeds in {seconds:.2f} s")
