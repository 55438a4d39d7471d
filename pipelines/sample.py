"""Stage ``sample``: seeded start/goal pairs for every environment of a scene."""

from __future__ import annotations

import time

import numpy as np

from pnmp.bars import track
from pnmp.errors import PnmpError
from pnmp_app.context import StageContext
from pnmp_app.data_files import memory_bytes, write_data
from pnmp_app.tracking import log_metrics, stage_run
from pnmp.atomic import write_json
from pnmp.data.sampling import sample_pairs_env


def check_memory(ctx: StageContext) -> None:
    """A one-line error when the pairs (starts and goals in float32, env in int64, twice over while they
    are joined and written) would not fit in the machine's memory."""
    cfg = ctx.run.data
    need = 2 * cfg.pairs_per_env * len(ctx.scene.envs) * (2 * ctx.scene.dim * 4 + 8)
    if need > memory_bytes():
        raise PnmpError(f"data.pairs_per_env: {cfg.pairs_per_env} pairs x {len(ctx.scene.envs)} environments need "
                        f"about {need / 2**30:.1f} GiB, more than this machine's {memory_bytes() / 2**30:.1f} GiB")


def run(ctx: StageContext) -> None:
    cfg = ctx.run.data
    check_memory(ctx)
    speed = ctx.scene.speed_model   # the band d_min < d < d_max (a scene file's unsafe d_min stopped its build)
    print(f"{ctx.scene.name}: {speed.describe()}")
    t0 = time.perf_counter()   # sampled before the MLflow run starts: a band it cannot fill leaves no run behind
    parts = [sample_pairs_env(ctx.scene, e, cfg.pairs_per_env, cfg.seed, cfg.band_fraction,
                             cfg.candidate_batch, cfg.goal_min_distance)
             for e in track(range(len(ctx.scene.envs)), description=f"sampling {ctx.scene.name}")]
    arrays = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    seconds = time.perf_counter() - t0
    with stage_run(ctx, "sample", method="data") as (client, run_id):
        write_data(ctx, "sample", arrays)
        metrics = {"n_pairs": len(arrays["env"]), "sample_time_s": seconds, "d_min": speed.d_min}
        log_metrics(client, run_id, metrics)
        write_json(ctx.stats_file("sample"), {"scene": ctx.scene.name, "kind": "data", **metrics})
    print(f"wrote {ctx.pairs_file}: {len(arrays['env'])} pairs in {seconds:.1f} s")
