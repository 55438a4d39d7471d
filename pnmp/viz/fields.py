"""Speed and travel-time fields of a trained model on a 2-D slice, next to the ground-truth speed."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import torch
from matplotlib.figure import Figure

from pnmp.grid import Grid
from pnmp.model.network import TimeField
from pnmp.model.eikonal import inverse_speeds
from pnmp.model.network import travel_time_from_tau
from pnmp.scenes import Scene


def slice_points(gx: np.ndarray, gy: np.ndarray, rest: np.ndarray) -> np.ndarray:
    """Configurations of a 2-D slice: the first two coordinates from the grid, the others fixed at ``rest``."""
    pts = np.stack([gx.ravel(), gy.ravel()], 1)
    return np.concatenate([pts, np.broadcast_to(rest, (len(pts), len(rest)))], 1)


def slice_clearance(scene: Scene, env: int, rest: np.ndarray, resolution: int = 161) -> tuple[np.ndarray, ...]:
    """The environment's exact clearance on a ``resolution``-square grid of the plane of the first two
    coordinates (the others fixed at ``rest``): (gx, gy, d), whose zero level set outlines the obstacles of
    any environment, not only boxes."""
    xs = np.linspace(-0.5, 0.5, resolution)
    gx, gy = np.meshgrid(xs, xs, indexing="xy")
    return gx, gy, scene.clearance(env, slice_points(gx, gy, rest)).reshape(gx.shape)


def draw_outline(ax, gx: np.ndarray, gy: np.ndarray, d: np.ndarray) -> None:
    """The zero level set of the clearance ``d`` (:func:`slice_clearance`) in white, where it has one."""
    if d.min() < 0 < d.max():
        ax.contour(gx, gy, d, levels=[0.0], colors="white", linewidths=1.2)


def free_source(scene: Scene, env: int, near: tuple[float, ...] | None = None) -> np.ndarray:
    """A deterministic free point with clearance d_max (where no node has it, as for a robot whose links
    always pass within d_max of each other, with the grid's largest clearance), near ``near`` (default: the
    (-0.3, ..., -0.3) corner), from a grid of at most 19 (and about 20,000 in all) values per axis."""
    n = min(19, int(round(20_000 ** (1 / scene.dim))))
    grid = Grid((-0.45,) * scene.dim, (0.45,) * scene.dim, (n,) * scene.dim).nodes()
    d = scene.envs[env].signed_distance(grid)
    grid = grid[d >= min(scene.d_max, d.max())]
    target = np.asarray(near if near is not None else [-0.3] * scene.dim)
    return grid[np.argmin(np.linalg.norm(grid - target, axis=1))]


@torch.no_grad()
def predicted_fields(field: TimeField, env: int, source: np.ndarray, points: np.ndarray,
                     chunk: int = 4096) -> tuple[np.ndarray, np.ndarray]:
    """Travel time T(source, p) and model speed S(p) (no viscosity) at ``points``."""
    device = next(field.parameters()).device
    times, speeds = [], []
    for i in range(0, len(points), chunk):
        xg = torch.as_tensor(points[i : i + chunk], dtype=torch.float32, device=device)
        xs = torch.as_tensor(source, dtype=torch.float32, device=device).expand_as(xg).contiguous()
        e = torch.full((len(xg),), env, dtype=torch.long, device=device)
        jet = field.tau_jet(xs, xg, e, order=1)
        _, inv_g = inverse_speeds(jet, xs, xg, 0.0)
        times.append(travel_time_from_tau(xs, xg, jet.v[:, 0]).cpu().numpy())
        speeds.append((1 / inv_g).cpu().numpy())
    return np.concatenate(times), np.concatenate(speeds)


def field_figure(scene: Scene, field: TimeField, title: str = "", env: int = 0, resolution: int = 81,
                 outline_resolution: int | None = None) -> Figure:
    """Ground-truth speed (left) and predicted speed with travel-time contours from a source (right), on
    the slice through the source spanned by the first two coordinates. Obstacle outlines come from the
    exact clearance at ``outline_resolution`` (default 161 for point robots, 41 for arms, whose exact
    clearance costs about a millisecond per configuration)."""
    source = free_source(scene, env)
    rest = source[2:]
    xs = np.linspace(-0.5, 0.5, resolution)
    gx, gy = np.meshgrid(xs, xs, indexing="xy")
    pts = slice_points(gx, gy, rest)
    outline = slice_clearance(scene, env, rest, outline_resolution or (161 if scene.robot is None else 41))
    times, speeds = predicted_fields(field, env, source, pts)
    truth = scene.speed(env, pts)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.6), constrained_layout=True)
    for ax, values, name in ((axes[0], truth, "ground-truth speed S*"), (axes[1], speeds, "predicted speed S")):
        mesh = ax.pcolormesh(gx, gy, values.reshape(gx.shape), vmin=0, vmax=1, cmap="viridis", shading="auto")
        ax.contour(gx, gy, times.reshape(gx.shape), levels=np.arange(0, 3, 0.05), cmap="bone", linewidths=0.6)
        draw_outline(ax, *outline)
        ax.plot(*source[:2], "r*", ms=12)
        ax.set(aspect="equal", xlim=(-0.5, 0.5), ylim=(-0.5, 0.5), title=name)
    fig.colorbar(mesh, ax=axes, shrink=0.85, label="speed")
    where = f", slice x[2:] = {np.round(rest, 2).tolist()}" if len(rest) else ""
    fig.suptitle(f"{scene.name} env {env}{where}: contours of T from the red star. {title}")
    return fig
