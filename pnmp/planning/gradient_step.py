"""The gradient step of NTFields / P-NTFields: q <- q - beta S(q)^2 grad_q T(q_s, q_g), S = 1/|grad T|, for
both ends of each query from one pass of the field; its length beta S is long in open space, short near
obstacles."""

from __future__ import annotations

from typing import Literal

import numpy as np

from pnmp.planner_steps import StepConfig, StepRule, register


@register("gradient")
class GradientStep(StepRule):
    class Config(StepConfig):
        """No settings besides the planner's beta."""

        rule: Literal["gradient"] = "gradient"

    plain = True

    def step(self, qs: np.ndarray, qg: np.ndarray, env: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return self.planning.gradients.step(qs, qg, env, self.planning.beta)

    def instead(self, here: np.ndarray, other: np.ndarray, env: np.ndarray, long: np.ndarray,
                length: float) -> np.ndarray:
        """The gradient step of beta S along the blocked one's line: q + (beta / length) (q_long - q)."""
        return here + (self.planning.beta / length) * (long - here)
