"""What every config model shares: strict pydantic models, seeds, free-form sections with finite numbers,
names that become file names, and the one-line error that names the file and the key.

Each part's models live beside it (``pnmp.scenes.scene_config``, ``pnmp.robots.robot_config``, ...);
``pnmp.config`` assembles a run's.
"""

from __future__ import annotations

import math
import re
from typing import Annotated, Any

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, ValidationError

from pnmp.errors import PnmpError, short_repr

NAME_PATTERN = r"^[A-Za-z0-9_][A-Za-z0-9_.-]{0,99}$"   # names that become file names: no leading dot or dash


def check_name(name: str, option: str) -> str:
    """``name`` when it matches :data:`NAME_PATTERN`, else a one-line error naming ``option``."""
    if not re.fullmatch(NAME_PATTERN, name):
        raise PnmpError(f"{option}: {short_repr(name)} is not a name (letters, digits, '_', '.', '-', at most 100, "
                        f"not starting with '.' or '-')")
    return name


def flatten(tree: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """A nested config as dotted keys: ``{"encoding": {"grid": 32}}`` -> ``{"encoding.grid": 32}``."""
    out: dict[str, Any] = {}
    for key, value in tree.items():
        if isinstance(value, dict):
            out.update(flatten(value, f"{prefix}{key}."))
        else:
            out[f"{prefix}{key}"] = value
    return out


def _nonfinite_key(value: Any, key: str = "") -> str | None:
    """The key path of the first NaN or infinity in nested dicts and lists, else None."""
    if isinstance(value, float) and not math.isfinite(value):
        return key or "(value)"
    items = value.items() if isinstance(value, dict) else enumerate(value) if isinstance(value, list) else ()
    return next((k for sub, v in items if (k := _nonfinite_key(v, f"{key}.{sub}" if key else str(sub)))), None)


def _finite(value: dict[str, Any]) -> dict[str, Any]:
    key = _nonfinite_key(value)
    if key is not None:
        raise ValueError(f"{key}: expected a finite number")
    return value


FreeForm = Annotated[dict[str, Any], AfterValidator(_finite)]   # keys passed on unvalidated, numbers finite
Seed = Annotated[int, Field(ge=0, lt=2**31)]   # what numpy, torch, Lightning and OMPL all accept


class Strict(BaseModel):
    """Every config model: unknown keys refused, integers only as integers (no ``true``, no ``2.0``),
    every number finite."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)


def _describe(err: dict[str, Any]) -> tuple[str, str]:
    """The key and the message of one pydantic error, with the value it got (not for a missing key, nor
    for a check of the whole model, whose value is the whole file)."""
    key = ".".join(str(p) for p in err["loc"]) or "(top level)"
    msg = err["msg"]
    if err["type"] == "extra_forbidden":
        msg = "unknown key"
    return key, f"{msg} (got {short_repr(err['input'])})" if err["type"] != "missing" and err["loc"] else msg


def validation_error(source: str, exc: ValidationError, prefix: str = "") -> PnmpError:
    """The first pydantic error as one line: ``source: prefix + key: message (got value)``."""
    key, msg = _describe(exc.errors()[0])
    return PnmpError(f"{source}: {prefix}{key}: {msg}")
