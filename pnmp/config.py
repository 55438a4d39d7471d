"""A run's configuration, assembled from each part's own models.

Each part's models live beside it: the scene file's in ``pnmp.scenes.scene_config`` (its robot's in
``pnmp.robots.robot_config``), the data's and the model's in their packages, the training's beside its
package (``pnmp.training_config``), a learned method's in ``pnmp.methods.method_config`` (each registered
type's own model a subclass, ``pnmp.methods``), a baseline's in ``pnmp.baselines.baseline_config``; what
they share in ``pnmp.schema``; the planner's in ``pnmp.planning.planner_config``, which layers a scene's,
a method's and a run's planner sections (plain mappings here) into one. The library reads no configuration folder: its callers (``pnmp_app.conf``)
find the files, layer them and hand over validated objects.
"""

from __future__ import annotations

from typing import Any

from pydantic import Field, SerializeAsAny

from pnmp.data.data_config import DataConfig, SupervisedConfig
from pnmp.methods.method_config import MethodConfig
from pnmp.model.model_config import ModelConfig
from pnmp.scenes.scene_config import SceneConfig
from pnmp.schema import NAME_PATTERN, Seed, Strict
from pnmp.training_config import TrainConfig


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
    # the planner's settings below the scene file's ``planner:`` (a robot's, by rule:
    # ``pnmp.robots.robot_defaults.planner_defaults``); a run's own changes go in evaluate.planner
    planner_defaults: dict[str, Any] = {}
