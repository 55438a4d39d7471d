"""Seeded scene generators. Each module here registers itself with ``@register("name")``.

A generator maps (params, dim, rng) to one environment (see ``pnmp.scenes.environment``), and may also take
``index``, the environment's number in the family; a new
generator is one new module in this package plus a scene config that names it.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from typing import Any

import numpy as np
from pydantic import ConfigDict, ValidationError, validate_call

from pnmp.errors import PnmpError
from pnmp.registry import Registry
from pnmp.scenes.environment import BoxEnvironment, Environment
from pnmp.scenes.scene_config import MAX_BOXES, GeneratorSpec
from pnmp.schema import validation_error

Generator = Callable[..., Environment]
_GENERATORS = Registry("generator", __name__)
register = _GENERATORS.register


def _tuples(value: Any) -> Any:
    """YAML lists as tuples: a generator's sequence parameters are tuples (immutable defaults)."""
    return tuple(_tuples(v) for v in value) if isinstance(value, list) else value


def _checked(env: Environment, where: str) -> Environment:
    """A generated box environment with at most MAX_BOXES boxes, every one finite."""
    if isinstance(env, BoxEnvironment):
        if len(env.centers) > MAX_BOXES:
            raise PnmpError(f"{where}: {len(env.centers)} boxes, at most {MAX_BOXES} (the distance costs "
                            f"points x boxes): change the generator's params")
        if not (np.isfinite(env.centers).all() and np.isfinite(env.halves).all()):
            raise PnmpError(f"{where}: boxes with a non-finite centre or size: change the generator's params")
    return env


def generate(spec: GeneratorSpec, dim: int, where: str) -> list[Environment]:
    """Environments ``0..n_envs-1`` of a generator; environment i uses the seed sequence (seed, i). Its
    params are validated against the generator's signature (types, bounds) before it runs."""
    fn = _GENERATORS.get(spec.type, f"{where}.type")
    signature = set(inspect.signature(fn).parameters)
    accepted = signature - {"dim", "rng", "index"}
    unknown = sorted(set(spec.params) - accepted)
    if unknown:
        raise PnmpError(f"{where}.params.{unknown[0]}: unknown parameter (known: {', '.join(sorted(accepted))})")
    checked = validate_call(fn, config=ConfigDict(strict=True, allow_inf_nan=False, arbitrary_types_allowed=True))
    params = {k: _tuples(v) for k, v in spec.params.items()}
    envs = []
    for i in range(spec.n_envs):
        extra = {"index": i} if "index" in signature else {}
        try:
            env = checked(dim=dim, rng=np.random.default_rng([spec.seed, i]), **extra, **params)
        except ValidationError as exc:
            raise validation_error(f"{where}.params", exc) from None
        envs.append(_checked(env, f"{where}: environment {i}"))
    return envs
