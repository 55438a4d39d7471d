"""Scenes: a family of environments in the workspace [-0.5, 0.5]^dim, each offering a fast and an exact clearance,
and the speed S* they define (``pnmp.scenes.speed``)."""

from pnmp.scenes.environment import BoxEnvironment, Environment
from pnmp.scenes.scene import Scene, load_scene

__all__ = ["BoxEnvironment", "Environment", "Scene", "load_scene"]
