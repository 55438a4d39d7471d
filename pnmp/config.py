"""Configuration as data: YAML files in ``conf/`` validated by pydantic, with errors that name file and key.

A run's configuration is layered: the preset (``conf/presets/<preset>.yaml``), then the method
(``conf/methods/<method>.yaml``), then the scene's own per-preset overrides (``presets.<preset>`` in the
scene file), then ``--set key=value`` overrides. Every leaf remembers which layer set it, so a bad value is
reported against the file that holds it.
"""

from __future__ import annotations

import copy
import os
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, PositiveFloat, ValidationError, ValidationInfo, field_validator, model_validator

from pnmp.errors import PnmpError

def conf_dir() -> Path:
    """``$PNMP_CONF_DIR``, else ``./conf`` of the project the command runs in, else the one beside the package."""
    if os.environ.get("PNMP_CONF_DIR"):
        return Path(os.environ["PNMP_CONF_DIR"])
    local = Path.cwd() / "conf"
    return local if (local / "presets").is_dir() else Path(__file__).resolve().parent.parent / "conf"





class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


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
            raise ValueError(f"side lengths must be positive, got {v}")
        return v


class GeneratorSpec(Strict):
    """A seeded scene generator (a module in ``pnmp/scenes/generators``) and its parameters."""

    type: str
    seed: int = 0
    n_envs: int = Field(1, ge=1)
    params: dict[str, Any] = {}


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


class PlannerSpec(Strict):
    """Bidirectional gradient planner: q <- q - beta S^2 grad T, until |q_s - q_g| < d_g
    (``pnmp.planning.planner``). ``checked``: join the ends only by a free segment, and every
    ``connect_every`` iterations (0: never) as soon as one is; ``stall_window`` iterations (0: off)
    without the ends closing by beta restart them by a jump of ``stall_jump`` steps; with
    ``lookahead_directions`` K > 0 each step is the best of K spread steps of length beta and the one
    towards the other end, by c(q, q') + T(q', other)."""

    beta: float = Field(0.03, gt=0)
    d_g: float = Field(0.06, gt=0)
    max_iters: int = Field(400, ge=1)
    checked: bool = False
    connect_every: int = Field(0, ge=0)
    stall_window: int = Field(0, ge=0)
    stall_jump: float = Field(5.0, gt=0)
    lookahead_directions: int = Field(0, ge=0)   # > 0: steps by the Bellman rule with the scene's speed
    lookahead_pieces: int = Field(4, ge=1)

    @model_validator(mode="after")
    def _line_of_sight(self) -> PlannerSpec:
        if self.connect_every and not self.checked:
            raise ValueError(f"connect_every ({self.connect_every}) needs checked: true (it joins by checked segments)")
        return self


class RobotSpec(Strict):
    """A serial arm from a URDF: a packaged model (``airo-models:ur5e``) or a path to a URDF file.

    Its joint space, normalised to [-0.5, 0.5]^dof, is the scene's C-space; the obstacles live in its
    world frame (metres), with the URDF root placed at ``base_xyz`` / ``base_rpy``."""

    urdf: str
    end_link: str = "tool0"
    base_xyz: list[float] = Field([0.0, 0.0, 0.0], min_length=3, max_length=3)
    base_rpy: list[float] = Field([0.0, 0.0, 0.0], min_length=3, max_length=3)
    surface_points: int = Field(640, ge=8)           # points on all links for the fast distance
    sphere_tolerance: float = Field(0.015, gt=0)      # metres: self-collision spheres' excess over the links
    allowed_collisions: list[tuple[str, str]] = []   # link pairs never checked (besides adjacent ones)
    sdf_resolution: float = Field(0.01, gt=0)        # metres, the grid of the scene's signed distance
    path_step_rad: float = Field(0.01, gt=0)         # largest joint motion between success checks


