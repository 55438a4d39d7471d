"""An arm from a URDF (and its SRDF): batched forward kinematics (``pnmp.robots.kinematics``, from the tree
that pytorch-kinematics parses), the normalised C-space of its planned joints, and the collision shapes of
its links posed in the world.

Every moving joint's value is an affine function of the planned joints' theta: theta_all = A theta + b
(a planned joint its own value, a mimic joint m theta_j + c, any other a fixed value).

A normalised configuration x in [-0.5, 0.5]^dof maps to joint angles theta = lo + (x + 0.5) (hi - lo),
with [lo, hi] the URDF's limits intersected with [-pi, pi] (the paper's theta = 2 pi x where the URDF
allows the full turn).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
import pytorch_kinematics as pk
import torch

from pnmp.errors import PnmpError, one_line
from pnmp.files import read_text
from pnmp.robots.joint_limits import planned_limits, read_joint_limits
from pnmp.robots.kinematics import ChainKinematics
from pnmp.robots.robot_config import RobotSpec
from pnmp.robots.srdf import Srdf, group_joints, read_srdf
from pnmp.robots.urdf import (Joint, collision_shapes, ignored_summary, link_names, parse_urdf, parser_notes,
                              pose_matrix, resolve_urdf, strip_undeclared_attributes, urdf_joints)
from pnmp.solids import Solid

SUPPORTED_JOINTS = ("revolute", "continuous", "prismatic", "fixed")


@dataclass(frozen=True)
class SerialArm:
    chain: pk.Chain                          # the whole tree, or the chain to ``robot.end_link``
    joint_names: list[str]                   # the planned joints, (dof,)
    lower: np.ndarray                        # (dof,) radians
    upper: np.ndarray                        # (dof,) radians
    shapes: dict[str, list[Solid]]           # collision links (in kinematic order) -> shapes in the link frame
    adjacent: frozenset[frozenset[str]]      # link pairs joined by a joint or allowed to touch by the config
    base_pose: np.ndarray                    # (4, 4) pose of the URDF root in the world
    spread: np.ndarray                       # (moving joints, dof): every moving joint = spread theta + offset
    offset: np.ndarray                       # (moving joints,)
    full_turn: np.ndarray                    # (dof,) whether the URDF allows the (revolute) joint a whole turn
    world_frames: frozenset[str]             # names of the URDF root's frame (with the SRDF's virtual joints')
    urdf_joints: dict[str, Joint]            # every joint of the URDF by name
    urdf_links: tuple[str, ...]              # every link of the URDF
    srdf: Srdf | None                        # its planning groups, when the scene names an SRDF
    ignored: str | None = None               # what the URDF parser ignored, in one line (None: nothing)
    max_velocity: np.ndarray | None = None      # (dof,) per planned joint (pnmp.robots.joint_limits)
    max_acceleration: np.ndarray | None = None  # (dof,)

    @property
    def dof(self) -> int:
        return len(self.lower)

    @property
    def links(self) -> list[str]:
        return list(self.shapes)

    def group_planned_joints(self, group: str, where: str) -> list[str]:
        """The joints that the SRDF's ``group`` plans (moving, no mimic), in the group's order; a one-line
        error (``where``: the file and key that name it) when the robot has no SRDF or no such group."""
        if self.srdf is None or group not in self.srdf.groups:
            known = f"groups: {', '.join(self.srdf.groups) or 'none'}" if self.srdf else "no SRDF (robot.srdf)"
            raise PnmpError(f"{where}: the robot has no planning group {group!r} ({known})")
        return group_planned(self.srdf, group, self.urdf_joints, list(self.urdf_links))

    @property
    def joint_range(self) -> np.ndarray:
        return self.upper - self.lower

    @cached_property
    def self_pairs(self) -> list[tuple[str, str]]:
        """Pairs of collision links that must not touch: all but the adjacent ones."""
        names = self.links
        return [(a, b) for i, a in enumerate(names) for b in names[i + 1:] if frozenset((a, b)) not in self.adjacent]

    def joints(self, x: np.ndarray | torch.Tensor):
        """theta = lo + (x + 0.5) (hi - lo)."""
        lo, span = self.lower, self.joint_range
        if isinstance(x, torch.Tensor):
            lo, span = torch.as_tensor(lo, dtype=x.dtype), torch.as_tensor(span, dtype=x.dtype)
        return lo + (x + 0.5) * span

    def normalised(self, theta: np.ndarray) -> np.ndarray:
        """x = (theta - lo) / (hi - lo) - 0.5, the inverse of :meth:`joints`."""
        return (np.asarray(theta, float) - self.lower) / self.joint_range - 0.5

    def wrapped(self, theta: np.ndarray) -> np.ndarray:
        """Angles of the joints that may turn a whole time brought into [-pi, pi) (the same pose)."""
        theta = np.asarray(theta, float)
        return np.where(self.full_turn, (theta + math.pi) % (2 * math.pi) - math.pi, theta)

    @cached_property
    def kinematics(self) -> ChainKinematics:
        return ChainKinematics.from_chain(self.chain, self.base_pose, self.spread, self.offset)

    @torch.no_grad()
    def link_poses(self, x: np.ndarray | torch.Tensor, dtype: torch.dtype = torch.float64) -> dict[str, torch.Tensor]:
        """World poses (N, 4, 4) of every collision link at normalised configurations (N, dof)."""
        theta = self.joints(torch.as_tensor(np.asarray(x), dtype=dtype))
        return self.pose_matrices(*self.kinematics.poses(theta, self.links))

    def pose_matrices(self, rotations: list, translations: list) -> dict:
        """World poses (N, 4, 4) of every collision link from :meth:`ChainKinematics.poses`' transposed
        rotations (3, 3, N) and translations (3, N), in ``arm.links``' order; numpy arrays for numpy ones."""
        out = {}
        for link, r, t in zip(self.links, rotations, translations):
            numeric = isinstance(r, np.ndarray)
            pose = (np.zeros if numeric else torch.zeros)((r.shape[-1], 4, 4), dtype=r.dtype)
            pose[:, :3, :3] = r.transpose(2, 1, 0) if numeric else r.permute(2, 1, 0)
            pose[:, :3, 3] = t.T
            pose[:, 3, 3] = 1
            out[link] = pose
        return out


