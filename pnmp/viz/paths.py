"""Planned paths drawn over the scene: 2-D top view (obstacles from the clearance) or 3-D boxes; scenes of
higher dimension in the plane of their first two coordinates; for an arm, its motion (``pnmp.viz.arm``)."""

from __future__ import annotations

import itertools

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from pnmp.scenes import Scene


def box_faces(c: np.ndarray, h: np.ndarray) -> list[np.ndarray]:
    corners = np.array(list(itertools.product(*[(-1, 1)] * 3))) * h + c
    faces = []
    for axis in range(3):
        for sign in (-1, 1):
            idx = [i for i, p in enumerate(itertools.product(*[(-1, 1)] * 3)) if p[axis] == sign]
            quad = corners[idx]
            faces.append(quad[[0, 1, 3, 2]])
    return faces


def scene_axes(fig: Figure, scene: Scene, env: int, position: tuple[int, int, int] = (1, 1, 1)):
    """An axes with the environment drawn: filled obstacles in 2-D, translucent boxes in 3-D."""
    if scene.dim == 3:
        ax = fig.add_subplot(*position, projection="3d")
        e = scene.envs[env]
        for c, h in zip(getattr(e, "centers", ()), getattr(e, "halves", ())):
            ax.add_collection3d(Poly3DCollection(box_faces(c, h), facecolor="0.6", edgecolor="0.3", alpha=0.25))
        ax.set(xlim=(-0.5, 0.5), ylim=(-0.5, 0.5), zlim=(-0.5, 0.5))
        return ax
    ax = fig.add_subplot(*position)
    if scene.dim == 2:
        xs = np.linspace(-0.5, 0.5, 241)
        gx, gy = np.meshgrid(xs, xs, indexing="xy")
        d = scene.clearance(env, np.stack([gx.ravel(), gy.ravel()], 1)).reshape(gx.shape)
        ax.contourf(gx, gy, d, levels=[d.min() - 1.0, 0.0], colors=["0.35"])
    ax.set(aspect="equal", xlim=(-0.5, 0.5), ylim=(-0.5, 0.5))
    return ax


def draw_path(ax, path: np.ndarray, color: str, label: str | None = None, dims: int = 3) -> None:
    coords = path[:, :dims].T
    ax.plot(*coords, color=color, lw=1.5, label=label)
    ax.plot(*coords[:, :1], "o", color=color, ms=4)
    ax.plot(*coords[:, -1:], "s", color=color, ms=4)


def paths_figure(scene: Scene, env: int, paths: list[np.ndarray], success: list[bool], title: str = "") -> Figure:
    """Paths of one environment, green where the success check passed and red where it failed."""
    fig = plt.figure(figsize=(7, 7) if scene.dim == 3 else (6, 6))
    ax = scene_axes(fig, scene, env)
    for path, ok in zip(paths, success):
        draw_path(ax, path, "tab:green" if ok else "tab:red", dims=min(scene.dim, 3 if scene.dim == 3 else 2))
    ax.set_title(f"{scene.name} env {env}: {title}")
    return fig


def path_picture(scene: Scene, env: int, paths: list[np.ndarray], success: list[bool], title: str = "") -> Figure:
    """The picture of planned paths that suits the scene: the arm's motion for an arm, else the paths."""
    if scene.robot is not None:
        from pnmp.viz.arm import arm_motion_figure

        return arm_motion_figure(scene, env, paths, success, title)
    return paths_figure(scene, env, paths, success, title)