class SceneConfig(Strict):
    """A scene family: one or more environments in the configuration space [-0.5, 0.5]^dim. Without a
    robot the configuration is a point of the workspace (dim 2 or 3); with one, dim is its number of joints."""

    name: str = Field(pattern=r"^[A-Za-z0-9_.-]+$")
    robot: RobotSpec | None = None
    dim: int
    obstacles: list[BoxSpec] | None = None
    generator: GeneratorSpec | None = None
    mesh: MeshSpec | None = None
    points: PointsSpec | None = None
    d_max: float = Field(0.1, gt=0)
    d_min: float | None = Field(None, gt=0)
    planner: PlannerSpec = PlannerSpec()
    plan_view_z: float | None = Field(None, ge=-0.5, le=0.5)  # 3-D: draw paths over the cut at this height
    presets: dict[str, dict[str, Any]] = {}

    @field_validator("dim")
    @classmethod
    def _dim(cls, v: int, info: ValidationInfo) -> int:
        if info.data.get("robot") is None and v not in (2, 3):
            raise ValueError("a scene without a robot has dim 2 or 3 (with one, its number of joints)")
        return v

    @model_validator(mode="after")
    def _check(self) -> SceneConfig:
        sources = [self.obstacles, self.generator, self.mesh, self.points]
        if sum(s is not None for s in sources) != 1:
            raise ValueError("give exactly one of 'obstacles', 'generator', 'mesh' or 'points'")
        if (self.mesh or self.points) and self.dim != 3:
            raise ValueError(f"a mesh or point cloud scene has dim 3, got {self.dim}")
        if self.d_min is not None and self.d_min >= self.d_max:
            raise ValueError(f"d_min ({self.d_min}) must be below d_max ({self.d_max})")
        return self

    @property
    def speed_d_min(self) -> float:
        """d_min defaults to d_max / 10, as in the paper."""
        return self.d_min if self.d_min is not None else self.d_max / 10


# ------------------------------------------------------------------------------------------ run config
class DataConfig(Strict):
    """Pair sampling: starts kept in the band d_min < d < d_max, goals along a random ray from the start."""

    pairs_per_env: int = Field(ge=1)
    seed: int = 0
    band_fraction: float = Field(1.0, ge=0, le=1)
    goal_min_distance: float | None = None  # redraw goals with d(goal) <= this (e.g. deep in a building's shell)
    candidate_batch: int = Field(200_000, ge=1000)


class ModelConfig(Strict):
    fourier_features: int = Field(128, ge=1)
    fourier_std: float = Field(0.5, gt=0)
    fourier_scales: list[PositiveFloat] = Field([1.0], min_length=1)   # column j's std is fourier_std x scales[j mod len]
    encoder_width: int = Field(128, ge=1)
    encoder_blocks: int = Field(2, ge=0)
    generator_blocks: int = Field(3, ge=0)
    softplus_beta: float = Field(10.0, gt=0)
    smooth_scale: float = Field(10.0, gt=0)
    tau_scale: float = Field(0.1, gt=0)
    per_environment: bool = False   # one network per environment (NTFields) instead of one for all
    seed: int = 0


class AlphaConfig(Strict):
    """The paper's progressive speed schedule, with its epoch scale compressed to ``period_epochs``, and how
    alpha blends the ground-truth speed with free space (``pnmp.training.schedules.scheduled_speed``)."""

    schedule: Literal["paper", "constant"] = "paper"
    blend: Literal["linear", "geometric"] = "linear"   # S_alpha = alpha S* + 1 - alpha (paper), or S*^alpha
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
    batch_size: int = Field(ge=1)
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
    accelerator: str = "auto"
    devices: int | str = 1
    strategy: str = "auto"
    precision: str = "32-true"
    seed: int = 0


class EvalConfig(Strict):
    queries_per_env: int = Field(ge=1)
    seed: int = 12345
    clearance: float | None = Field(None, ge=0)
    single_query_samples: int = Field(20, ge=0)
    plot_queries: int = Field(12, ge=0)
    planner: dict[str, Any] = {}   # this run's changes to the scene's planner (PlannerSpec keys)


class BellmanConfig(Strict):
    """The temporal-difference term (``pnmp.model.bellman``): its weight against the Eikonal loss, the step
    lengths in configuration-space units, the spread directions tried at each, whether -grad T is tried
    too (``greedy``, needs the Eikonal loss's gradient), the longest piece of a step at which S is read
    (in configuration-space units: thinner than the thinnest obstacle with its slow band), the
    share of pairs whose end q is redrawn uniformly in the box each step (the pairs' starts lie near
    obstacles; Bellman's equation must hold everywhere, and needs no label at q), and how many steps
    each target is fitted for (``reuse``: a step computes targets for batch / reuse new pairs, whose
    candidates cost ~18 forward passes per step of the horizon, and fits the last ``reuse`` steps' targets); ``horizon``
    h takes h - 1 greedy steps before the one-step minimum (an h-step return); ``speed_grid``
    reads S* from a grid of at most that many nodes per environment (``pnmp.data.labels.SpeedOracle``)
    instead of the scene's distance."""

    weight: float = Field(1.0, gt=0)
    steps: list[PositiveFloat] = Field([0.1], min_length=1)
    directions: int = Field(4, ge=0)
    greedy: bool = True
    piece_length: PositiveFloat = 0.02
    fresh_fraction: float = Field(0.0, ge=0, le=1)   # share of pairs whose end q is redrawn uniformly each step
    reuse: int = Field(1, ge=1)
    horizon: int = Field(1, ge=1)
    speed_grid: int | None = Field(None, ge=9)   # S* read from a grid of this many nodes (point robots)


