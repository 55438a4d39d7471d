"""``pnmp plan``: one query with the trained model, judged by the shared success check."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from pnmp_app.context import StageContext, device
from pnmp.errors import PnmpError
from pnmp.model.checkpoint import load_time_field
from pnmp.planning.metrics import check_path
from pnmp.planning.evaluation import plan_queries
from pnmp.viz.paths import path_picture
from pnmp.viz.save import save_png


def run(ctx: StageContext, start: list[float], goal: list[float], env: int, plot: Path | None) -> dict:
    if not 0 <= env < len(ctx.scene.envs):
        raise PnmpError(f"--env: {env} is not an environment of {ctx.scene.name} (0..{len(ctx.scene.envs) - 1})")
    s, g = np.asarray(start, float), np.asarray(goal, float)
    ctx.scene.check_point(env, s, "--start")
    ctx.scene.check_point(env, g, "--goal")
    field, _ = load_time_field(ctx.model_file, device())
    t0 = time.perf_counter()
    result = plan_queries(ctx.scene, field, s[None], g[None], np.array([env]), ctx.planner)
    seconds = time.perf_counter() - t0
    path = result.paths[0] if result.reached[0] else None
    check = check_path(ctx.scene, env, path, s, g)
    if plot is not None:
        shown = path if path is not None else result.paths[0]
        save_png(path_picture(ctx.scene, env, [shown], [check.success], f"{ctx.method}: {check.reason}"), plot)
    return {
        "scene": ctx.scene.name, "env": env, "method": ctx.method, "success": check.success,
        "reason": check.reason if result.reached[0] else "planner did not converge",
        "time_s": seconds, "length": check.length, "margin": check.margin,
        "iterations": int(result.iterations[0]),
        "path": (path if path is not None else result.paths[0]).round(6).tolist(),
    }