def _collision_adjacency(links: list[str], parents: dict[str, str]) -> frozenset[frozenset[str]]:
    """Each collision link is adjacent to the nearest collision link above it (through links without
    geometry), as a joint joins them."""
    pairs = set()
    for link in links:
        up = parents.get(link)
        while up is not None and up not in links:
            up = parents.get(up)
        if up is not None:
            pairs.add(frozenset((link, up)))
    return frozenset(pairs)


def group_planned(srdf: Srdf, group: str, joints: dict[str, Joint], links: list[str]) -> list[str]:
    """The joints of the SRDF's ``group`` that a planner moves: neither fixed nor mimicking another."""
    return [n for n in group_joints(srdf, group, joints, links) if joints[n].type != "fixed" and joints[n].mimic is None]


def _planned(spec: RobotSpec, srdf: Srdf | None, joints: dict[str, Joint], moving: list[str], links: list[str],
             source: str) -> list[str]:
    """The planned joints (``robot.joints``, the SRDF group's, or every moving joint that mimics none),
    each a moving joint of the chain that mimics none."""
    free = [n for n in moving if joints[n].mimic is None]
    if spec.joints is not None:
        names, option = spec.joints, "robot.joints"
    elif spec.group is not None:
        names, option = group_planned(srdf, spec.group, joints, links), f"robot.group {spec.group!r}"
    else:
        return free
    for i, name in enumerate(names):
        if name not in free:
            what = "a mimic joint" if name in joints and joints[name].mimic else "not a moving joint of the chain"
            raise PnmpError(f"{source}: {option}: {name!r} is {what} (moving joints: {', '.join(free)})")
    if len(set(names)) != len(names) or not names:
        raise PnmpError(f"{source}: {option}: expected distinct joint names, got {names}")
    return list(names)


def _joint_map(moving: list[str], planned: list[str], joints: dict[str, Joint], fixed: dict[str, float],
               source: str) -> tuple[np.ndarray, np.ndarray]:
    """(A, b) with every moving joint's value A theta + b from the planned joints' theta: a planned joint
    is its own, a mimic joint m theta_j + c of its joint's value, any other ``fixed``'s value or 0."""
    for name in fixed:
        if name not in moving or name in planned or joints[name].mimic is not None:
            why = "planned" if name in planned else "a mimic joint" if name in joints and joints[name].mimic else \
                "not a moving joint of the chain"
            raise PnmpError(f"{source}: robot.fixed_joints.{name}: {why}")
    spread, offset = np.zeros((len(moving), len(planned))), np.zeros(len(moving))

    def value(name: str, depth: int = 0) -> tuple[np.ndarray, float]:
        if name in planned:
            return np.eye(len(planned))[planned.index(name)], 0.0
        follows = joints[name].mimic
        if follows is None:
            return np.zeros(len(planned)), float(fixed.get(name, 0.0))
        if follows[0] not in joints or depth > len(joints):
            raise PnmpError(f"{source}: joint {name!r}: <mimic joint={follows[0]!r}>: no such joint (or a cycle)")
        row, const = value(follows[0], depth + 1)
        return follows[1] * row, follows[1] * const + follows[2]

    for i, name in enumerate(moving):
        spread[i], offset[i] = value(name)
    return spread, offset


