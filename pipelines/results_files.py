"""What every method's evaluation (a learned method's or a baseline's) reads and writes: the query set it is
measured on, and its metrics, paths, picture and, with a robot, trajectories, on disk and in MLflow."""

from __future__ import annotations

import numpy as np

from pnmp.planning.judging import Evaluation
from pnmp.planning.path_store import save_paths
from pnmp.planning.trajectory import arm_trajectory, write_trajectory
from pnmp.planning.user_queries import load_queries
from pnmp.viz.path_picture import path_picture
from pnmp.viz.save import save_png
from pnmp_app.context import StageContext
from pnmp_app.queries import QuerySet, load
from pnmp_app.tracking import log_artifact_as


def held_out(ctx: StageContext, queries_file: str | None) -> QuerySet:
    """A user's query file (its invalid queries apart), or the scene's cached query set (``pnmp queries``)
    with its dropped candidates."""
    if not queries_file:
        return load(ctx)
    user = load_queries(queries_file, ctx.scene)
    return QuerySet(user.queries, invalid=tuple(user.invalid))


def plotted_queries(ctx: StageContext, queries: dict[str, np.ndarray]) -> np.ndarray:
    """The queries every method draws: the first ``plot_queries`` of the first environment."""
    return np.flatnonzero(queries["env"] == queries["env"][0])[: ctx.run.evaluate.plot_queries]


def save_results(ctx: StageContext, client, run_id: str, name: str, queries: dict[str, np.ndarray],
                 ev: Evaluation) -> None:
    """The metrics file, the plotted queries' paths (for the comparison), their picture (none when
    ``plot_queries`` is 0) and, with a robot, their joint trajectories (the successful ones), to disk and
    MLflow."""
    idx = plotted_queries(ctx, queries)
    save_paths(ctx.paths_file(name), idx, [ev.paths[i] for i in idx], [ev.checks[i].success for i in idx],
               np.array([c.success for c in ev.checks]), np.array([c.length for c in ev.checks]))
    files = [(ctx.metrics_file(name), "metrics/metrics.json"), (ctx.paths_file(name), "paths/paths.npz")]
    if ctx.scene.robot is not None:
        for i in (i for i in idx if ev.checks[i].success):
            file = ctx.trajectory_file(name, int(i))
            write_trajectory(file, arm_trajectory(ctx.scene, ev.paths[i]))
            files.append((file, f"trajectories/{file.name}"))
    if len(idx):
        drawn = [ev.paths[i] if ev.paths[i] is not None else np.stack([queries["starts"][i], queries["goals"][i]])
                 for i in idx]
        sr = ev.metrics["success_rate"]
        fig = path_picture(ctx.scene, int(queries["env"][0]), drawn, [ev.checks[i].success for i in idx],
                           f"{name}, SR {sr:.2f} (red: failed; straight if none)")
        files.append((save_png(fig, ctx.plots_dir / f"{name}_paths.png"), "plots/paths.png"))
    for file, artifact in files:   # the same artifact names in every method's run
        log_artifact_as(client, run_id, file, artifact)
