"""Scene family and environments, built from a validated scene config."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pnmp.config import SceneConfig, load_scene_config
from pnmp.errors import PnmpError
from pnmp.scenes.boxes import box_signed_distance
from pnmp.scenes.generators import generate

WORKSPACE_HALF = 0.5


@dataclass(frozen=True)
class Environment:
    """One environment: boxes given by centres and half side lengths, shape (M, dim)."""

    centers: np.ndarray
    halves: np.ndarray

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        return box_signed_distance(points, self.centers, self.halves)


@dataclass(frozen=True)
class Scene:
    """A scene family: environments sharing a dimension and a speed model."""

    config: SceneConfig
    envs: tuple[Environment, ...]
    source: Path

    @property
    def name(self) -> str:
        return self.config.name

    @property
    def dim(self) -> int:
        return self.config.dim

    @property
    def d_max(self) -> float:
        return self.config.d_max

    @property
    def d_min(self) -> float:
        return self.config.speed_d_min

    def speed(self, env: int, points: np.ndarray) -> np.ndarray:
        """Ground-truth speed S*(q) = clip(d(q), d_min, d_max) / d_max, with d the signed distance."""
        d = self.envs[env].signed_distance(points)
        return np.clip(d, self.d_min, self.d_max) / self.d_max

    def in_workspace(self, points: np.ndarray, tol: float = 1e-9) -> np.ndarray:
        return np.all(np.abs(points) <= WORKSPACE_HALF + tol, axis=-1)

    def check_point(self, env: int, point: np.ndarray, field: str) -> None:
        """Raise a one-line error when ``point`` is not a free configuration of environment ``env``."""
        point = np.asarray(point, dtype=np.float64)
        if point.shape != (self.dim,):
            raise PnmpError(f"{field}: expected {self.dim} coordinates, got {point.tolist()}")
        if not self.in_workspace(point[None])[0]:
            raise PnmpError(f"{field}: {point.tolist()} is outside the workspace [-0.5, 0.5]^{self.dim}")
        if self.envs[env].signed_distance(point[None])[0] <= 0:
            raise PnmpError(f"{field}: {point.tolist()} is inside an obstacle of {self.name} (env {env})")


def _explicit_env(config: SceneConfig, path: Path) -> Environment:
    centers, halves = [], []
    for i, box in enumerate(config.obstacles or []):
        for key, values in (("center", box.center), ("size", box.size)):
            if len(values) != config.dim:
                raise PnmpError(
                    f"{path}: obstacles.{i}.{key}: expected {config.dim} values for dim {config.dim}, got {values}"
                )
        c, h = np.array(box.center, float), np.array(box.size, float) / 2
        if np.any(c - h < -WORKSPACE_HALF - 1e-9) or np.any(c + h > WORKSPACE_HALF + 1e-9):
            raise PnmpError(
                f"{path}: obstacles.{i}: box with center {box.center} and size {box.size} "
                f"reaches outside the workspace [-0.5, 0.5]^{config.dim}"
            )
        centers.append(c)
        halves.append(h)
    return Environment(np.array(centers, float).reshape(-1, config.dim), np.array(halves, float).reshape(-1, config.dim))


def build_scene(config: SceneConfig, path: Path) -> Scene:
    if config.generator is not None:
        boxes = generate(config.generator, config.dim, f"{path}: generator")
        envs = tuple(Environment(c, h) for c, h in boxes)
    else:
        envs = (_explicit_env(config, path),)
    return Scene(config=config, envs=envs, source=path)


def load_scene(scene: str) -> Scene:
    """Load a scene by name (``conf/scenes/<name>.yaml``) or from a user's YAML path."""
    config, path = load_scene_config(scene)
    return build_scene(config, path)
