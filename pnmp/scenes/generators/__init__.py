"""Seeded scene generators. Each module here registers itself with ``@register("name")``.

A generator maps (params, dim, rng) to one environment (see ``pnmp.scenes.environment``), and may also take
``index``, the environment's number in the family; a new
generator is one new module in this package plus a scene config that names it.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable

import numpy as np

from pnmp.config import GeneratorSpec
from pnmp.errors import PnmpError
from pnmp.registry import Registry

from pnmp.scenes.environment import Environment

Generator = Callable[..., Environment]
_GENERATORS = Registry("generator", __name__)
register = _GENERATORS.register


def generate(spec: GeneratorSpec, dim: int, where: str) -> list[Environment]:
    """Environments ``0..n_envs-1`` of a generator; environment i uses the seed sequence (seed, i)."""
    fn = _GENERATORS.get(spec.type, f"{where}.type")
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
