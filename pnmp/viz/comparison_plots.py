"""Comparison pictures: success rate against time per query, and every method's paths for the same queries."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from pnmp.scenes import Scene
from pnmp.viz.paths import draw_path, path_dims, scene_axes


def sr_vs_time_figure(rows: list[dict], scene_name: str) -> Figure:
    """One marker per method at (median time per query, success rate); log time axis."""
    fig, ax = plt.subplots(figsize=(7, 4.5), constrained_layout=True)
    for row in rows:
        marker = "o" if row["kind"] == "learned" else "s"
        ax.scatter(row["time_s_median"], row["success_rate"], marker=marker, s=50)
        ax.annotate(row["label"], (row["time_s_median"], row["success_rate"]), textcoords="offset points",
                    xytext=(5, 4), fontsize=8)
    ax.set(xscale="log", xlabel="median time per query (s)", ylabel="success rate", ylim=(-0.02, 1.05),
           title=f"{scene_name}: success rate against planning time (circles: learned, squares: classical)")
    ax.grid(alpha=0.3, which="both")
    return fig


def sr_vs_train_time_figure(progress: list[dict], scene_name: str) -> Figure:
    """One line per method through its training snapshots at (training wall-clock time, success rate); a
    second panel with the field error against FMM where the snapshots have one. The dotted line is the
    straight line's success rate on the same queries."""
    with_error = any("field_mae" in row for p in progress for row in p["snapshots"])
    fig, axes = plt.subplots(1, 2 if with_error else 1, figsize=(12 if with_error else 7, 4.5), squeeze=False,
                             constrained_layout=True)
    axes[0, 0].axhline(progress[0]["straight_line_success_rate"], color="grey", ls=":", label="straight line")
    for p in progress:
        minutes = [row["train_time_s"] / 60 for row in p["snapshots"]]
        axes[0, 0].plot(minutes, [row["success_rate"] for row in p["snapshots"]], marker="o", label=p["label"])
        if with_error:
            axes[0, 1].plot(minutes, [row.get("field_mae", np.nan) for row in p["snapshots"]], marker="o", label=p["label"])
    axes[0, 0].set(xlabel="training time (min)", ylabel="success rate", ylim=(-0.02, 1.05),
                   title=f"{scene_name}: success rate against training time")
    if with_error:
        axes[0, 1].set(xlabel="training time (min)", ylabel="mean |T - T_FMM|", yscale="log",
                       title=f"{scene_name}: travel-time error against training time")
    for ax in axes[0]:
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    return fig


def all_paths_figure(scene: Scene, env: int, queries: list[int], paths: dict[str, dict[int, tuple]],
                     labels: dict[str, str]) -> Figure:
    """One panel per query; in each, every method's path in its own colour (dotted where it failed)."""
    n = len(queries)
    cols = min(n, 3)
    rows = int(np.ceil(n / cols))
    fig = plt.figure(figsize=(5 * cols, 5 * rows), constrained_layout=True)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    dims = path_dims(scene, env)
    handles = {}
    for k, q in enumerate(queries):
        shown = [p for by_query in paths.values() if (p := by_query.get(q, (None, False))[0]) is not None]
        ax = scene_axes(fig, scene, env, (rows, cols, k + 1), shown)
        failed = []
        for m, (name, by_query) in enumerate(paths.items()):
            path, ok = by_query.get(q, (None, False))
            if not ok:
                failed.append(labels[name])
            if path is None:
                continue
            draw_path(ax, path, colors[m % len(colors)], labels[name], dims, "-" if ok else ":")
            handles.setdefault(labels[name], Line2D([], [], color=colors[m % len(colors)]))
        ax.set_title(f"query {q}: {len(failed)} of {len(paths)} methods failed", fontsize=9)
    fig.legend(list(handles.values()), list(handles), loc="outside lower center", ncol=min(5, len(handles)), fontsize=8)
    fig.suptitle(f"{scene.name} env {env}: paths of every method (dotted: failed the success check)")
    return fig
