"""Seeded scene generators. Each module here registers itself with ``@register("name")``.

A generator maps (params, dim, rng) to one environment (see ``pnmp.scenes.environment``), and may also take
``index``, the environment's number in the family; a new
generator is one new module in this package plus a scene config that names it.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
from collections.abc import Callable

import numpy as np

from pnmp.config import GeneratorSpec
from pnmp.errors import PnmpError

from pnmp.scenes.environment import Environment

Generator = Callable[..., Environment]
_REGISTRY: dict[str, Generator] = {}


def register(name: str) -> Callable[[Generator], Generator]:
    def deco(fn: Generator) -> Generator:
        _REGISTRY[name] = fn
        return fn

    return deco


def _load_all() -> None:
    for mod in pkgutil.iter_modules(__path__):
        importlib.import_module(f"{__name__}.{mod.name}")


def generate(spec: GeneratorSpec, dim: int, where: str) -> list[Environment]:
    """Environments ``0..n_envs-1`` of a generator; environment i uses the seed sequence (seed, i)."""
    _load_all()
    if spec.type not in _REGISTRY:
        raise PnmpError(f"{where}.type: unknown generator {spec.type!r} (known: {', '.join(sorted(_REGISTRY))})")
    fn = _REGISTRY[spec.type]
    signature = set(inspect.signature(fn).parameters)
    accepted = signature - {"dim", "rng", "index"}
    unknown = sorted(set(spec.params) - accepted)
    if unknown:
        raise PnmpError(f"{where}.params.{unknown[0]}: unknown parameter (known: {', '.join(sorted(accepted))})")
    envs = []
    for i in range(spec.n_envs):
        extra = {"index": i} if "index" in signature else {}
        envs.append(fn(dim=dim, rng=np.random.default_rng([spec.seed, i]), **extra, **spec.params))
    return envs
