"""Scene family and environments, built from a validated scene config."""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from pydantic import ValidationError

from pnmp.errors import PnmpError, short_repr
from pnmp.files import read_yaml
from pnmp.geometry.mesh_environment import mesh_environment, points_environment
from pnmp.scenes.environment import BoxEnvironment, BoxEnvironments, Environment
from pnmp.scenes.generators import generate
from pnmp.scenes.scene_config import SceneConfig
from pnmp.scenes.speed_check import SpeedModel, speed_model
from pnmp.schema import validation_error

if TYPE_CHECKING:
    from pnmp.robots.arm import SerialArm

WORKSPACE_HALF = 0.5


@dataclass(frozen=True)
class SceneParts:
    """A scene's environments before its speed model is decided: what ``pnmp.scenes.speed_check`` reads."""

    config: SceneConfig
    envs: tuple[Environment, ...]
    source: Path                    # the scene file (relative paths in it are relative to its folder)
    robot: SerialArm | None = None
    cache_dir: Path | None = None   # where grids of meshes and point clouds (and speed checks) are cached

    @property
    def name(self) -> str:
        return self.config.name

    @property
    def dim(self) -> int:
        return self.config.dim

    @property
    def d_max(self) -> float:
        return self.config.d_max


@dataclass(frozen=True)
class Scene(SceneParts):
    """A scene family: environments sharing a dimension and a speed model; with a robot, the configuration
    space is the robot's normalised joint space and distances are in metres."""

    # the d_min of S* and how it was decided (``pnmp.scenes.speed_check``): the scene file's, checked, or one
    # chosen so that crossing an obstacle is never cheaper than going round; by :func:`with_speed_model`
    speed_model: SpeedModel = field(kw_only=True)

    @property
    def d_min(self) -> float:
        return self.speed_model.d_min

    def speed(self, env: int, points: np.ndarray) -> np.ndarray:
        """Ground-truth speed S*(q) = clip(d(q), d_min, d_max) / d_max, with d the signed distance."""
        return self.speed_of(self.envs[env].signed_distance(points))

    def speed_of(self, d):
        """S* = clip(d, d_min, d_max) / d_max of distances d (a numpy array or a torch tensor)."""
        return d.clip(self.d_min, self.d_max) / self.d_max

    @property
    def path_resolution(self) -> float:
        """Largest step between the points at which the success check tests a path, measured in the norm
        :attr:`path_norm`: d_min / 4 for a point robot; for an arm, ``robot.path_step_rad`` of motion of
        any joint, i.e. that many radians over the widest joint range in normalised units."""
        if self.robot is None:
            return self.d_min / 4
        return self.config.robot.path_step_rad / float(self.robot.joint_range.max())

    @cached_property
    def clearance_is_distance(self) -> bool:
        """Whether :meth:`clearance` is the exact Euclidean distance to the obstacles in C-space, hence
        1-Lipschitz (a point robot among boxes), which lets a segment test skip points: such an environment
        offers ``segments_free(a, b, resolution, bound)``, the walk of ``pnmp.planning.metrics.segments_free``."""
        return self.robot is None and all(getattr(e, "clearance_is_distance", False) for e in self.envs)

    @cached_property
    def boxes(self) -> BoxEnvironments | None:
        """Every environment's boxes in one array, when all of them are box environments: the batched segment
        tests and speeds of rows in several environments are then one compiled call."""
        return BoxEnvironments.pack(self.envs)

    @property
    def path_norm(self) -> float:
        """The norm of a path step: Euclidean for a point robot, the largest joint motion for an arm."""
        return 2 if self.robot is None else np.inf

    def one_world(self, env: int) -> Scene:
        """The scene of environment ``env`` alone (its index 0), with the same speed model."""
        return replace(self, envs=self.envs[env : env + 1])

    def in_workspace(self, points: np.ndarray, tol: float = 1e-9) -> np.ndarray:
        return np.all(np.abs(points) <= WORKSPACE_HALF + tol, axis=-1)

    def clearance(self, env: int, points: np.ndarray) -> np.ndarray:
        """Exact clearance of ``points`` in environment ``env`` (what the success check uses)."""
        return self.envs[env].clearance(np.asarray(points, dtype=np.float64))

    def min_clearance(self, env: int, points: np.ndarray) -> float:
        """min of :meth:`clearance` over ``points`` (N >= 1), by the environment's own search where it has
        one (an arm's, which asks fcl's distance at few of them)."""
        e = self.envs[env]
        points = np.asarray(points, dtype=np.float64)
        return float(e.min_clearance(points)) if hasattr(e, "min_clearance") else float(e.clearance(points).min())

    def is_free(self, env: int, points: np.ndarray) -> np.ndarray:
        """Which configurations (N, dim) are inside the workspace and out of collision, (N,) bool."""
        points = np.asarray(points, dtype=np.float64)
        inside = self.in_workspace(points)
        free = np.zeros(len(points), bool)
        if inside.any():
            free[inside] = self.envs[env].is_free(points[inside])
        return free

    def is_valid(self, env: int, point: np.ndarray) -> bool:
        """One configuration inside the workspace and out of collision, as a Python bool (for OMPL)."""
        return bool(self.is_free(env, np.asarray(point, dtype=np.float64)[None])[0])

    def check_point(self, env: int, point: np.ndarray, field: str) -> None:
        """Raise a one-line error when ``point`` is not a free configuration of environment ``env``."""
        point = np.asarray(point, dtype=np.float64)
        if point.shape != (self.dim,):
            raise PnmpError(f"{field}: expected {self.dim} coordinates, got {short_repr(point.tolist())}")
        if not np.isfinite(point).all():
            raise PnmpError(f"{field}: expected finite coordinates, got {point.tolist()}")
        if not self.in_workspace(point[None])[0]:
            raise PnmpError(f"{field}: {point.tolist()} is outside the workspace [-0.5, 0.5]^{self.dim}")
        if self.clearance(env, point[None])[0] <= 0:
            raise PnmpError(f"{field}: {point.tolist()} is in collision in {self.name} (env {env})")


