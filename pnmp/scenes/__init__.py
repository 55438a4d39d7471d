"""Scenes: a family of environments in the workspace [-0.5, 0.5]^dim, each offering a fast and an exact clearance,
and the speed S* they define (``pnmp.scenes.speed``)."""

from pnmp.scenes.environment import BoxEnvironment, Environment
from pnmp.scenes.scene import Scene, build_scene, load_scene_file

__all__ = ["BoxEnvironment", "Environment", "Scene", "build_scene", "load_scene_file"]