class MethodConfig(Strict):
    """A training method: the loss, the viscosity eps and an optional Bellman term (the schedule and model
    it needs are overrides)."""

    name: str
    loss: Literal["pntfields", "ntfields", "supervised_fmm", "bellman"] = "pntfields"
    viscosity: float = Field(1e-3, ge=0)
    bellman: BellmanConfig | None = None
    description: str = ""

    @model_validator(mode="after")
    def _bellman(self) -> MethodConfig:
        if self.loss == "bellman" and self.bellman is None:
            raise ValueError("loss: bellman needs a bellman: section (its steps and directions)")
        if self.bellman is not None and self.bellman.fresh_fraction and self.loss != "bellman":
            raise ValueError("bellman.fresh_fraction needs loss: bellman (a fresh start has no speed label)")
        if self.loss == "bellman" and self.bellman.greedy:
            raise ValueError("loss: bellman trains no gradient of T: set bellman.greedy: false")
        return self


class SupervisedConfig(Strict):
    """Expert data for ``supervised_fmm``: FMM travel times from ``sources_per_env`` seeded free points,
    to goals at grid nodes, ``pairs_per_source`` pairs from each."""

    sources_per_env: int = Field(64, ge=1)
    pairs_per_source: int = Field(2000, ge=1)
    seed: int = 0


class FieldErrorConfig(Strict):
    """Mean |T - T_FMM| over free grid nodes, from ``sources_per_env`` seeded free sources."""

    sources_per_env: int = Field(8, ge=1)
    points_per_source: int = Field(2000, ge=1)
    seed: int = 7


def planner_spec(scene: SceneConfig, scene_path: Path, run: RunConfig) -> PlannerSpec:
    """The scene's planner with the run's ``evaluate.planner`` changes, validated."""
    try:
        return PlannerSpec.model_validate({**scene.planner.model_dump(), **run.evaluate.planner})
    except ValidationError as exc:
        raise validation_error(f"{scene_path} planner with evaluate.planner {run.evaluate.planner}", exc) from None


class RunConfig(Strict):
    preset: str
    method: MethodConfig
    data: DataConfig
    model: ModelConfig = ModelConfig()
    train: TrainConfig
    evaluate: EvalConfig
    supervised: SupervisedConfig = SupervisedConfig()
    field_error: FieldErrorConfig = FieldErrorConfig()
    baselines: dict[str, dict[str, Any]] = {}


# ------------------------------------------------------------------------------------------- loading
def read_yaml(path: Path) -> dict[str, Any]:
    """Parse a YAML mapping, or raise a one-line PnmpError naming the file."""
    if not path.is_file():
        raise PnmpError(f"{path}: file not found")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1})" if mark else ""
        raise PnmpError(f"{path}{where}: not valid YAML: {getattr(exc, 'problem', exc)}") from None
    if not isinstance(data, dict):
        raise PnmpError(f"{path}: expected a mapping of keys to values, got {type(data).__name__}")
    return data


def _describe(err: dict[str, Any]) -> tuple[str, str]:
    key = ".".join(str(p) for p in err["loc"]) or "(top level)"
    msg = err["msg"]
    if err["type"] == "extra_forbidden":
        msg = "unknown key"
    return key, f"{msg} (got {err['input']!r})" if err["type"] != "missing" else msg


def validation_error(source: str, exc: ValidationError) -> PnmpError:
    """The first pydantic error as one line: ``source: key: message (got value)``."""
    key, msg = _describe(exc.errors()[0])
    return PnmpError(f"{source}: {key}: {msg}")


def resolve_scene_path(scene: str) -> Path:
    """A scene is a name of a file in ``conf/scenes`` or a path to a user's YAML file."""
    as_path = Path(scene)
    if as_path.suffix in (".yaml", ".yml") or as_path.exists():
        return as_path
    path = conf_dir() / "scenes" / f"{scene}.yaml"
    if not path.exists():
        known = ", ".join(sorted(p.stem for p in (conf_dir() / "scenes").glob("*.yaml")))
        raise PnmpError(f"--scene: unknown scene {scene!r} (known: {known}; or give a path to a YAML file)")
    return path


