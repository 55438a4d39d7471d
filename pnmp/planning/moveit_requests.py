"""Queries from MoveIt motion-plan requests (``moveit_msgs/MotionPlanRequest`` as YAML, as MoveIt writes them).

The start is ``start_state.joint_state`` (``name`` and ``position`` lists), the goal the first entry of
``goal_constraints`` with its ``joint_constraints`` (``joint_name``, ``position``, optional
``tolerance_above``/``tolerance_below``, which a path that ends at the position meets); both by joint name,
in radians (metres for a prismatic joint). A request names the whole robot's joints: a planned joint takes
its value (one that may turn a whole time brought into [-pi, pi) first, ``SerialArm.wrapped``); a joint
that mimics another, or one outside the planned chain (a gripper's beyond ``robot.end_link``), moves no
collision body of the scene's robot by its own value and is ignored; any other joint of the chain must be
at the scene's fixed value (``robot.fixed_joints``), else the request is one clear error. A planned joint
missing from either is an error, and so is a name the URDF lacks. A ``group_name`` must be a group of the
robot's SRDF whose joints are the scene's planned joints. ``max_velocity_scaling_factor`` and
``max_acceleration_scaling_factor`` (in (0, 1]; 0 or absent: 1, as MoveIt reads them) scale the joint
limits its trajectory is timed within.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from pnmp.errors import PnmpError, short_repr
from pnmp.files import read_yaml
from pnmp.robots.arm import SerialArm


FIXED_TOLERANCE = 1e-6   # radians (metres): how far a request's value of a fixed joint may be from the scene's


def _by_name(names: Any, values: Any, arm: SerialArm, where: str) -> dict[str, float]:
    """{joint: value} of parallel lists of the robot's joints (module docstring): the planned ones' values,
    each other joint of the chain checked against the scene's fixed pose."""
    if not (isinstance(names, list) and isinstance(values, list) and len(names) == len(values)):
        raise PnmpError(f"{where}: expected lists of joint names and values of one length, got "
                        f"{short_repr(names)} and {short_repr(values)}")
    moving = arm.chain.get_joint_parameter_names()
    out = {}
    for k, (name, value) in enumerate(zip(names, values)):
        if not isinstance(name, str) or name not in arm.urdf_joints:
            raise PnmpError(f"{where}.{k}: unknown joint {short_repr(name)} (the URDF's moving joints: "
                            f"{', '.join(moving)})")
        if type(value) not in (int, float) or not np.isfinite(value):
            raise PnmpError(f"{where}.{k}: joint {name!r}: expected a finite number, got {short_repr(value)}")
        if name in arm.joint_names:
            out[name] = float(value)
        elif name in moving and arm.urdf_joints[name].mimic is None:
            fixed = float(arm.offset[moving.index(name)])
            gap = value - fixed
            if arm.urdf_joints[name].type == "continuous":
                gap = (gap + np.pi) % (2 * np.pi) - np.pi
            if abs(gap) > FIXED_TOLERANCE:
                raise PnmpError(f"{where}.{k}: joint {name!r} at {value:g}, where the scene holds it at {fixed:g} "
                                f"(robot.fixed_joints; or plan it, robot.joints)")
    return out


def _tolerances(constraints: list[dict], where: str) -> None:
    """A joint constraint's tolerances, when given, are finite numbers >= 0."""
    for k, c in enumerate(constraints):
        for key in ("tolerance_above", "tolerance_below"):
            value = c.get(key, 0.0)
            if type(value) not in (int, float) or not (np.isfinite(value) and value >= 0):
                raise PnmpError(f"{where}.{k}.{key}: expected a finite number >= 0, got {short_repr(value)}")


def _planned(values: dict[str, float], arm: SerialArm, where: str) -> np.ndarray:
    """The planned joints' values (dof,) in radians."""
    missing = [n for n in arm.joint_names if n not in values]
    if missing:
        raise PnmpError(f"{where}: no value for the planned joint {missing[0]!r}")
    return arm.wrapped(np.array([values[n] for n in arm.joint_names]))


def _mapping(value: Any, where: str) -> dict:
    if not isinstance(value, dict):
        raise PnmpError(f"{where}: expected a mapping, got {short_repr(value)}")
    return value


def _check_group(request: dict, arm: SerialArm, path: Path) -> None:
    """A ``group_name`` must be a group of the robot's SRDF that plans the scene's planned joints."""
    group = request.get("group_name")
    if group in (None, ""):
        return
    where = f"{path}: group_name {short_repr(group)}"
    if not isinstance(group, str):
        raise PnmpError(f"{where}: expected the name of a planning group")
    planned = arm.group_planned_joints(group, where)
    if set(planned) != set(arm.joint_names):
        raise PnmpError(f"{where}: plans the joints {', '.join(planned) or 'none'}, the scene's robot plans "
                        f"{', '.join(arm.joint_names)} (robot.group or robot.joints)")


def read_request(path: Path, arm: SerialArm) -> tuple[np.ndarray, np.ndarray]:
    """(start, goal) joint values (dof,) of a motion-plan request file (module docstring)."""
    return request_ends(read_yaml(path), arm, path)


def request_ends(request: dict, arm: SerialArm, path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(start, goal) joint values (dof,) of the request read from ``path``."""
    _check_group(request, arm, path)
    state = _mapping(_mapping(request.get("start_state"), f"{path}: start_state").get("joint_state"),
                     f"{path}: start_state.joint_state")
    start = _planned(_by_name(state.get("name"), state.get("position"), arm, f"{path}: start_state.joint_state.name"),
                     arm, f"{path}: start_state.joint_state")
    goals = request.get("goal_constraints")
    if not isinstance(goals, list) or not goals:
        raise PnmpError(f"{path}: goal_constraints: expected a non-empty list, got {short_repr(goals)}")
    constraints = _mapping(goals[0], f"{path}: goal_constraints.0").get("joint_constraints")
    if not isinstance(constraints, list) or not all(isinstance(c, dict) for c in constraints):
        raise PnmpError(f"{path}: goal_constraints.0.joint_constraints: expected a list of joint constraints "
                        f"(other constraints are not supported), got {short_repr(constraints)}")
    where = f"{path}: goal_constraints.0.joint_constraints"
    _tolerances(constraints, where)
    goal = _planned(_by_name([c.get("joint_name") for c in constraints], [c.get("position") for c in constraints],
                             arm, where), arm, where)
    return start, goal


def request_scaling(request: dict, path: Path) -> tuple[float, float]:
    """The (velocity, acceleration) scaling factors of the joint limits of the request read from ``path``
    (module docstring)."""
    factors = []
    for key in ("max_velocity_scaling_factor", "max_acceleration_scaling_factor"):
        value = request.get(key, 0.0)
        if type(value) not in (int, float) or not 0 <= value <= 1:
            raise PnmpError(f"{path}: {key}: expected a number in (0, 1] (0: 1), got {short_repr(value)}")
        factors.append(float(value) or 1.0)
    return factors[0], factors[1]
