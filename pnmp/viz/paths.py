"""Planned paths drawn over the scene: 2-D top view (obstacles from the clearance) or 3-D boxes; for an arm,
its motion (``pnmp.viz.arm``)."""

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


def paths_figure(scene: Scene, env: int, paths: list[np.ndarray], success: list[bool], title: str = "") -> Figure:
    """Paths of one environment, green where the success check passed and red where it failed."""
    e = scene.envs[env]
    if scene.dim == 2:
        fig, ax = plt.subplots(figsize=(6, 6))
        xs = np.linspace(-0.5, 0.5, 241)
        gx, gy = np.meshgrid(xs, xs, indexing="xy")
        d = scene.clearance(env, np.stack([gx.ravel(), gy.ravel()], 1)).reshape(gx.shape)
        ax.contourf(gx, gy, d, levels=[d.min() - 1.0, 0.0], colors=["0.35"])
        ax.set(aspect="equal", xlim=(-0.5, 0.5), ylim=(-0.5, 0.5))
    else:
        fig = plt.figure(figsize=(7, 7))
        ax = fig.add_subplot(projection="3d")
        for c, h in zip(getattr(e, "centers", ()), getattr(e, "halves", ())):
            ax.add_collection3d(Poly3DCollection(box_faces(c, h), facecolor="0.6", edgecolor="0.3", alpha=0.25))
        ax.set(xlim=(-0.5, 0.5), ylim=(-0.5, 0.5), zlim=(-0.5, 0.5))
    for path, ok in zip(paths, success):
        color = "tab:green" if ok else "tab:red"
        ax.plot(*path.T, color=color, lw=1.5)
        ax.plot(*path[0][:, None], "o", color=color, ms=4)
        ax.plot(*path[-1][:, None], "s", color=color, ms=4)
    ax.set_title(f"{scene.name} env {env}: {title}")
    return fig


def path_picture(scene: Scene, env: int, paths: list[np.ndarray], success: list[bool], title: str = "") -> Figure:
    """The picture of planned paths that suits the scene: the arm's motion for an arm, else the paths."""
    if scene.robot is not None:
        from pnmp.viz.arm import arm_motion_figure

        return arm_motion_figure(scene, env, paths, success, title)
    return paths_figure(scene, env, paths, success, title)
