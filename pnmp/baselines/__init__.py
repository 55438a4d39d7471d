"""Classical baselines, each one module that registers itself with ``@register("type")``.

A baseline config (``conf/baselines/<name>.yaml``) names a ``type`` and its ``params``; the type's own
pydantic ``Params`` model validates them. Every baseline returns one path (or None) and one time per
query, and the shared success check in ``pnmp.planning.metrics`` judges them like the neural planner's.
"""

from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass, field
from typing import Any, ClassVar, Protocol

import numpy as np
from pydantic import BaseModel, ValidationError

from pnmp.config import validation_error
from pnmp.scenes import Scene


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


_REGISTRY: dict[str, type] = {}


def register(name: str):
    def deco(cls: type) -> type:
        _REGISTRY[name] = cls
        return cls

    return deco


def _load_all() -> None:
    for mod in pkgutil.iter_modules(__path__):
        importlib.import_module(f"{__name__}.{mod.name}")


def make_baseline(kind: str, params: dict[str, Any], source: str) -> tuple[Baseline, BaseModel]:
    """The registered baseline ``kind`` and its validated params; errors name ``source``."""
    from pnmp.errors import PnmpError

    _load_all()
    if kind not in _REGISTRY:
        raise PnmpError(f"{source}: type: unknown baseline {kind!r} (known: {', '.join(sorted(_REGISTRY))})")
    cls = _REGISTRY[kind]
    try:
        return cls(), cls.Params.model_validate(params)
    except ValidationError as exc:
        raise validation_error(f"{source}: params", exc) from None
