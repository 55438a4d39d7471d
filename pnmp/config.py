"""The configuration schema: pydantic models of scenes, runs, methods and baselines, with errors that name
the file and the key.

The library reads no configuration folder: its callers (``pnmp_app.conf``) find the files, layer them and
hand over validated objects. A learned method's section is validated by its registered type's own model
(``pnmp.methods``), a subclass of :class:`MethodConfig`.
"""

from __future__ import annotations

import math
import re
from typing import Annotated, Any, Literal

from pydantic import (AfterValidator, BaseModel, ConfigDict, Field, SerializeAsAny, ValidationError, ValidationInfo,
                      field_validator, model_validator)
from pydantic import Strict as StrictType

from pnmp.bounds import MAX_COORDINATE
from pnmp.errors import PnmpError, short_repr

NAME_PATTERN = r"^[A-Za-z0-9_][A-Za-z0-9_.-]{0,99}$"   # names that become file names: no leading dot or dash
MAX_BOXES = 1000     # per environment: the box distance costs (points x boxes)
MAX_ENVS = 1000      # environments of a scene family


def check_name(name: str, option: str) -> str:
    """``name`` when it matches :data:`NAME_PATTERN`, else a one-line error naming ``option``."""
    if not re.fullmatch(NAME_PATTERN, name):
        raise PnmpError(f"{option}: {short_repr(name)} is not a name (letters, digits, '_', '.', '-', at most 100, "
                        f"not starting with '.' or '-')")
    return name


def _nonfinite_key(value: Any, key: str = "") -> str | None:
    """The key path of the first NaN or infinity in nested dicts and lists, else None."""
    if isinstance(value, float) and not math.isfinite(value):
        return key or "(value)"
    items = value.items() if isinstance(value, dict) else enumerate(value) if isinstance(value, list) else ()
    return next((k for sub, v in items if (k := _nonfinite_key(v, f"{key}.{sub}" if key else str(sub)))), None)


def _finite(value: dict[str, Any]) -> dict[str, Any]:
    key = _nonfinite_key(value)
    if key is not None:
        raise ValueError(f"{key}: expected a finite number")
    return value


FreeForm = Annotated[dict[str, Any], AfterValidator(_finite)]   # keys passed on unvalidated, numbers finite
Seed = Annotated[int, Field(ge=0, lt=2**31)]   # what numpy, torch, Lightning and OMPL all accept


class Strict(BaseModel):
    """Every config model: unknown keys refused, integers only as integers (no ``true``, no ``2.0``),
    every number finite."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)


# ----------------------------------------------------------------------------------------------- scenes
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


class MeshSpec(Strict):
    """A user's triangle mesh (OBJ, PLY, STL, GLB), path relative to the scene file. Inside a watertight
    mesh is solid; an open one (a scan) is signed by the ``inside`` test. ``grid`` nodes per axis."""

    path: str
    inside: Literal["winding", "parity"] = "winding"
    squash_axes: bool = False
    grid: int = Field(128, ge=8, le=512)


class PointsSpec(Strict):
    """A user's point cloud (PLY, XYZ, NPY): distance to the nearest point minus ``radius`` (no inside)."""

    path: str
    radius: float = Field(0.0, ge=0)
    squash_axes: bool = False
    grid: int = Field(128, ge=8, le=512)


LinkPair = Annotated[tuple[str, str], StrictType(False)]   # two link names, from a YAML list


