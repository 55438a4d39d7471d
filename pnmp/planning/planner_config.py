"""The neural planner's settings (``planner:`` of a scene, a method or ``evaluate.planner``): the loop's
beta, d_g and max_iters, and the rules it plans with, each section validated by its part's own model, and
how the layers of a run are merged into one."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BeforeValidator, Field, SerializeAsAny, ValidationError, model_validator

from pnmp.config import RunConfig
from pnmp.scenes.scene_config import SceneConfig
from pnmp.schema import Strict, validation_error
from pnmp.errors import short_repr
from pnmp.planning.joins import JoinSpec
from pnmp.planning.repair import RepairSpec
from pnmp.planning.smoothing import SmoothingSpec
from pnmp.planning.stall_restart import RestartSpec
from pnmp.planner_steps import StepConfig, step_config
from pnmp.planning import free_segment_step  # noqa: F401  (registers the free_segment step rule)
from pnmp.planning.gradient_step import GradientStep


class PlannerSpec(Strict):
    """Bidirectional planner (``pnmp.planning.planner``): ``step`` (a registered step rule and its settings,
    ``pnmp.planner_steps``) moves both ends of each query until they are joined by ``join``
    (``pnmp.planning.joins``: within ``d_g``, through free segments, by line of sight), at most ``max_iters``
    iterations; ``restart`` (null: none) restarts stalled queries (``pnmp.planning.stall_restart``);
    ``beta`` is the step's length scale: a gradient step is beta S long. ``smoothing`` and ``repair``
    post-process the paths in evaluation (``pnmp.planning.evaluation.postprocess``)."""

    beta: float = Field(0.03, gt=0)
    d_g: float = Field(0.06, gt=0)
    max_iters: int = Field(400, ge=1, le=100_000)
    step: Annotated[SerializeAsAny[StepConfig], BeforeValidator(step_config)] = GradientStep.Config()
    join: JoinSpec = JoinSpec()
    restart: RestartSpec | None = None
    # grad tau by the torch module (forward and autograd), the compiled CPU pass built from it, or auto: the
    # compiled pass for up to 4096 queries on the CPU where it computes the network, else the module
    backend: Literal["torch", "compiled", "auto"] = "auto"
    smoothing: SmoothingSpec = SmoothingSpec()
    repair: RepairSpec = RepairSpec()

    @model_validator(mode="after")
    def _step_fits(self) -> PlannerSpec:
        self.step.check(self.beta)
        return self

    @property
    def tests_segments(self) -> bool:
        """Whether the planner needs the scene's segment test."""
        return self.step.tests_segments or self.join.tests_segments

    def changed(self, changes: dict[str, Any]) -> PlannerSpec:
        """This planner with ``changes`` (:func:`merged`), validated."""
        return PlannerSpec.model_validate(merged(self.model_dump(), changes))


def merged(base: dict[str, Any], changes: dict[str, Any]) -> dict[str, Any]:
    """``base`` with ``changes``, section by section (a dict in both is merged key by key, at any depth),
    except that a section whose ``rule`` changes is replaced: another rule has other keys."""
    out = dict(base)
    for key, value in changes.items():
        old = base.get(key)
        same_rule = not isinstance(value, dict) or "rule" not in value or (isinstance(old, dict)
                                                                           and old.get("rule") == value["rule"])
        out[key] = merged(old, value) if isinstance(value, dict) and isinstance(old, dict) and same_rule else value
    return out


def scene_planner(scene: SceneConfig, scene_path: Path | str, defaults: dict[str, Any] | None = None) -> PlannerSpec:
    """The scene's own planner over ``defaults`` (a robot's, by rule: ``RunConfig.planner_defaults``), or a
    one-line error naming the file and the key."""
    try:
        return PlannerSpec.model_validate(merged(PlannerSpec.model_validate(defaults or {}).model_dump(), scene.planner))
    except ValidationError as exc:
        raise validation_error(str(scene_path), exc, prefix="planner.") from None


def planner_spec(scene: SceneConfig, scene_path: Path, run: RunConfig) -> PlannerSpec:
    """The scene's planner (over the run's ``planner_defaults``) with the method's ``planner`` and then the
    run's ``evaluate.planner`` changes (:func:`merged`)."""
    changes: dict[str, Any] = {}
    for layer in (run.method.planner if run.method else {}, run.evaluate.planner):
        changes = merged(changes, layer)
    try:
        return PlannerSpec.model_validate(merged(scene_planner(scene, scene_path, run.planner_defaults).model_dump(),
                                                 changes))
    except ValidationError as exc:
        raise validation_error(f"{scene_path} planner with {short_repr(changes)}", exc) from None
