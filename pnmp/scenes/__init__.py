"""Scenes: a family of environments in the workspace [-0.5, 0.5]^dim, each a union of boxes."""

from pnmp.scenes.scene import Environment, Scene, load_scene

__all__ = ["Environment", "Scene", "load_scene"]