class RobotSpec(Strict):
    """An arm from a URDF: a packaged model (``airo-models:ur5e``) or a URDF file (relative to the scene
    file), optionally with its MoveIt SRDF.

    The planned joints are ``joints``, or the SRDF's ``group``, or else every moving joint that mimics
    none; every other joint stays at ``fixed_joints``' value (radians or metres) or 0, and a mimic joint
    follows its joint. Their space, normalised to [-0.5, 0.5]^dof, is the scene's C-space; the obstacles
    live in the world frame (metres), with the URDF root placed at ``base_xyz`` / ``base_rpy``."""

    urdf: str
    srdf: str | None = None               # its <disable_collisions> pairs are allowed to touch
    group: str | None = None              # a planning group of the SRDF
    joints: list[str] | None = Field(None, min_length=1)
    fixed_joints: dict[str, float] = {}
    end_link: str | None = None           # the chain from the root to this link only (None: the whole tree)
    base_xyz: list[Annotated[float, Field(ge=-MAX_COORDINATE, le=MAX_COORDINATE)]] = Field([0.0, 0.0, 0.0], min_length=3,
                                                                                        max_length=3)
    base_rpy: list[float] = Field([0.0, 0.0, 0.0], min_length=3, max_length=3)
    spheres_per_shape: int = Field(8, ge=1, le=64)   # balls covering each collision mesh (robot-scene
                                                     # distance: conservative, pnmp/geometry/link_spheres.py)
    self_spheres_per_shape: int = Field(4, ge=1, le=64)  # smaller balls per mesh for self-collision
    sphere_tolerance: float = Field(0.015, gt=0)     # metres: self-collision balls' radius beyond the
                                                     # largest ball inside the link at the same centre
    allowed_collisions: list[LinkPair] = []          # link pairs never checked (besides adjacent ones)
    sdf_resolution: float = Field(0.01, gt=0)        # metres, the grid of the scene's signed distance
    path_step_rad: float = Field(0.01, gt=0)         # largest joint motion between success checks
    max_joint_speed: float = Field(1.0, gt=0)        # rad/s (m/s): a joint's speed limit where the URDF and
                                                     # joint_limits give none (trajectories written out)
    max_joint_acceleration: float = Field(2.0, gt=0)  # rad/s^2 (m/s^2): likewise, a joint's acceleration limit
    joint_limits: str | None = None                  # a MoveIt config's joint_limits.yaml (relative to the scene)

    @model_validator(mode="after")
    def _joints(self) -> RobotSpec:
        if self.group is not None and self.srdf is None:
            raise ValueError("group: a planning group needs the SRDF that defines it (robot.srdf)")
        if self.group is not None and self.joints is not None:
            raise ValueError("give either 'group' or 'joints', not both")
        return self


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
    planner: dict[str, Any] = {}   # PlannerSpec keys (pnmp.planning.planner_config), checked by the stages that plan
    plan_view_z: float | None = Field(None, ge=-0.5, le=0.5)  # 3-D: draw paths over the cut at this height
    presets: dict[str, dict[str, Any]] = {}
    # per method type, settings merged over the method's file for this scene (the step lengths of a 6-D
    # joint space, say); validated by that method's config
    methods: dict[str, dict[str, Any]] = {}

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


# ------------------------------------------------------------------------------------------ run config
class DataConfig(Strict):
    """Pair sampling: starts kept in the band d_min < d < d_max, goals along a random ray from the start."""

    pairs_per_env: int = Field(ge=1, le=10_000_000)
    seed: Seed = 0
    band_fraction: float = Field(1.0, ge=0, le=1)
    goal_min_distance: float | None = None  # redraw goals with d(goal) <= this (e.g. deep in a building's shell)
    candidate_batch: int = Field(200_000, ge=1000, le=10_000_000)


class ModelConfig(Strict):
    fourier_features: int = Field(128, ge=1, le=4096)
    fourier_std: float = Field(0.5, gt=0)
    encoder_width: int = Field(128, ge=1, le=4096)
    encoder_blocks: int = Field(2, ge=0, le=64)
    generator_blocks: int = Field(3, ge=0, le=64)
    softplus_beta: float = Field(10.0, gt=0)
    smooth_scale: float = Field(10.0, gt=0)
    tau_scale: float = Field(0.1, gt=0)
    per_environment: bool = False   # one network per environment (NTFields) instead of one for all
    seed: Seed = 0


class AlphaConfig(Strict):
    """The paper's progressive speed schedule, with its epoch scale compressed to ``period_epochs``; the
    speed trained to is S_alpha = alpha S* + 1 - alpha (``pnmp.training.schedules.scheduled_speed``)."""

    schedule: Literal["paper", "constant"] = "paper"
    start: float = Field(0.5, gt=0)
    final: float = Field(1.07, gt=0)
    period_epochs: float = Field(4000, gt=0)


class SpikeConfig(Strict):
    """Roll back an epoch whose loss rose by more than eta, at most max_retries times in a row and
    max_rollbacks times in all (each rollback adds an epoch, so this bounds the run's length)."""

    eta: float = Field(1.5, gt=1)
    max_retries: int = Field(5, ge=0)
    max_rollbacks: int = Field(100, ge=0)


