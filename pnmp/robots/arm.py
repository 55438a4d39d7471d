"""A serial arm from a URDF: batched forward kinematics (``pnmp.robots.kinematics``, from the chain that
pytorch-kinematics parses), the normalised C-space, and the collision shapes of its links posed in the world.

A normalised configuration x in [-0.5, 0.5]^dof maps to joint angles theta = lo + (x + 0.5) (hi - lo),
with [lo, hi] the URDF's limits intersected with [-pi, pi] (the paper's theta = 2 pi x where the URDF
allows the full turn).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import pytorch_kinematics as pk
import torch

from pnmp.config import RobotSpec
from pnmp.errors import PnmpError
from pnmp.files import read_text
from pnmp.robots.kinematics import ChainKinematics
from pnmp.robots.urdf import (CollisionShape, collision_shapes, joint_parents, pose_matrix, resolve_urdf,
                              strip_undeclared_attributes)


@dataclass(frozen=True)
class SerialArm:
    chain: pk.SerialChain
    lower: np.ndarray                        # (dof,) radians
    upper: np.ndarray                        # (dof,) radians
    shapes: dict[str, list[CollisionShape]]  # collision links (in kinematic order) -> shapes in the link frame
    adjacent: frozenset[frozenset[str]]      # link pairs joined by a joint or allowed to touch by the config
    base_pose: np.ndarray                    # (4, 4) pose of the URDF root in the world

    @property
    def dof(self) -> int:
        return len(self.lower)

    @property
    def links(self) -> list[str]:
        return list(self.shapes)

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

    @cached_property
    def kinematics(self) -> ChainKinematics:
        return ChainKinematics.from_chain(self.chain, self.base_pose)

    @torch.no_grad()
    def link_poses(self, x: np.ndarray | torch.Tensor, dtype: torch.dtype = torch.float64) -> dict[str, torch.Tensor]:
        """World poses (N, 4, 4) of every collision link at normalised configurations (N, dof)."""
        theta = self.joints(torch.as_tensor(np.asarray(x), dtype=dtype))
        rotations, translations = self.kinematics.poses(theta, self.links)
        out = {}
        for link, r, t in zip(self.links, rotations, translations):
            pose = torch.zeros(len(theta), 4, 4, dtype=dtype)
            pose[:, :3, :3] = r.permute(2, 1, 0)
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


def load_arm(spec: RobotSpec) -> SerialArm:
    """Build the arm of a scene's ``robot:`` block; a bad URDF or link name is a one-line PnmpError."""
    path = resolve_urdf(spec.urdf)
    text = strip_undeclared_attributes(read_text(path, "URDF file"))
    try:
        chain = pk.build_serial_chain_from_urdf(text.encode(), spec.end_link)
    except Exception as exc:  # pytorch-kinematics raises KeyError/ValueError for unknown links
        raise PnmpError(f"robot.end_link: cannot build a chain to {spec.end_link!r} in {path.name}: {exc}") from None
    lo, hi = (np.asarray(v, float) for v in chain.get_joint_limits())
    lower, upper = np.maximum(lo, -math.pi), np.minimum(hi, math.pi)
    if np.any(upper <= lower):
        raise PnmpError(f"robot.urdf: {path.name} has an empty joint range within [-pi, pi]")
    frames = set(chain.get_frame_names(exclude_fixed=False))
    shapes = {link: s for link, s in collision_shapes(text, path.parent).items() if link in frames}
    order = [f for f in chain.get_frame_names(exclude_fixed=False) if f in shapes]
    shapes = {link: shapes[link] for link in order}
    if not shapes:
        raise PnmpError(f"robot.urdf: {path.name} has no <collision> geometry on the chain to {spec.end_link}")
    for i, pair in enumerate(spec.allowed_collisions):
        unknown = [link for link in pair if link not in shapes]
        if unknown:
            raise PnmpError(f"robot.allowed_collisions.{i}: {unknown[0]!r} is not a collision link "
                            f"(known: {', '.join(order)})")
    allowed = {frozenset(pair) for pair in spec.allowed_collisions}
    return SerialArm(chain=chain, lower=lower, upper=upper, shapes=shapes,
                     adjacent=_collision_adjacency(order, joint_parents(text)) | allowed,
                     base_pose=pose_matrix(spec.base_xyz, spec.base_rpy))
