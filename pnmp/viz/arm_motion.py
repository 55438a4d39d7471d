"""An arm's motion along planned paths: strips of 3-D frames of its posed collision meshes in the scene."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import trimesh
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from pnmp.polyline import densify
from pnmp.scenes import Scene
from pnmp.viz.paths import box_faces


def _link_meshes(scene: Scene, max_faces: int = 400) -> dict[str, trimesh.Trimesh]:
    """Each link's collision surface in its frame, as its convex hull when the mesh is large (for drawing)."""
    out = {}
    for link, shapes in scene.robot.shapes.items():
        mesh = trimesh.util.concatenate([s.mesh for s in shapes])
        out[link] = mesh.convex_hull if len(mesh.faces) > max_faces else mesh
    return out


def evenly_along(path: np.ndarray, frames: int, step: float = 0.005) -> tuple[np.ndarray, np.ndarray]:
    """``path`` densified to pieces of at most ``step`` (so the end's trace follows the motion between
    vertices) and the indices of ``frames`` of its points at evenly spaced arc lengths s_k = k L / (frames - 1)."""
    dense = densify(path, step)
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(dense, axis=0), axis=1))])
    return dense, np.searchsorted(arc, np.linspace(0.0, arc[-1], frames)).clip(0, len(dense) - 1)


def arm_motion_figure(scene: Scene, env: int, paths: list[np.ndarray], success: list[bool], title: str = "",
                      frames: int = 6, rows: int = 2) -> Figure:
    """One row per path (the first ``rows``, successful ones first): ``frames`` configurations evenly along
    it, the links green on a successful path and red otherwise, the obstacles in grey, and the trace of the
    end of the chain over the whole path."""
    order = sorted(range(len(paths)), key=lambda i: not success[i])[:rows]
    meshes = _link_meshes(scene)
    obstacles = scene.envs[env].obstacles
    bounds = obstacles.bounds
    lo, hi = np.minimum(bounds[0], -0.6), np.maximum(bounds[1], 0.9)
    faces = [f for c, h in zip(obstacles.centers, obstacles.halves) for f in box_faces(c, h)]
    faces += [t for solid in obstacles.solids for t in solid.mesh.triangles]
    fig = plt.figure(figsize=(3.2 * frames, 3.4 * len(order)))
    for row, i in enumerate(order):
        path, at = evenly_along(np.asarray(paths[i]), frames)
        poses = {k: v.double().numpy() for k, v in scene.robot.link_poses(path).items()}
        tip = poses[scene.robot.links[-1]][:, :3, 3]
        color = "tab:green" if success[i] else "tab:red"
        for col, k in enumerate(at):
            ax = fig.add_subplot(len(order), frames, row * frames + col + 1, projection="3d")
            ax.add_collection3d(Poly3DCollection(faces, facecolor="0.6", edgecolor="0.4", alpha=0.15, linewidths=0.3))
            for link, mesh in meshes.items():
                tris = trimesh.transform_points(mesh.vertices, poses[link][k])[mesh.faces]
                ax.add_collection3d(Poly3DCollection(tris, facecolor=color, edgecolor="none", alpha=0.8))
            ax.plot(*tip.T, color="k", lw=0.8)
            ax.plot(*tip[k], "ko", ms=3)
            ax.set(xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), zlim=(lo[2], hi[2]), xticks=[], yticks=[], zticks=[])
            ax.set_box_aspect(hi - lo)
            ax.view_init(elev=25, azim=-140)
            ax.set_title(f"query {i}, {col / max(frames - 1, 1):.0%} of the path", fontsize=8)
    fig.suptitle(f"{scene.name} env {env}: {title}")
    return fig