class TrainConfig(Strict):
    epochs: int = Field(ge=1)
    steps_per_epoch: int = Field(ge=1)
    batch_size: int = Field(ge=1, le=1_000_000)
    lr: float = Field(1e-3, gt=0)
    lr_final: float = Field(5e-4, gt=0)
    lr_decay_fraction: float = Field(0.1, ge=0, le=1)
    weight_decay: float = Field(0.1, ge=0)
    alpha: AlphaConfig = AlphaConfig()
    spike: SpikeConfig = SpikeConfig()
    viscosity_scale: float = Field(1.0, ge=0)
    field_images_every: int = Field(10, ge=1)
    snapshot_every_s: float | None = Field(None, gt=0)   # field snapshots for SR against training time (`pnmp progress`)
    time_budget_s: float | None = Field(None, gt=0)      # stop at the first epoch end past this many training seconds
    accelerator: Literal["auto", "cpu", "gpu", "cuda", "mps", "tpu"] = "auto"   # Lightning's Trainer options
    devices: int | str = 1         # per node: 2, -1 (all), "auto", "0,1", ...
    num_nodes: int = Field(1, ge=1)
    strategy: str = "auto"         # ddp for several devices or nodes
    start_timeout_s: float = Field(30.0, gt=0)   # how long a distributed start waits for all processes to join
    precision: Literal["16-true", "16-mixed", "bf16-true", "bf16-mixed", "32-true", "64-true", "transformer-engine",
                       "transformer-engine-float16", "64", "32", "16", "bf16", 64, 32, 16] = "32-true"
    trainer: FreeForm = {}         # any other lightning.Trainer keyword (e.g. gradient_clip_val)
    seed: Seed = 0

    @field_validator("devices")
    @classmethod
    def _devices(cls, v: int | str) -> int | str:
        if isinstance(v, int) and not (v >= 1 or v == -1):
            raise ValueError("a number of devices is at least 1 (or -1: all of them)")
        return v


class FeasibleConfig(Strict):
    """Which candidate queries are kept for evaluation (``pnmp.planning.feasible``): those that ``planner``
    (a baseline of type ``ompl`` in conf/baselines, with its params) connects within ``time_limit`` seconds
    by a path that passes the success check. Disabled: the first ``queries_per_env`` candidates, unfiltered."""

    enabled: bool = True
    planner: str = Field("rrt_connect", pattern=NAME_PATTERN)
    time_limit: float = Field(30.0, gt=0)             # CPU seconds per candidate; one never connected costs all of it
    workers: int = Field(2, ge=1, le=256)             # processes; 1: in the stage's own process (none to start)
    candidates_per_query: int = Field(4, ge=1, le=1000)   # at most this many candidates drawn per kept query


class EvalConfig(Strict):
    queries_per_env: int = Field(ge=1, le=100_000)
    seed: Seed = 12345
    clearance: float | None = Field(None, ge=0)
    feasible: FeasibleConfig = FeasibleConfig()
    single_query_samples: int = Field(20, ge=0)
    plot_queries: int = Field(12, ge=0)
    planner: dict[str, Any] = {}   # this run's changes to the scene's planner (PlannerSpec keys)


class MethodConfig(Strict):
    """A learned method's section: its name, its registered ``type`` (``pnmp.methods``), the label its rows
    show, and the planner changes it evaluates with (``PlannerSpec`` keys over the scene's planner). Each
    type adds its own fields in a subclass."""

    name: str = Field(pattern=NAME_PATTERN)
    type: str
    label: str = ""
    planner: dict[str, Any] = {}


class SupervisedConfig(Strict):
    """Expert data for ``supervised_fmm``: FMM travel times from ``sources_per_env`` seeded free points,
    to goals at grid nodes, ``pairs_per_source`` pairs from each."""

    sources_per_env: int = Field(64, ge=1)
    pairs_per_source: int = Field(2000, ge=1)
    seed: Seed = 0


class FieldErrorConfig(Strict):
    """Mean |T - T_FMM| over free grid nodes, from ``sources_per_env`` seeded free sources."""

    sources_per_env: int = Field(8, ge=1)
    points_per_source: int = Field(2000, ge=1)
    seed: Seed = 7


class RunConfig(Strict):
    preset: str
    method: SerializeAsAny[MethodConfig] | None = None   # None for stages that train nothing
    data: DataConfig
    model: ModelConfig = ModelConfig()
    train: TrainConfig
    evaluate: EvalConfig
    supervised: SupervisedConfig = SupervisedConfig()
    field_error: FieldErrorConfig = FieldErrorConfig()
    baselines: dict[str, dict[str, Any]] = {}


# ------------------------------------------------------------------------------------------- errors
def _describe(err: dict[str, Any]) -> tuple[str, str]:
    """The key and the message of one pydantic error, with the value it got (not for a missing key, nor
    for a check of the whole model, whose value is the whole file)."""
    key = ".".join(str(p) for p in err["loc"]) or "(top level)"
    msg = err["msg"]
    if err["type"] == "extra_forbidden":
        msg = "unknown key"
    return key, f"{msg} (got {short_repr(err['input'])})" if err["type"] != "missing" and err["loc"] else msg


def validation_error(source: str, exc: ValidationError, prefix: str = "") -> PnmpError:
    """The first pydantic error as one line: ``source: prefix + key: message (got value)``."""
    key, msg = _describe(exc.errors()[0])
    return PnmpError(f"{source}: {prefix}{key}: {msg}")


class BaselineConfig(Strict):
    """``conf/baselines/<name>.yaml``: a registered baseline type and its parameters."""

    name: str = Field(pattern=NAME_PATTERN)
    type: str
    label: str = ""
    params: dict[str, Any] = {}
