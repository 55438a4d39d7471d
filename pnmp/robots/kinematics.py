"""Batched forward kinematics of a serial chain as a plain product of rotations and translations in torch.

Frame f with parent p, static offset (A_f, b_f) (the URDF joint origin, as pytorch-kinematics composes
link and joint offsets) and joint axis a_f (unit) turns by theta:
    R_f = R_p A_f Rot(a_f, theta),   t_f = t_p + R_p b_f           (revolute)
    R_f = R_p A_f,                   t_f = t_p + R_p (b_f + A_f a_f theta)   (prismatic)
    R_f = R_p A_f,                   t_f = t_p + R_p b_f           (fixed)
with Rodrigues Rot(a, theta) = I + sin(theta) K + (1 - cos(theta)) K^2, K the cross-product matrix of a, so
A Rot = A + sin(theta) (A K) + (1 - cos(theta)) (A K^2) with the three products precomputed. The root's
parent is the arm's base pose. Frames that no joint moves stay unbatched constants. The chain's joint values
are an affine map of the planned ones, theta_all = A theta + b (``pnmp.robots.arm``).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import pytorch_kinematics as pk
import torch


def _cross(axis: torch.Tensor) -> torch.Tensor:
    x, y, z = axis.tolist()
    return torch.tensor([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]], dtype=axis.dtype)


@dataclass(frozen=True)
class ChainKinematics:
    """The chain's frames in order (parents first) with their static offsets and joints."""

    parents: list[int]                   # parent frame index, -1 for the root
    joint: list[int]                     # joint (column of theta) moving each frame, -1 if fixed
    prismatic: list[bool]
    rotations: torch.Tensor              # (F, 3, 3, 3): A, A K, A K^2 per frame, float64
    offsets: torch.Tensor                # (F, 3) b_f
    slides: torch.Tensor                 # (F, 3) A_f a_f (prismatic)
    base: torch.Tensor                   # (4, 4) world pose of the root's parent
    frames: dict[str, int]               # frame name -> index
    spread: torch.Tensor                 # (J, dof) A of theta_all = A theta + b
    offset: torch.Tensor                 # (J,) b

    @classmethod
    def from_chain(cls, chain: pk.Chain, base_pose: np.ndarray, spread: np.ndarray,
                   offset: np.ndarray) -> ChainKinematics:
        names = [chain.idx_to_frame[i] for i in range(len(chain.idx_to_frame))]
        index = {name: i for i, name in enumerate(names)}
        parents, joint, prismatic, rotations, offsets, slides = [], [], [], [], [], []
        for i, name in enumerate(names):
            path = chain.parents_indices[i].tolist()
            parents.append(path[-2] if len(path) > 1 else -1)
            kind = int(chain.joint_type_indices[i])          # 0 fixed, 1 revolute, 2 prismatic
            eye = torch.eye(4, dtype=torch.float64)
            lo, jo = chain.link_offsets[i], chain.joint_offsets[i]
            static = (eye if lo is None else lo[0].double()) @ (eye if jo is None else jo[0].double())
            a = static[:3, :3]
            axis = chain.axes[int(chain.joint_indices[i])].double() if kind else torch.zeros(3, dtype=torch.float64)
            k = _cross(axis)
            rotations.append(torch.stack([a, a @ k, a @ k @ k]))
            offsets.append(static[:3, 3])
            slides.append(a @ axis)
            joint.append(int(chain.joint_indices[i]) if kind else -1)
            prismatic.append(kind == 2)
        return cls(parents, joint, prismatic, torch.stack(rotations), torch.stack(offsets), torch.stack(slides),
                   torch.as_tensor(base_pose, dtype=torch.float64), index,
                   torch.as_tensor(spread, dtype=torch.float64), torch.as_tensor(offset, dtype=torch.float64))

    @cached_property
    def _float64(self) -> _Constants:
        """The constants of :meth:`poses` as numpy float64 arrays, made once."""
        return _Constants.of(self, torch.float64, lambda t: t.numpy())

    def poses(self, theta: torch.Tensor | np.ndarray, wanted: list[str]) -> tuple[list, list]:
        """Transposed world rotations (3, 3, N) (element [k, i, n] = R[i, k] of configuration n) and
        translations (3, N) of the ``wanted`` frames at planned joint values ``theta`` (N, dof), in theta's dtype,
        as torch tensors or, for a numpy ``theta`` (float64), numpy arrays: the same products without torch's
        cost per operation, which dominates at small batches (docs/results.md, "The arm's query with smoothing").
        The batch is the last axis so that every step is a contiguous elementwise op or one small matrix
        product: R_p [A | A K | A K^2] is (9, 3) x (3, 3N) in this layout."""
        if isinstance(theta, np.ndarray):
            c, trig, expand = self._float64, np, np.broadcast_to
        else:
            c, trig, expand = _Constants.of(self, theta.dtype, lambda t: t), torch, torch.Tensor.expand
        n = len(theta)
        angles = c.offset[:, None] + c.spread @ theta.T                              # (J, N)
        sines, cosines = trig.sin(angles), 1 - trig.cos(angles)
        world_r, world_t = [], []
        for f, (p, j) in enumerate(zip(self.parents, self.joint)):
            pr, pt = (c.base_r, c.base_t) if p < 0 else (world_r[p], world_t[p])
            flat = pr.reshape(3, -1)                                 # (3, 3 N) or (3, 3) unbatched
            prod = (c.weights[f] @ flat).reshape(9, 3, -1)           # [k, i, n] of R_p A, R_p A K, R_p A K^2
            local_t = c.offsets[f][:, None]
            if j < 0 or self.prismatic[f]:
                r = prod[:3]
                if j >= 0:
                    local_t = local_t + c.slides[f][:, None] * angles[j]
            else:
                r = prod[:3] + sines[j] * prod[3:6] + cosines[j] * prod[6:]
            world_r.append(r)
            world_t.append(pt + (pr * local_t[:, None]).sum(0) if local_t.shape[1] > 1
                           else pt + (local_t[:, 0] @ flat).reshape(3, -1))
        picked = [self.frames[w] for w in wanted]
        batched = lambda a, shape: a if a.shape == shape else expand(a, shape)  # noqa: E731  (frames no joint moves)
        return ([batched(world_r[i], (3, 3, n)) for i in picked], [batched(world_t[i], (3, n)) for i in picked])


@dataclass(frozen=True)
class _Constants:
    """:class:`ChainKinematics`' constants in one dtype and array type, in :meth:`ChainKinematics.poses`' layout."""

    weights: torch.Tensor | np.ndarray   # (F, 9, 3): per frame [A | A K | A K^2]^T
    offsets: torch.Tensor | np.ndarray   # (F, 3)
    slides: torch.Tensor | np.ndarray    # (F, 3)
    spread: torch.Tensor | np.ndarray    # (J, dof)
    offset: torch.Tensor | np.ndarray    # (J,)
    base_r: torch.Tensor | np.ndarray    # (3, 3, 1): the base rotation, transposed
    base_t: torch.Tensor | np.ndarray    # (3, 1)

    @classmethod
    def of(cls, kin: ChainKinematics, dtype: torch.dtype, array) -> _Constants:
        def like(t: torch.Tensor):
            return array(t.to(dtype).contiguous())
        return cls(like(kin.rotations.permute(0, 1, 3, 2).reshape(-1, 9, 3)), like(kin.offsets), like(kin.slides),
                   like(kin.spread), like(kin.offset), like(kin.base[:3, :3].T[..., None]),
                   like(kin.base[:3, 3][:, None]))
