"""A new step rule of the planner is one module plus its settings: a toy rule registered here, named by a
planner config, plans queries through the unchanged loop, and its settings are checked like every other
key."""

from __future__ import annotations

from typing import Literal

import numpy as np
import pytest
from pydantic import Field, ValidationError

from pnmp.planning.planner import plan
from pnmp.planning.planner_config import PlannerSpec
from pnmp.planner_steps import StepConfig, StepRule, register

from unit_tau import UnitTau


@register("halfway")
class HalfwayStep(StepRule):
    """Each end moves ``fraction`` of the way to the other: the gap shrinks by 1 - 2 fraction an iteration."""

    class Config(StepConfig):
        rule: Literal["halfway"] = "halfway"
        fraction: float = Field(0.25, gt=0, lt=0.5)

    def step(self, qs: np.ndarray, qg: np.ndarray, env: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        gap = qg - qs
        return qs + self.cfg.fraction * gap, qg - self.cfg.fraction * gap


def test_a_registered_step_rule_is_named_by_the_config_and_plans():
    spec = PlannerSpec.model_validate({"beta": 0.03, "d_g": 0.05, "max_iters": 50,
                                       "step": {"rule": "halfway", "fraction": 0.25},
                                       "join": {"straight_first": False, "line_of_sight_every": 0}})
    assert isinstance(spec.step, HalfwayStep.Config) and spec.model_dump()["step"] == {"rule": "halfway",
                                                                                       "fraction": 0.25}
    starts, goals = np.array([[-0.4, 0.0], [0.0, -0.2]]), np.array([[0.4, 0.0], [0.0, 0.2]])
    result = plan(UnitTau(), starts, goals, np.zeros(2, int), spec)
    # gaps 0.8 / 2^k and 0.4 / 2^k below d_g = 0.05: at the 5th and the 4th iteration
    assert result.reached.all() and result.iterations.tolist() == [5, 4]
    np.testing.assert_allclose(result.paths[0][:3], [[-0.4, 0.0], [-0.2, 0.0], [-0.1, 0.0]], atol=1e-6)
    assert spec.changed({"step": {"fraction": 0.125}}).step.fraction == 0.125   # merged key by key
    assert spec.changed({"step": {"rule": "gradient"}}).step.rule == "gradient"  # another rule: replaced


def test_a_step_rules_settings_are_checked_by_its_model():
    with pytest.raises(ValidationError, match=r"step\.fraction"):
        PlannerSpec.model_validate({"step": {"rule": "halfway", "fraction": 0.7}})
    with pytest.raises(ValidationError, match=r"unknown step rule 'nowhere' \(known: .*halfway"):
        PlannerSpec.model_validate({"step": {"rule": "nowhere"}})


def test_the_planner_tells_its_progress_after_each_iteration():
    """How many queries have ended and the iteration, after each iteration (the halfway rule ends the
    queries at iterations 4 and 5, as above)."""
    class Recorder:
        def __init__(self):
            self.seen = []

        def update(self, completed=None, description=None):
            self.seen.append((completed, description))

    spec = PlannerSpec.model_validate({"beta": 0.03, "d_g": 0.05, "max_iters": 50,
                                       "step": {"rule": "halfway", "fraction": 0.25},
                                       "join": {"straight_first": False, "line_of_sight_every": 0}})
    recorder = Recorder()
    plan(UnitTau(), np.array([[-0.4, 0.0], [0.0, -0.2]]), np.array([[0.4, 0.0], [0.0, 0.2]]), np.zeros(2, int),
         spec, progress=recorder)
    assert recorder.seen == [(ended, f"planning (iteration {it} of at most 50)")
                             for it, ended in enumerate([0, 0, 0, 1, 2], 1)]
