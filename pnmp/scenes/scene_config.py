"""The scene file: a scene family's obstacles (boxes, a generator, MoveIt planning scenes, a mesh or a point
cloud), its robot, its speed model's band and its settings for the planner and the methods."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field, ValidationInfo, field_validator, model_validator

from pnmp.geometry.surface_specs import MeshSpec, PointsSpec
from pnmp.robots.robot_config import RobotSpec
from pnmp.schema import NAME_PATTERN, FreeForm, Seed, Strict

MAX_BOXES = 1000     # per environment: the box distance costs (points x boxes)
MAX_ENVS = 1000      # environments of a scene family


class BoxSpec(Strict):
    """An axis-aligned box: centre and full side lengths, in workspace units."""

    type: Literal["box"] = "box"
    center: list[float]
    size: list[float]

    @field_validator("size")
    @classmethod
    def _positive(cls, v: list[float]) -> list[float]:
        if any(s <= 0 for s in v):
            raise ValueError("side lengths must be positive")
        return v


class GeneratorSpec(Strict):
    """A seeded scene generator (a module in ``pnmp/scenes/generators``) and its parameters."""

    type: str
    seed: Seed = 0
    n_envs: int = Field(1, ge=1, le=MAX_ENVS)
    params: FreeForm = {}


class MoveitSceneSpec(Strict):
    """A MoveIt planning scene (YAML, as MoveIt writes it), relative to the scene file: its
    ``world.collision_objects`` in the robot's root frame (``pnmp.scenes.moveit``)."""

    moveit_scene: str


class SceneConfig(Strict):
    """A scene family: one or more environments in the configuration space [-0.5, 0.5]^dim. Without a
    robot the configuration is a point of the workspace (dim 2 or 3); with one, dim is its number of joints."""

    name: str = Field(pattern=NAME_PATTERN)
    robot: RobotSpec | None = None
    dim: int
    obstacles: list[BoxSpec] | None = Field(None, max_length=MAX_BOXES)
    generator: GeneratorSpec | None = None
    environments: list[MoveitSceneSpec] | None = Field(None, min_length=1, max_length=MAX_ENVS)
    mesh: MeshSpec | None = None
    points: PointsSpec | None = None
    d_max: float = Field(0.1, gt=0)
    d_min: float | None = Field(None, gt=0)   # None: chosen so that S* never prefers crossing an obstacle
    speed_check: bool | None = None           # null: on for a point robot, off for a robot; false: d_min as
                                              # set, or d_max / 10 (the paper's), unchecked
    # the planner's settings (``pnmp.config.PlannerSpec`` keys), validated by ``pnmp.config.scene_planner``
    planner: dict[str, Any] = {}
    plan_view_z: float | None = Field(None, ge=-0.5, le=0.5)  # 3-D: draw paths over the cut at this height
    presets: dict[str, dict[str, Any]] = {}
    # per method type, settings merged over the method's file for this scene (the step lengths of a 6-D
    # joint space, say); validated by that method's config
    methods: dict[str, dict[str, Any]] = {}

    @property
    def n_environments(self) -> int:
        """How many environments the file describes (one model is trained for all of them)."""
        if self.environments is not None:
            return len(self.environments)
        return self.generator.n_envs if self.generator is not None else 1

    @field_validator("dim")
    @classmethod
    def _dim(cls, v: int, info: ValidationInfo) -> int:
        if info.data.get("robot") is None and v not in (2, 3):
            raise ValueError("a scene without a robot has dim 2 or 3 (with one, its number of joints)")
        return v

    @model_validator(mode="after")
    def _check(self) -> SceneConfig:
        sources = [self.obstacles, self.generator, self.environments, self.mesh, self.points]
        if sum(s is not None for s in sources) != 1:
            raise ValueError("give exactly one of 'obstacles', 'generator', 'environments', 'mesh' or 'points'")
        if self.environments is not None and self.robot is None:
            raise ValueError("environments: MoveIt planning scenes need a robot (robot.urdf)")
        if (self.mesh or self.points) and self.robot is not None:
            raise ValueError("a robot's obstacles are 'obstacles', a 'generator' or 'environments' (MoveIt "
                             "planning scenes, which may hold meshes)")
        if (self.mesh or self.points) and self.dim != 3:
            raise ValueError(f"a mesh or point cloud scene has dim 3, got {self.dim}")
        if self.d_min is not None and self.d_min >= self.d_max:
            raise ValueError(f"d_min ({self.d_min}) must be below d_max ({self.d_max})")
        return self