def _explicit_env(config: SceneConfig, path: Path, dim: int) -> BoxEnvironment:
    centers, halves = [], []
    for i, box in enumerate(config.obstacles or []):
        for key, values in (("center", box.center), ("size", box.size)):
            if len(values) != dim:
                raise PnmpError(f"{path}: obstacles.{i}.{key}: expected {dim} values in a {dim}-D workspace, got {short_repr(values)}")
        c, h = np.array(box.center, float), np.array(box.size, float) / 2
        bounded = config.robot is None   # a point robot's workspace is its C-space [-0.5, 0.5]^dim
        if bounded and (np.any(c - h < -WORKSPACE_HALF - 1e-9) or np.any(c + h > WORKSPACE_HALF + 1e-9)):
            raise PnmpError(
                f"{path}: obstacles.{i}: box with center {box.center} and size {box.size} "
                f"reaches outside the workspace [-0.5, 0.5]^{config.dim}"
            )
        centers.append(c)
        halves.append(h)
    return BoxEnvironment(np.array(centers, float).reshape(-1, dim), np.array(halves, float).reshape(-1, dim))


def _point_envs(config: SceneConfig, path: Path, cache_dir: Path | None) -> tuple[Environment, ...]:
    """The environments of a scene without a robot, or the box worlds of a robot's generator or obstacles."""
    dim = 3 if config.robot is not None else config.dim
    if config.generator is not None:
        return tuple(generate(config.generator, dim, f"{path}: generator"))
    if config.mesh is not None:
        return (mesh_environment(config.mesh, path.parent, cache_dir),)
    if config.points is not None:
        return (points_environment(config.points, path.parent, cache_dir),)
    return (_explicit_env(config, path, dim),)


def build_scene(config: SceneConfig, path: Path, cache_dir: Path | None = None) -> Scene:
    """The environments of a scene read from ``path``; with ``robot:``, its obstacles (a 3-D world, metres)
    around the arm: boxes, or MoveIt planning scenes (``environments``); then its speed model (d_min), by
    :func:`with_speed_model`. Distance grids of meshes and point clouds (and an arm's grids of planning
    scenes) and the speed check's verdict are cached in ``cache_dir`` when given."""
    if config.robot is None:
        return with_speed_model(SceneParts(config, _point_envs(config, path, cache_dir), path, cache_dir=cache_dir))
    from pnmp.geometry.link_spheres import ArmBalls   # the arm's stack (torch, fcl) only when needed
    from pnmp.solids import Obstacles
    from pnmp.robots.arm import load_arm
    from pnmp.robots.fcl_clearance import LinkGeometries
    from pnmp.scenes.arm_environment import ArmEnvironment
    from pnmp.scenes.moveit import planning_scene_obstacles

    robot = config.robot
    arm = load_arm(robot, path.parent)
    if arm.dof != config.dim:
        raise PnmpError(f"{path}: dim: the robot has {arm.dof} planned joints ({', '.join(arm.joint_names)}), "
                        f"got dim {config.dim}")
    if config.environments is not None:
        worlds = [planning_scene_obstacles(path.parent / e.moveit_scene, arm.world_frames, arm.base_pose)
                  for e in config.environments]
    else:
        worlds = [Obstacles(e.centers, e.halves) for e in _point_envs(config, path, cache_dir)]
    balls = ArmBalls.build(arm.links, arm.shapes, arm.self_pairs, robot.spheres_per_shape,
                           robot.self_spheres_per_shape, robot.sphere_tolerance)
    links = LinkGeometries.of(arm)
    envs = tuple(ArmEnvironment.build(arm, w, balls, robot, config.d_max, cache_dir, links) for w in worlds)
    return with_speed_model(SceneParts(config, envs, path, arm, cache_dir))


def with_speed_model(parts: SceneParts) -> Scene:
    """The scene of ``parts`` with its speed model decided (:func:`pnmp.scenes.speed_check.speed_model`,
    cached in ``parts.cache_dir`` when given); a one-line error when the scene file's d_min lets S* cross
    obstacles."""
    return Scene(**{f.name: getattr(parts, f.name) for f in fields(parts)}, speed_model=speed_model(parts))


def load_scene_file(path: Path, cache_dir: Path | None = None) -> Scene:
    """A scene from its YAML file (validated; errors name the file and the key)."""
    try:
        config = SceneConfig.model_validate(read_yaml(path))
    except ValidationError as exc:
        raise validation_error(str(path), exc) from None
    return build_scene(config, path, cache_dir)
