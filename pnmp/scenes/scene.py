"""Scene family and environments, built from a validated scene config."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pnmp.config import SceneConfig, load_scene_config
from pnmp.errors import PnmpError
from pnmp.geometry.environment import mesh_environment, points_environment
from pnmp.scenes.environment import BoxEnvironment, Environment
from pnmp.scenes.generators import generate

WORKSPACE_HALF = 0.5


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

    @property
    def path_resolution(self) -> float:
        """Largest step between the points at which the success check tests a path: d_min / 4."""
        return self.d_min / 4

    def in_workspace(self, points: np.ndarray, tol: float = 1e-9) -> np.ndarray:
        return np.all(np.abs(points) <= WORKSPACE_HALF + tol, axis=-1)

    def clearance(self, env: int, points: np.ndarray) -> np.ndarray:
        """Exact clearance of ``points`` in environment ``env`` (what the success check uses)."""
        return self.envs[env].clearance(np.asarray(points, dtype=np.float64))

    def is_valid(self, env: int, point: np.ndarray) -> bool:
        """One configuration inside the workspace and out of collision, as a Python bool (for OMPL)."""
        point = np.asarray(point, dtype=np.float64)[None]
        return bool(self.in_workspace(point)[0] and self.clearance(env, point)[0] > 0)

    def check_point(self, env: int, point: np.ndarray, field: str) -> None:
        """Raise a one-line error when ``point`` is not a free configuration of environment ``env``."""
        point = np.asarray(point, dtype=np.float64)
        if point.shape != (self.dim,):
            raise PnmpError(f"{field}: expected {self.dim} coordinates, got {point.tolist()}")
        if not self.in_workspace(point[None])[0]:
            raise PnmpError(f"{field}: {point.tolist()} is outside the workspace [-0.5, 0.5]^{self.dim}")
        if self.clearance(env, point[None])[0] <= 0:
            raise PnmpError(f"{field}: {point.tolist()} is inside an obstacle of {self.name} (env {env})")


def _explicit_env(config: SceneConfig, path: Path) -> BoxEnvironment:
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
    return BoxEnvironment(np.array(centers, float).reshape(-1, config.dim), np.array(halves, float).reshape(-1, config.dim))


def build_scene(config: SceneConfig, path: Path) -> Scene:
    if config.generator is not None:
        envs = tuple(generate(config.generator, config.dim, f"{path}: generator"))
    elif config.mesh is not None:
        envs = (mesh_environment(config.mesh, path.parent),)
    elif config.points is not None:
        envs = (points_environment(config.points, path.parent),)
    else:
        envs = (_explicit_env(config, path),)
    return Scene(config=config, envs=envs, source=path)


def load_scene(scene: str) -> Scene:
    """Load a scene by name (``conf/scenes/<name>.yaml``) or from a user's YAML path."""
    config, path = load_scene_config(scene)
    return build_scene(config, path)
