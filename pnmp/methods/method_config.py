"""A learned method's section (``conf/methods/<name>.yaml``), which each registered type extends."""

from __future__ import annotations

from typing import Any

from pydantic import Field

from pnmp.schema import NAME_PATTERN, Strict


class MethodConfig(Strict):
    """A learned method's section: its name, its registered ``type`` (``pnmp.methods``), the label its rows
    show, and the planner changes it evaluates with (``PlannerSpec`` keys over the scene's planner). Each
    type adds its own fields in a subclass."""

    name: str = Field(pattern=NAME_PATTERN)
    type: str
    label: str = ""
    planner: dict[str, Any] = {}