def load_scene_config(scene: str) -> tuple[SceneConfig, Path]:
    path = resolve_scene_path(scene)
    try:
        return SceneConfig.model_validate(read_yaml(path)), path
    except ValidationError as exc:
        raise validation_error(str(path), exc) from None


def _merge(base: dict, layer: dict, source: str, sources: dict, prefix: tuple = ()) -> None:
    """Deep-merge ``layer`` into ``base``, recording in ``sources`` which file set each key path."""
    for key, value in layer.items():
        path = (*prefix, key)
        if isinstance(value, dict) and isinstance(base.get(key), dict):
            _merge(base[key], value, source, sources, path)
        else:
            base[key] = copy.deepcopy(value)
        sources[path] = source


def parse_override(text: str) -> tuple[list[str], Any]:
    """``train.epochs=10`` -> (["train", "epochs"], 10); the value is parsed as YAML."""
    if "=" not in text:
        raise PnmpError(f"--set: expected key=value, got {text!r}")
    key, raw = text.split("=", 1)
    if not key.strip():
        raise PnmpError(f"--set: empty key in {text!r}")
    try:
        value = yaml.safe_load(raw)
    except yaml.YAMLError:
        value = raw
    return key.strip().split("."), value


def _nest(keys: list[str], value: Any) -> dict:
    out: Any = value
    for k in reversed(keys):
        out = {k: out}
    return out


def load_run_config(
    scene: SceneConfig, scene_path: Path, preset: str, method: str, overrides: list[str] = ()
) -> RunConfig:
    """Resolve preset <- method <- scene overrides <- --set, and validate with errors naming their file."""
    merged: dict[str, Any] = {}
    sources: dict[tuple, str] = {}
    preset_path = conf_dir() / "presets" / f"{preset}.yaml"
    if not preset_path.exists():
        raise PnmpError(f"--preset: unknown preset {preset!r} (known: {_names('presets')})")
    method_path = conf_dir() / "methods" / f"{method}.yaml"
    if not method_path.exists():
        raise PnmpError(f"--method: unknown method {method!r} (known: {_names('methods')})")
    _merge(merged, read_yaml(preset_path), _shown(preset_path), sources)
    method_layer = read_yaml(method_path)
    method_overrides = method_layer.pop("overrides", {}) or {}
    _merge(merged, {"method": method_layer}, _shown(method_path), sources)
    _merge(merged, method_overrides, _shown(method_path), sources)
    _merge(merged, scene.presets.get(preset, {}), f"{scene_path} (presets.{preset})", sources)
    for text in overrides:
        keys, value = parse_override(text)
        _merge(merged, _nest(keys, value), f"--set {text}", sources)
    merged["preset"] = preset
    try:
        return RunConfig.model_validate(merged)
    except ValidationError as exc:
        loc = tuple(exc.errors()[0]["loc"])
        source = next((sources[loc[:n]] for n in range(len(loc), 0, -1) if loc[:n] in sources), str(preset_path))
        raise validation_error(source, exc) from None


class BaselineConfig(Strict):
    """``conf/baselines/<name>.yaml``: a registered baseline type and its parameters."""

    name: str = Field(pattern=r"^[A-Za-z0-9_.-]+$")
    type: str
    label: str = ""
    params: dict[str, Any] = {}
    description: str = ""


def load_baseline_config(name: str, run: RunConfig) -> tuple[BaselineConfig, str]:
    """The baseline's file with the preset's ``baselines.<name>`` params merged over it; returns the config
    and a description of where its params came from (for error messages)."""
    path = conf_dir() / "baselines" / f"{name}.yaml"
    if not path.exists():
        raise PnmpError(f"--baseline: unknown baseline {name!r} (known: {_names('baselines')})")
    try:
        cfg = BaselineConfig.model_validate(read_yaml(path))
    except ValidationError as exc:
        raise validation_error(_shown(path), exc) from None
    overrides = run.baselines.get(name, {})
    source = _shown(path) + (f" with presets/{run.preset}.yaml baselines.{name}" if overrides else "")
    return cfg.model_copy(update={"params": {**cfg.params, **overrides}}), source


def _shown(path: Path) -> str:
    """A config path as the user would type it: relative to the working directory when inside it."""
    try:
        return str(path.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def _names(folder: str) -> str:
    return ", ".join(sorted(p.stem for p in (conf_dir() / folder).glob("*.yaml")))
