"""``pnmp plan``: one query with the trained model, smoothed (``planner.smoothing``) and judged by the shared
success check; with a robot, a successful path can be written out as a joint trajectory."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from pnmp_app.context import StageContext
from pnmp_app.trained import answering_model, trained_field
from pnmp.model.conditioned_network import ConditionedField
from pnmp.errors import PnmpError
from pnmp.files import read_yaml
from pnmp.planning.metrics import check_path
from pnmp.planning.moveit_requests import request_ends, request_scaling
from pnmp.planning.timing import Limits
from pnmp.planning.evaluation import plan_and_smooth
from pnmp.planning.planner_config import planner_spec
from pnmp.planning.trajectory import arm_limits, arm_trajectory, check_format, write_trajectory
from pnmp.viz.path_picture import path_picture
from pnmp.viz.save import save_png


def finite_or_null(value: Any) -> Any:
    """``value`` with every NaN or infinity (nested in lists and dicts) replaced by None, JSON's null."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: finite_or_null(v) for k, v in value.items()}
    if isinstance(value, list):
        return [finite_or_null(v) for v in value]
    return value


def request_query(ctx: StageContext, request: Path) -> tuple[tuple[list[float], list[float]], Limits]:
    """The normalised start and goal of a MoveIt motion-plan request file (``pnmp.planning.moveit_requests``)
    and the robot's joint limits scaled by its factors."""
    if ctx.scene.robot is None:
        raise PnmpError(f"--request: scene {ctx.scene.name} has no robot: a motion-plan request needs one")
    arm, data = ctx.scene.robot, read_yaml(request)
    ends = tuple(arm.normalised(theta).tolist() for theta in request_ends(data, arm, request))
    return ends, arm_limits(ctx.scene, *request_scaling(data, request))


def run(ctx: StageContext, start: list[float], goal: list[float], env: int, plot: Path | None,
        out: Path | None = None, given_by: tuple[str, str] = ("--start", "--goal"), limits: Limits | None = None,
        model: Path | None = None) -> dict:
    """The query's path and metrics, JSON-ready (a missing length or margin is None); a successful path
    written to ``out`` as a joint trajectory (``trajectory``: the file, or None when none was written),
    timed within ``limits`` (the robot's by default). ``given_by`` names the ends in messages. With
    ``model``, an environment-conditioned model trained on any scene answers, conditioned on environment
    ``env`` alone (``model``, ``trained_on``, ``trained_envs`` and ``encoding_s``, the seconds of reading that
    environment, apart from ``time_s``)."""
    if plot is not None and (plot.is_dir() or not plot.parent.is_dir()):
        raise PnmpError(f"--plot: {plot}: expected a PNG file name in an existing folder")
    if out is not None:
        check_format(out, "--out")
        if ctx.scene.robot is None:
            raise PnmpError(f"--out: scene {ctx.scene.name} has no robot: a joint trajectory needs one")
    if not 0 <= env < len(ctx.scene.envs):
        raise PnmpError(f"--env: {env} is not an environment of {ctx.scene.name} (0..{len(ctx.scene.envs) - 1})")
    s, g = np.asarray(start, float), np.asarray(goal, float)
    ctx.scene.check_point(env, s, given_by[0])
    ctx.scene.check_point(env, g, given_by[1])
    field, meta = trained_field(ctx, model, foreign=model is not None, world=env)
    # a conditioned field read the world it plans in alone: plan in that world's scene, where it is index 0
    scene, at = (ctx.scene.one_world(env), 0) if isinstance(field, ConditionedField) else (ctx.scene, env)
    spec = planner_spec(scene.config, scene.source, ctx.run)
    result, (raw,), (path,), planning, smoothing = plan_and_smooth(scene, field, s[None], g[None], np.array([at]), spec)
    seconds = planning + smoothing
    check = check_path(scene, at, path, s, g)
    raw_check = check_path(scene, at, raw, s, g) if raw is not path else check
    if raw_check.success and not check.success:   # smoothing keeps a successful path successful; if not, the raw one
        path, check = raw, raw_check
    if plot is not None:
        shown = path if path is not None else result.paths[0]
        save_png(path_picture(scene, at, [shown], [check.success], f"{ctx.method}: {check.reason}"), plot)
    written = out if out is not None and check.success else None
    if written is not None:
        write_trajectory(written, arm_trajectory(scene, path, limits))
    return finite_or_null({
        "scene": ctx.scene.name, "env": env, "method": ctx.method, "success": check.success,
        "reason": check.reason if result.reached[0] else "planner did not converge",
        "time_s": seconds, "length": check.length, "length_raw": raw_check.length, "margin": check.margin,
        "iterations": int(result.iterations[0]),
        "path": (path if path is not None else result.paths[0]).round(6).tolist(),
        "trajectory": str(written) if written is not None else None,
        **({**answering_model(model, meta), "encoding_s": meta["encoding_s"]} if model else {}),
    })
