"""Reading a MoveIt SRDF: its planning groups, its allowed self-collisions and its world frame.

Used here: ``<group>`` (its ``<joint>``, ``<chain base_link tip_link>``, ``<link>`` and nested ``<group>``
elements, as MoveIt expands them: a chain is the joints from the base link down to the tip link, a link
brings the joint above it), ``<disable_collisions link1 link2>`` (pairs never checked) and
``<virtual_joint parent_frame>`` (a name the planning scene may use for the robot's root frame). Ignored:
group states, end effectors, passive joints.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from pnmp.errors import PnmpError, one_line
from pnmp.files import read_text
from pnmp.robots.urdf import Joint
from pnmp.robots.xml_numbers import SRDF_NUMBERS, check_numbers


@dataclass(frozen=True)
class Srdf:
    path: Path
    groups: dict[str, ET.Element]
    disabled: list[tuple[str, str]]      # link pairs allowed to touch
    world_frames: frozenset[str]         # parent frames of the virtual joints


def read_srdf(path: Path) -> Srdf:
    """The SRDF file's groups, disabled collision pairs and virtual joints' parent frames."""
    try:
        root = ET.fromstring(read_text(path, "SRDF file"))
    except ET.ParseError as exc:
        raise PnmpError(f"{path}: not valid XML: {one_line(exc)}") from None
    check_numbers(root, SRDF_NUMBERS, str(path))
    groups = {g.get("name"): g for g in root.findall("group")}
    disabled = []
    for i, pair in enumerate(root.findall("disable_collisions")):
        links = pair.get("link1"), pair.get("link2")
        if not all(links):
            raise PnmpError(f"{path}: disable_collisions {i}: expected link1 and link2, got {dict(pair.attrib)}")
        disabled.append(links)
    worlds = frozenset(v.get("parent_frame") for v in root.findall("virtual_joint") if v.get("parent_frame"))
    return Srdf(path, groups, disabled, worlds)


def _chain(base: str, tip: str, joints: dict[str, Joint], where: str) -> list[str]:
    """The joints from link ``base`` down to link ``tip``, base first."""
    above = {j.child: j for j in joints.values()}
    out, link = [], tip
    while link != base:
        if link not in above:
            raise PnmpError(f"{where}: <chain base_link={base!r} tip_link={tip!r}>: {tip!r} is not below {base!r}")
        out.append(above[link].name)
        link = above[link].parent
    return out[::-1]


def group_joints(srdf: Srdf, name: str, joints: dict[str, Joint], links: list[str], seen: tuple[str, ...] = ()) -> list[str]:
    """The joints of group ``name`` in the order the group lists them (duplicates dropped), every element
    checked against the URDF's ``joints`` and ``links``."""
    where = f"{srdf.path}: group {name!r}"
    if name not in srdf.groups:
        raise PnmpError(f"{srdf.path}: robot.group: no group {name!r} (groups: {', '.join(srdf.groups) or 'none'})")
    if name in seen:
        raise PnmpError(f"{where}: contains itself")
    above = {j.child: j.name for j in joints.values()}
    out: list[str] = []
    for element in srdf.groups[name]:
        if element.tag == "joint":
            if element.get("name") not in joints:
                raise PnmpError(f"{where}: <joint name={element.get('name')!r}>: the URDF has no such joint")
            found = [element.get("name")]
        elif element.tag == "chain":
            base, tip = element.get("base_link"), element.get("tip_link")
            for link in (base, tip):
                if link not in links:
                    raise PnmpError(f"{where}: <chain>: the URDF has no link {link!r}")
            found = _chain(base, tip, joints, where)
        elif element.tag == "link":
            if element.get("name") not in links:
                raise PnmpError(f"{where}: <link name={element.get('name')!r}>: the URDF has no such link")
            found = [above[element.get("name")]] if element.get("name") in above else []
        elif element.tag == "group":
            found = group_joints(srdf, element.get("name"), joints, links, (*seen, name))
        else:
            raise PnmpError(f"{where}: unsupported element <{element.tag}>")
        out += [j for j in found if j not in out]
    return out
