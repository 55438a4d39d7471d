"""A robot's local distance features: in each world, the robot's clearance at the configurations q + o_k
around an end (``signed_distance_torch`` of the arm's environment: its covering balls against the scene's
distance grid, and self-collision, in metres, capped at 2 d_max), what an environment-conditioned field
reads of a robot's world instead of a grid of its joint space (32^6 nodes would not fit). Their gradient is
by central differences, (d(q + h e_j) - d(q - h e_j)) / 2h, since the balls' read is a lower bound built
from the nearest grid node (``pnmp.geometry.sdf_grid``), not a smooth function; they have no second
derivatives, so a field reading them trains with a loss that needs none (``bellman``)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import torch
from torch import Tensor

from pnmp.errors import PnmpError


class HasTorchDistance(Protocol):
    def signed_distance_torch(self, x: Tensor) -> Tensor: ...


@dataclass(frozen=True)
class RobotClearances:
    """The worlds ``envs`` of a robot; ``step``, h of the central differences (normalised joint units)."""

    envs: Sequence[HasTorchDistance]
    step: float

    def __len__(self) -> int:
        return len(self.envs)

    def _values(self, env: Tensor, points: Tensor) -> Tensor:
        """The clearance at ``points`` (N, K, dof) in world env_i (N,) -> (N, K), in the points' dtype."""
        flat, where = points.detach().to("cpu", torch.float32), env.cpu()
        out = torch.empty(flat.shape[:-1])
        for e in where.unique().tolist():
            rows = where == e
            out[rows] = self.envs[e].signed_distance_torch(flat[rows].reshape(-1, flat.shape[-1])).reshape(-1, flat.shape[1])
        return out.to(points)

    def read(self, env: Tensor, points: Tensor, order: int) -> tuple[Tensor, Tensor | None]:
        """The clearance at ``points`` (N, K, dof) in world env_i, (N, K), and with ``order`` 1 its gradient
        (N, K, dof); where autograd follows ``points``, the value carries that gradient too."""
        if order >= 2:
            raise PnmpError("model.environment: local_distance: a robot's clearance features have no second "
                            "derivatives (the covering balls' distance): train with bellman, whose loss needs none")
        value = self._values(env, points)
        follow = torch.is_grad_enabled() and points.requires_grad
        if order == 0 and not follow:
            return value, None
        steps = torch.eye(points.shape[-1], dtype=points.dtype, device=points.device) * self.step
        grad = torch.stack([(self._values(env, points + h) - self._values(env, points - h)) / (2 * self.step)
                            for h in steps], -1)
        if follow:   # d value / d points is the differences' gradient
            value = value + ((points - points.detach()) * grad).sum(-1)
        return value, grad if order >= 1 else None
