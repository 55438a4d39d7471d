"""Step rules of the neural planner as plug-ins: a module registers its rule with ``@register("name")``.

A rule is a :class:`StepRule` subclass with its settings (a :class:`StepConfig` subclass: the keys its
``planner.step`` section may set, ``rule`` naming it). Built once per call of ``pnmp.planning.planner.plan``
with that call's :class:`Planning`, it moves both ends of every active query by one step. The planner's
own rules (``pnmp.planning.gradient_step``, ``pnmp.planning.free_segment_step``) register when its settings
(``pnmp.planning.planner_config``) are imported; a method's rule (``bellman``'s lookahead, in
``pnmp.methods.bellman``) when its package is, as the methods are. A new rule is one module plus its
settings; the loop (``pnmp.planning.planner``) is unchanged. This interface imports no planning code, so
that a method's package can hold a rule without its training depending on the planner.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar, Protocol

import numpy as np
from pydantic import BaseModel

from pnmp.schema import Strict
from pnmp.errors import PnmpError
from pnmp.registry import Registry

SpeedArrays = Callable[[np.ndarray, np.ndarray], np.ndarray]   # (points (N, d), env (N,)) -> S (N,)
SegmentTest = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]   # (a, b, env) -> (N,) bool


class Passes(Protocol):
    """The field's passes a rule steps with (``pnmp.planning.time_gradients.TimeGradients``)."""

    def step(self, xs: np.ndarray, xg: np.ndarray, env: np.ndarray, beta: float) -> tuple[np.ndarray, np.ndarray]:
        """Both ends after the gradient step of beta S."""

    def tau_rows(self, points: np.ndarray, rows: np.ndarray, other: np.ndarray, env: np.ndarray) -> np.ndarray:
        """tau(points, other[rows]) in environments env[rows]."""


class StepConfig(Strict):
    """A step rule's settings: ``rule`` names the registered rule, its subclass adds the rule's keys."""

    rule: str

    @property
    def tests_segments(self) -> bool:
        """Whether the rule needs the scene's segment test."""
        return False

    @property
    def needs_speed(self) -> bool:
        """Whether the rule needs the scene's speed (``speed(points, env)`` on numpy arrays)."""
        return False

    def check(self, beta: float) -> None:
        """A ValueError naming the key when the settings do not fit the planner's ``beta``."""


@dataclass
class Planning:
    """What the rules of one ``plan`` call plan with: the field's passes, the configuration space's
    dimension, the planner's step length beta, the seed of the call's random draws, the scene's segment
    test and speed (None where not given)."""

    gradients: Passes
    dim: int
    beta: float
    seed: int
    segment_free: SegmentTest | None
    speed: SpeedArrays | None


class StepRule:
    """One step of both ends of each active query. ``plain``: the step is the gradient step of beta S and
    nothing decides between steps, so the loop may take many in one compiled descent."""

    Config: ClassVar[type[StepConfig]] = StepConfig
    plain: bool = False

    def __init__(self, cfg: Any, planning: Planning):
        self.cfg, self.planning = cfg, planning

    def step(self, qs: np.ndarray, qg: np.ndarray, env: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The starts' and the goals' ends (N, d) after one step of queries with ends ``qs``, ``qg`` (N, d)
        in environments ``env`` (N,)."""
        raise NotImplementedError

    def instead(self, here: np.ndarray, other: np.ndarray, env: np.ndarray, long: np.ndarray,
                length: float) -> np.ndarray:
        """The rule's step of ends ``here`` (N, d) towards ``other`` (N, d), taken where the gradient step
        of ``length`` S to ``long`` (N, d) was blocked (``free_segment``'s fallback)."""
        raise NotImplementedError(f"step rule {self.cfg.rule!r} cannot follow a blocked long step")


_RULES = Registry("step rule", None)
register = _RULES.register


def step_rule(name: str, where: str) -> type[StepRule]:
    """The registered step rule ``name``; a one-line error at ``where`` listing the known ones."""
    return _RULES.get(name, where)


def step_config(value: Any) -> Any:
    """A ``step`` section (a mapping with ``rule``, default ``gradient``) validated by its rule's settings;
    a settings object as it is."""
    if isinstance(value, BaseModel) or not isinstance(value, dict):
        return value
    name = value.get("rule", "gradient")
    try:
        cls = step_rule(name, "rule") if isinstance(name, str) else None
    except PnmpError as exc:
        raise ValueError(str(exc)) from None
    if cls is None:
        raise ValueError(f"rule: expected the name of a registered step rule, got {name!r}")
    return cls.Config.model_validate({**value, "rule": name})


def make_step(cfg: StepConfig, planning: Planning) -> StepRule:
    """The step rule its settings name, for one ``plan`` call."""
    return step_rule(cfg.rule, "planner.step.rule")(cfg, planning)
