"""A baseline's file (``conf/baselines/<name>.yaml``): its registered type and parameters."""

from __future__ import annotations

from typing import Any

from pydantic import Field

from pnmp.schema import NAME_PATTERN, Strict


class BaselineConfig(Strict):
    """``conf/baselines/<name>.yaml``: a registered baseline type and its parameters."""

    name: str = Field(pattern=NAME_PATTERN)
    type: str
    label: str = ""
    params: dict[str, Any] = {}
