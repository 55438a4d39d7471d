"""Planned paths drawn over the scene: a top view (obstacles from the clearance, cut at a height in 3-D) or 3-D boxes."""

from __future__ import annotations

import itertools

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from pnmp.scenes import Scene


def _box_faces(c: np.ndarray, h: np.ndarray) -> list[np.ndarray]:
    corners = np.array(list(itertools.product(*[(-1, 1)] * 3))) * h + c
    faces = []
    for axis in range(3):
        for sign in (-1, 1):
            idx = [i for i, p in enumerate(itertools.product(*[(-1, 1)] * 3)) if p[axis] == sign]
            quad = corners[idx]
            faces.append(quad[[0, 1, 3, 2]])
    return faces


def _clearance_grid(scene: Scene, env: int, z: float | None, resolution: int = 241):
    xs = np.linspace(-0.5, 0.5, resolution)
    gx, gy = np.meshgrid(xs, xs, indexing="xy")
    pts = np.stack([gx.ravel(), gy.ravel()], 1)
    if z is not None:
        pts = np.concatenate([pts, np.full((len(pts), 1), z)], 1)
    return gx, gy, scene.clearance(env, pts).reshape(gx.shape)


def _fill_obstacles(ax, gx, gy, d, colour: str) -> None:
    if d.min() < 0:
        ax.contourf(gx, gy, d, levels=[d.min() - 1.0, 0.0], colors=[colour])


def draw_top_view(ax, scene: Scene, env: int, z: float | None, heights: np.ndarray | None = None) -> None:
    """Obstacles seen from above: dark where they cut the plane at height ``z`` (2-D: the scene itself),
    light where they occupy some of ``heights`` (e.g. furniture below the cut, along the paths)."""
    if heights is not None and len(heights):
        gx, gy, d = _clearance_grid(scene, env, float(heights[0]))
        for h in heights[1:]:
            d = np.minimum(d, _clearance_grid(scene, env, float(h))[2])
        _fill_obstacles(ax, gx, gy, d, "0.75")
    _fill_obstacles(ax, *_clearance_grid(scene, env, z), "0.35")
    ax.set(aspect="equal", xlim=(-0.5, 0.5), ylim=(-0.5, 0.5))


def paths_figure(scene: Scene, env: int, paths: list[np.ndarray], success: list[bool], title: str = "") -> Figure:
    """Paths of one environment, green where the success check passed and red where it failed.

    2-D scenes, and 3-D scenes with ``plan_view_z`` or without boxes to draw, get a top view (3-D: the cut
    at ``plan_view_z``, default 0, over the obstacles at the paths' heights); other 3-D scenes a 3-D view."""
    e = scene.envs[env]
    z = scene.config.plan_view_z
    top = scene.dim == 2 or z is not None or not hasattr(e, "centers")
    if top:
        fig, ax = plt.subplots(figsize=(6, 6))
        heights = None
        if scene.dim == 3:
            z = 0.0 if z is None else z
            zs = np.concatenate([p[:, 2] for p in paths]) if paths else np.array([z])
            heights = np.linspace(zs.min(), zs.max(), 7)
        draw_top_view(ax, scene, env, z, heights)
    else:
        fig = plt.figure(figsize=(7, 7))
        ax = fig.add_subplot(projection="3d")
        for c, h in zip(e.centers, e.halves):
            ax.add_collection3d(Poly3DCollection(_box_faces(c, h), facecolor="0.6", edgecolor="0.3", alpha=0.25))
        ax.set(xlim=(-0.5, 0.5), ylim=(-0.5, 0.5), zlim=(-0.5, 0.5))
    for path, ok in zip(paths, success):
        color = "tab:green" if ok else "tab:red"
        shown = path[:, :2] if top else path
        ax.plot(*shown.T, color=color, lw=1.5)
        ax.plot(*shown[0][:, None], "o", color=color, ms=4)
        ax.plot(*shown[-1][:, None], "s", color=color, ms=4)
    cut = f" (top view, cut at z = {z:.2f})" if top and scene.dim == 3 else ""
    ax.set_title(f"{scene.name} env {env}{cut}: {title}")
    return fig
