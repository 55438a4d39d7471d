"""The planned joints' velocity and acceleration limits: a MoveIt config's ``joint_limits.yaml`` where the
scene names one (``joint_limits: {name: {has_velocity_limits, max_velocity, has_acceleration_limits,
max_acceleration}}``, as MoveIt Setup Assistant writes it), else the URDF's ``<limit velocity>``, else the
scene's ``robot.max_joint_speed`` and ``robot.max_joint_acceleration``."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from pnmp.errors import PnmpError, short_repr
from pnmp.files import read_yaml
from pnmp.robots.urdf import Joint


def _limit(entry: dict[str, Any], kind: str, where: str) -> float | None:
    """``max_<kind>`` where ``has_<kind>_limits`` is true, checked to be a finite number > 0."""
    if not entry.get(f"has_{kind}_limits", False):
        return None
    value = entry.get(f"max_{kind}")
    if type(value) not in (int, float) or not (math.isfinite(value) and value > 0):
        raise PnmpError(f"{where}.max_{kind}: expected a finite number > 0, got {short_repr(value)}")
    return float(value)


def read_joint_limits(path: Path, joints: dict[str, Joint]) -> dict[str, tuple[float | None, float | None]]:
    """{joint: (max velocity, max acceleration)} of a ``joint_limits.yaml`` (None where it sets none);
    a one-line error for a joint the URDF lacks or a limit that is not a number > 0."""
    limits = read_yaml(path).get("joint_limits")
    if not isinstance(limits, dict):
        raise PnmpError(f"{path}: joint_limits: expected a mapping of joint names to their limits, got {short_repr(limits)}")
    out = {}
    for name, entry in limits.items():
        where = f"{path}: joint_limits.{name}"
        if name not in joints:
            raise PnmpError(f"{where}: the URDF has no such joint")
        if not isinstance(entry, dict):
            raise PnmpError(f"{where}: expected a mapping, got {short_repr(entry)}")
        out[name] = (_limit(entry, "velocity", where), _limit(entry, "acceleration", where))
    return out


def planned_limits(planned: list[str], joints: dict[str, Joint], file_limits: dict[str, tuple[float | None, float | None]],
                   default_velocity: float, default_acceleration: float) -> tuple[np.ndarray, np.ndarray]:
    """(velocity (dof,), acceleration (dof,)) of the planned joints, by the module's order of sources."""
    velocity, acceleration = [], []
    for name in planned:
        from_file = file_limits.get(name, (None, None))
        velocity.append(from_file[0] or joints[name].velocity or default_velocity)
        acceleration.append(from_file[1] or default_acceleration)
    return np.array(velocity), np.array(acceleration)
