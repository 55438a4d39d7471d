"""Classical baselines, each one module that registers itself with ``@register("type")``.

A baseline config (``conf/baselines/<name>.yaml``) names a ``type`` and its ``params``; the type's own
pydantic ``Params`` model validates them. Every baseline returns one path (or None) and one time per
query, and the shared success check in ``pnmp.planning.metrics`` judges them like the neural planner's.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar, Protocol

import numpy as np
from pydantic import BaseModel, ValidationError

from pnmp.registry import Registry
from pnmp.scenes import Scene
from pnmp.schema import validation_error


@dataclass
class BaselineResult:
    paths: list[np.ndarray | None]
    times: np.ndarray                       # seconds per query, everything the query needed included
    extra: dict[str, float] = field(default_factory=dict)   # e.g. roadmap construction time


class Baseline(Protocol):
    Params: ClassVar[type[BaseModel]]

    def supports(self, scene: Scene) -> str | None:
        """None when the baseline can plan in ``scene``, else the reason it cannot."""

    def solve(self, scene: Scene, queries: dict[str, np.ndarray], params: Any, progress: bool) -> BaselineResult:
        """Plan every query of ``queries`` (starts, goals, env)."""


_BASELINES = Registry("baseline", __name__)
register = _BASELINES.register


def make_baseline(kind: str, params: dict[str, Any], source: str) -> tuple[Baseline, BaseModel]:
    """The registered baseline ``kind`` and its validated params; errors name ``source``."""
    cls = _BASELINES.get(kind, f"{source}: type")
    try:
        return cls(), cls.Params.model_validate(params)
    except ValidationError as exc:
        raise validation_error(f"{source}: params", exc) from None