def load_arm(spec: RobotSpec, base_dir: Path = Path(".")) -> SerialArm:
    """Build the arm of a scene's ``robot:`` block (file paths relative to ``base_dir``); a bad URDF,
    SRDF, joint or link name is a one-line PnmpError naming the file."""
    path = resolve_urdf(spec.urdf, base_dir)
    text = strip_undeclared_attributes(read_text(path, "URDF file"))
    root = parse_urdf(text, str(path))
    all_links = link_names(root, str(path))
    joints = urdf_joints(root, all_links, str(path))
    link_shapes = collision_shapes(root, path.parent, str(path))
    for joint in joints.values():
        if joint.type not in SUPPORTED_JOINTS:
            raise PnmpError(f"{path}: joint {joint.name!r}: type {joint.type!r} is not supported "
                            f"({', '.join(SUPPORTED_JOINTS)})")
    try:
        with parser_notes() as notes:
            chain = (pk.build_chain_from_urdf(text.encode()) if spec.end_link is None
                     else pk.build_serial_chain_from_urdf(text.encode(), spec.end_link))
    except Exception as exc:  # pytorch-kinematics raises KeyError/ValueError for unknown links
        what = "the kinematic tree" if spec.end_link is None else f"robot.end_link: a chain to {spec.end_link!r}"
        raise PnmpError(f"{path}: cannot build {what}: {one_line(exc)}") from None
    srdf = read_srdf(base_dir / spec.srdf) if spec.srdf is not None else None
    moving = chain.get_joint_parameter_names()
    planned = _planned(spec, srdf, joints, moving, all_links, str(path))
    spread, offset = _joint_map(moving, planned, joints, spec.fixed_joints, str(path))
    limits = dict(zip(moving, zip(*(np.asarray(v, float) for v in chain.get_joint_limits()))))
    for name, value in spec.fixed_joints.items():
        low, high = limits[name]
        if joints[name].type != "continuous" and not low <= value <= high:
            raise PnmpError(f"{path}: robot.fixed_joints.{name}: {value:g} is outside its <limit> [{low:g}, {high:g}]")
    lo, hi = (np.array([limits[n][k] for n in planned]) for k in (0, 1))
    lower, upper = np.maximum(lo, -math.pi), np.minimum(hi, math.pi)
    for name, low, high, kept in zip(planned, lo, hi, upper > lower):
        if not kept:
            raise PnmpError(f"{path}: joint {name!r}: its <limit> [{low:g}, {high:g}] leaves no range within [-pi, pi]")
    frames = chain.get_frame_names(exclude_fixed=False)
    shapes = {link: link_shapes[link] for link in frames if link in link_shapes}
    if not shapes:
        raise PnmpError(f"{path}: no <collision> geometry on the chain")
    allowed = set()
    named = [(f"robot.allowed_collisions.{i}", pair) for i, pair in enumerate(spec.allowed_collisions)]
    named += [(f"{srdf.path}: disable_collisions {i}", pair) for i, pair in enumerate(srdf.disabled if srdf else [])]
    for where, pair in named:
        unknown = [link for link in pair if link not in all_links]
        if unknown:
            raise PnmpError(f"{where}: {unknown[0]!r} is not a link of {path.name}")
        if all(link in shapes for link in pair):   # a pair with a link without geometry never touches
            allowed.add(frozenset(pair))
    parents = {j.child: j.parent for j in joints.values()}
    roots = [link for link in all_links if link not in parents]
    from_file = read_joint_limits(base_dir / spec.joint_limits, joints) if spec.joint_limits else {}
    velocity, acceleration = planned_limits(planned, joints, from_file, spec.max_joint_speed, spec.max_joint_acceleration)
    return SerialArm(chain=chain, joint_names=planned, lower=lower, upper=upper, shapes=shapes,
                     adjacent=_collision_adjacency(list(shapes), parents) | allowed,
                     base_pose=pose_matrix(spec.base_xyz, spec.base_rpy), spread=spread, offset=offset,
                     full_turn=((hi - lo) >= 2 * math.pi - 1e-9) & np.array([joints[n].type != "prismatic" for n in planned]),
                     world_frames=frozenset({*roots, *(srdf.world_frames if srdf else ())}),
                     urdf_joints=joints, urdf_links=tuple(all_links), srdf=srdf,
                     ignored=ignored_summary(notes, str(path)), max_velocity=velocity, max_acceleration=acceleration)
