"""A run's configuration, assembled from each part's own models, and the planner's settings.

Each part's models live beside it: the scene file's in ``pnmp.scenes.scene_config`` (its robot's in
``pnmp.robots.robot_config``), the data's and the model's in their packages, the training's beside its
package (``pnmp.training_config``), a learned method's in ``pnmp.methods.method_config`` (each registered
type's own model a subclass, ``pnmp.methods``), a baseline's in ``pnmp.baselines.baseline_config``; what
they share in ``pnmp.schema``. The library reads no configuration folder: its callers (``pnmp_app.conf``)
find the files, layer them and hand over validated objects.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Literal

from pydantic import Field, SerializeAsAny, ValidationError, model_validator

from pnmp.data.data_config import DataConfig, SupervisedConfig
from pnmp.errors import short_repr
from pnmp.methods.method_config import MethodConfig
from pnmp.model.model_config import ModelConfig
from pnmp.scenes.scene_config import SceneConfig
from pnmp.schema import NAME_PATTERN, Seed, Strict, validation_error
from pnmp.training_config import TrainConfig


# ------------------------------------------------------------------------------------------ the planner
class SmoothingSpec(Strict):
    """Shortcut smoothing of a learned planner's successful paths (``pnmp.planning.smoothing``): a greedy
    pass to the farthest visible vertex, then random shortcuts between points on the path, each one a
    straight segment that passes the success check's own segment test. A failed path is left as it is."""

    enabled: bool = True
    time_budget_s: float = Field(0.05, gt=0)   # seconds per query (a batch of Q queries gets Q times this)
    max_rounds: int = Field(100, ge=0)         # random-shortcut rounds at most (one try per query and round)
    seed: Seed = 0                             # of the random shortcuts


class RepairSpec(Strict):
    """Repair of a learned planner's failed paths (``pnmp.planning.repair``): the longest free prefix and
    suffix are kept and the gap between them is joined by OMPL's RRT-Connect, then smoothed. Reported as
    its own row (``repair_*`` metrics); the method's own row never includes it."""

    enabled: bool = False
    time_limit_s: float = Field(0.5, gt=0)     # RRT-Connect's budget per repaired query
    smoothing_time_budget_s: float = Field(0.2, gt=0)   # smoothing's per repaired path (it keeps the planner's
                                                        # long traces: more vertices than a finished path)
    seed: Seed = 0                             # of OMPL's random number generator


class PlannerSpec(Strict):
    """Bidirectional gradient planner: q <- q - beta S^2 grad T, until |q_s - q_g| < d_g
    (``pnmp.planning.planner``). With the scene's segment test: ``straight_first`` answers a query by its
    straight segment when that is free, before any step; ``checked`` joins the ends only by a free
    segment; every ``connect_every`` iterations (0: never) they are joined as soon as the segment between
    them is free; ``stall_window`` iterations (0: off) without the ends closing by beta restart them by a
    jump of ``stall_jump`` steps; with ``lookahead_directions`` K > 0 each step is the best of K spread
    steps of length beta and the one towards the other end, by c(q, q') + T(q', other), with ``free_steps``
    only those along a segment the scene's test passes; with ``free_beta`` (> beta) a step is a gradient
    step of free_beta S where its segment is free and the planner's own step (of beta) where not.
    ``smoothing`` and ``repair`` post-process the paths in evaluation (``pnmp.planning.evaluation.postprocess``)."""

    beta: float = Field(0.03, gt=0)
    d_g: float = Field(0.06, gt=0)
    max_iters: int = Field(400, ge=1, le=100_000)
    straight_first: bool = True
    checked: bool = False
    connect_every: int = Field(2, ge=0)
    stall_window: int = Field(0, ge=0)
    stall_jump: float = Field(5.0, gt=0)
    lookahead_directions: int = Field(0, ge=0, le=1024)   # > 0: steps by the Bellman rule with the scene's speed
    lookahead_pieces: int = Field(4, ge=1, le=1024)
    free_steps: bool = False   # lookahead: only steps along free segments (the scene's segment test per candidate)
    free_beta: float | None = Field(None, gt=0)   # a gradient step of free_beta S where its segment is free
    smoothing: SmoothingSpec = SmoothingSpec()
    repair: RepairSpec = RepairSpec()
    # grad tau by the torch module (forward and autograd), the compiled CPU pass built from it, or auto: the
    # compiled pass for up to 4096 queries on the CPU where it computes the network, else the module
    backend: Literal["torch", "compiled", "auto"] = "auto"

    @model_validator(mode="after")
    def _steps(self) -> PlannerSpec:
        if self.free_beta is not None and self.free_beta <= self.beta:
            raise ValueError(f"free_beta: the step along free segments must be longer than beta ({self.beta}), "
                             f"got {self.free_beta}")
        return self

    @property
    def tests_segments(self) -> bool:
        """Whether the planner needs the scene's segment test."""
        return (self.straight_first or self.checked or self.connect_every > 0 or self.free_steps
                or self.free_beta is not None)


def scene_planner(scene: SceneConfig, scene_path: Path) -> PlannerSpec:
    """The scene file's ``planner`` section as the planner's settings; a one-line error naming the scene
    file and the key (``<scene.yaml>: planner.beta: ...``)."""
    try:
        return PlannerSpec.model_validate(scene.planner)
    except ValidationError as exc:
        raise validation_error(str(scene_path), exc, prefix="planner.") from None


# ------------------------------------------------------------------------------- evaluation (planning)
# Here, not in pnmp.planning, while PlannerSpec is here: pnmp.planning imports this module for it, so this
# module importing pnmp.planning would be an import cycle between them; they move with it.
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
    hard_only: bool = False   # only candidates whose straight segment fails the success check (need planning)
    feasible: FeasibleConfig = FeasibleConfig()
    single_query_samples: int = Field(20, ge=0)
    plot_queries: int = Field(12, ge=0)
    planner: dict[str, Any] = {}   # this run's changes to the scene's planner (PlannerSpec keys)


class FieldErrorConfig(Strict):
    """Mean |T - T_FMM| over free grid nodes, from ``sources_per_env`` seeded free sources."""

    sources_per_env: int = Field(8, ge=1)
    points_per_source: int = Field(2000, ge=1)
    seed: Seed = 7


# ------------------------------------------------------------------------------------------ run config
def _merge_sections(base: dict[str, Any], changes: dict[str, Any]) -> dict[str, Any]:
    """``base`` with ``changes``; where both hold a dict under a key, the two dicts merged one level deep."""
    return {**base, **{k: {**base[k], **v} if isinstance(v, dict) and isinstance(base.get(k), dict) else v
                       for k, v in changes.items()}}


def planner_spec(scene: SceneConfig, scene_path: Path, run: RunConfig) -> PlannerSpec:
    """The scene's planner with the method's ``planner`` and then the run's ``evaluate.planner`` changes;
    a section (``smoothing``, ``repair``) is changed key by key."""
    changes: dict[str, Any] = {}
    for layer in (run.method.planner if run.method else {}, run.evaluate.planner):
        changes = _merge_sections(changes, layer)
    try:
        return PlannerSpec.model_validate(_merge_sections(scene_planner(scene, scene_path).model_dump(), changes))
    except ValidationError as exc:
        raise validation_error(f"{scene_path} planner with {short_repr(changes)}", exc) from None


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
