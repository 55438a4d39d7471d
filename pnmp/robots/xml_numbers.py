"""The numbers of a URDF or SRDF, checked where they are read: every numeric attribute of the elements
below, as its element expects, so that nothing non-finite or degenerate reaches pytorch-kinematics, fcl or
trimesh. A bad one is a one-line error naming the file, the link or joint it belongs to, the element, the
attribute and its text.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterator

from pnmp.bounds import MAX_COORDINATE
from pnmp.errors import PnmpError, short_repr

Rule = tuple[tuple[int, ...], str, Callable[[tuple[float, ...]], bool]]


def _within(values: tuple[float, ...]) -> bool:
    return all(abs(v) <= MAX_COORDINATE for v in values)


def _positive(values: tuple[float, ...]) -> bool:
    return all(0 < v <= MAX_COORDINATE for v in values)


def _not_negative(values: tuple[float, ...]) -> bool:
    return all(v >= 0 for v in values)


def _direction(values: tuple[float, ...]) -> bool:
    return math.hypot(*values) > 1e-9


def _any(values: tuple[float, ...]) -> bool:
    return True


COORDINATES: Rule = ((3,), f"3 finite numbers of at most {MAX_COORDINATE:g} m", _within)
ANGLES: Rule = ((3,), "3 finite numbers", _any)
NUMBER: Rule = ((1,), "a finite number", _any)
AT_LEAST_ZERO: Rule = ((1,), "a finite number >= 0", _not_negative)
LENGTH: Rule = ((1,), f"a number > 0 and at most {MAX_COORDINATE:g} m", _positive)

# element tag -> attribute -> (allowed counts, what is expected, test of the values)
URDF_NUMBERS: dict[str, dict[str, Rule]] = {
    "origin": {"xyz": COORDINATES, "rpy": ANGLES},
    "axis": {"xyz": ((3,), "3 finite numbers, not all 0", _direction)},
    "limit": {"lower": NUMBER, "upper": NUMBER, "effort": AT_LEAST_ZERO, "velocity": AT_LEAST_ZERO},
    "mimic": {"multiplier": NUMBER, "offset": NUMBER},
    "mesh": {"scale": ((1, 3), "1 or 3 numbers > 0", _positive)},
    "box": {"size": ((3,), f"3 numbers > 0 and at most {MAX_COORDINATE:g} m", _positive)},
    "cylinder": {"radius": LENGTH, "length": LENGTH},
    "sphere": {"radius": LENGTH},
    "mass": {"value": AT_LEAST_ZERO},
    "inertia": {k: NUMBER for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")},
    "dynamics": {"damping": AT_LEAST_ZERO, "friction": AT_LEAST_ZERO},
    "safety_controller": {k: NUMBER for k in ("soft_lower_limit", "soft_upper_limit", "k_position", "k_velocity")},
    "calibration": {"rising": NUMBER, "falling": NUMBER},
}
SRDF_NUMBERS: dict[str, dict[str, Rule]] = {
    "joint": {"value": ((1, 2, 3, 4, 5, 6, 7), "finite numbers", _any)},   # a group state's joint (multi-DOF: several)
    "sphere": {"center": COORDINATES, "radius": ((1,), "a finite number >= 0", _not_negative)},
}


def _owned(element: ET.Element, owner: str) -> Iterator[tuple[ET.Element, str]]:
    """Every element below ``element`` with the link, joint or group it lies in."""
    for child in element:
        name = child.get("name")
        inner = f"{child.tag} {name!r}" if child.tag in ("link", "joint", "group_state", "link_sphere_approximation") \
            and name is not None and owner == "" else owner
        yield child, inner
        yield from _owned(child, inner)


def parse_numbers(text: str | None, rule: Rule) -> tuple[float, ...] | None:
    """The attribute's numbers when they are finite and the rule holds, else None."""
    counts, _, holds = rule
    try:
        values = tuple(float(v) for v in (text or "").split())
    except ValueError:
        return None
    if len(values) not in counts or not all(math.isfinite(v) for v in values) or not holds(values):
        return None
    return values


def check_numbers(root: ET.Element, rules: dict[str, dict[str, Rule]], source: str) -> None:
    """A one-line error at the first numeric attribute of ``root``'s tree that breaks its rule."""
    for element, owner in _owned(root, ""):
        for attribute, rule in rules.get(element.tag, {}).items():
            text = element.get(attribute)
            if text is not None and parse_numbers(text, rule) is None:
                where = f"{owner}: " if owner else ""
                raise PnmpError(f"{source}: {where}<{element.tag} {attribute}>: expected {rule[1]}, "
                                f"got {short_repr(text)}")
