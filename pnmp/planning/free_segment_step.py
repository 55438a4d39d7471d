"""Long steps along free segments: each end first tries the gradient step of ``length`` S (> beta S); where
the scene's segment test does not pass that step's segment, the end takes the ``fallback`` rule's step
instead (the gradient step of beta S along the same line by default): long steps in open space at the
cost of one segment test per end and iteration. Without a segment test every step is the fallback's."""

from __future__ import annotations

from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BeforeValidator, Field, SerializeAsAny

from pnmp.planner_steps import Planning, StepConfig, StepRule, make_step, register, step_config
from pnmp.planning.gradient_step import GradientStep


@register("free_segment")
class FreeSegmentStep(StepRule):
    class Config(StepConfig):
        """``length``: the long step's beta (a gradient step of length S where its segment is free);
        ``fallback``: the step rule taken where it is not."""

        rule: Literal["free_segment"] = "free_segment"
        length: float = Field(gt=0)
        fallback: Annotated[SerializeAsAny[StepConfig], BeforeValidator(step_config)] = GradientStep.Config()

        @property
        def tests_segments(self) -> bool:
            return True

        @property
        def needs_speed(self) -> bool:
            return self.fallback.needs_speed

        def check(self, beta: float) -> None:
            if self.length <= beta:
                raise ValueError(f"step.length: the step along free segments must be longer than beta ({beta}), "
                                 f"got {self.length}")
            self.fallback.check(beta)

    def __init__(self, cfg: Any, planning: Planning):
        super().__init__(cfg, planning)
        self.fallback = make_step(cfg.fallback, planning)
        self.plain = planning.segment_free is None and self.fallback.plain

    def step(self, qs: np.ndarray, qg: np.ndarray, env: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        test = self.planning.segment_free
        if test is None:
            return self.fallback.step(qs, qg, env)
        n = len(qs)   # both ends in one call: the starts' rows, then the goals'
        here, ends_env = np.concatenate([qs, qg]), np.concatenate([env, env])
        moved = np.concatenate(self.planning.gradients.step(qs, qg, env, self.cfg.length))
        blocked = ~test(here, moved, ends_env)
        if blocked.any():
            moved[blocked] = self.fallback.instead(here[blocked], np.concatenate([qg, qs])[blocked],
                                                   ends_env[blocked], moved[blocked], self.cfg.length)
        return moved[:n], moved[n:]
