"""The picture of planned paths that suits the scene: the arm's motion for an arm, else the paths drawn in
the workspace."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from pnmp.scenes import Scene
from pnmp.viz.paths import paths_figure


def path_picture(scene: Scene, env: int, paths: list[np.ndarray], success: list[bool], title: str = "") -> Figure:
    """The picture of planned paths that suits the scene: the arm's motion for an arm, else the paths."""
    if scene.robot is not None:
        from pnmp.viz.arm_motion import arm_motion_figure   # trimesh and mplot3d: imported for a robot only

        return arm_motion_figure(scene, env, paths, success, title)
    return paths_figure(scene, env, paths, success, title)
