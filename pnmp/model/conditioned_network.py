"""The environment-conditioned time field: one network for every world of its dim, told apart by their
geometry instead of their index.

Each environment's signed distance is sampled once on a grid (``pnmp.model.distance_grid``; the field's
:meth:`ConditionedField.condition_on` holds the grids of the scene it answers, and ``env`` indexes them).
The encoder of a point q reads, beside [sin, cos](2 pi q B) with one B shared by all worlds, the local
distance features (``model.environment: local_distance``) d(q + o_k) / s for the offsets o = 0 and +-r e_k
(r in ``encoding.radii``, e_k each axis), s = ``encoding.distance_scale``: what the world looks like around
q, the same function in any world (translation-invariant). Their jet has gradient grad d(q + o_k) / s and,
d being multilinear in each grid cell, a zero Laplacian. The rest (encoder blocks, the symmetric
combination, the generator, T = |q_g - q_s| / tau) is TimeField's. Why these features and not a global code
of the grid: docs/reference.md, "Planning in unseen worlds". For a robot (an arm's joint space, which no
grid covers), d(q + o_k) is the robot's clearance in the world, read where needed, its gradient by central
differences and no second derivatives (``pnmp.model.robot_clearances``).
"""

from __future__ import annotations

import time
from collections.abc import Sequence

import torch
from torch import Tensor

import pnmp.model.jets as jets
from pnmp.errors import PnmpError
from pnmp.grid import Grid
from pnmp.model.distance_grid import HasDistance, distance_grids
from pnmp.model.jets import Jet
from pnmp.model.model_config import ModelConfig
from pnmp.model.network import TimeField
from pnmp.model.robot_clearances import RobotClearances

POINT_DIMS = (2, 3)   # the grids sample a point robot's C-space; a robot's clearance is read where needed


def local_offsets(dim: int, radii: list[float]) -> Tensor:
    """The offsets o_k: zero, then +-r along each axis for each radius, (1 + 2 dim len(radii), dim)."""
    eye = torch.eye(dim)
    return torch.cat([torch.zeros(1, dim)] + [s * r * eye for r in radii for s in (1.0, -1.0)])


class ConditionedField(TimeField):
    """A TimeField whose first layer reads the environment's distance grid, or a robot's clearance
    (module docstring)."""

    def __init__(self, dim: int, n_envs: int, cfg: ModelConfig):
        offsets = local_offsets(dim, cfg.encoding.radii)
        super().__init__(dim, 1, cfg, extra_inputs=len(offsets))
        self.n_envs = n_envs   # the training scene's; condition_on sets the scene it answers
        self.register_buffer("offsets", offsets, persistent=False)
        self.register_buffer("grids", torch.zeros(0), persistent=False)
        self.robot: RobotClearances | None = None

    def condition_on(self, worlds: Tensor | RobotClearances) -> None:
        """Answer the environments whose distance grids (E, grid^dim) are ``worlds`` (``distance_grids``), or
        a robot's worlds."""
        if isinstance(worlds, RobotClearances):
            self.robot = worlds
        else:
            self.grids, self.robot = worlds.to(self.fourier_b.device), None
        self.n_envs = len(worlds)

    def _read(self, env: Tensor, at: Tensor, order: int) -> tuple[Tensor, Tensor | None]:
        """d at ``at`` (N, K, dim) in environment env_i, (N, K), and with ``order`` >= 1 its gradient."""
        if self.robot is not None:
            return self.robot.read(env, at, order)
        if not len(self.grids):
            raise PnmpError("model.environment: the field has not been conditioned on a scene (condition_on)")
        read = Grid.cube(self.cfg.encoding.grid, self.dim).read_torch(self.grids, at, env[:, None].expand(at.shape[:-1]),
                                                                      gradient=order >= 1)
        return read if order >= 1 else (read, None)

    def _first_layer(self, x: Tensor, env: Tensor, order: int) -> Jet:
        """W [[sin, cos](2 pi x B), d(x + o_k) / s] + b."""
        fourier = jets.fourier(x, self.fourier_b.expand(len(x), -1, -1), order)
        scale = self.cfg.encoding.distance_scale
        value, grad = self._read(env, x[:, None] + self.offsets, order)
        local = Jet(value / scale, None if grad is None else grad.transpose(1, 2) / scale,
                    torch.zeros_like(value)[:, None] if order >= 2 else None)
        return jets.linear(concat(fourier, local), self.encoder_in)


def concat(a: Jet, b: Jet) -> Jet:
    """The features of two jets of the same inputs side by side."""
    return Jet(*[None if p is None else torch.cat([p, q.to(p.dtype)], -1) for p, q in zip(a, b)])


def condition(field: torch.nn.Module, envs: Sequence[HasDistance]) -> float | None:
    """Condition an environment-conditioned ``field`` on ``envs`` (their distance grids): the seconds this
    took per environment; None for a field of environment indices, which needs nothing."""
    if not isinstance(field, ConditionedField):
        return None
    t0 = time.perf_counter()
    if all(hasattr(e, "signed_distance_torch") for e in envs):   # a robot's worlds: its clearance, read as needed
        field.condition_on(RobotClearances(envs, field.cfg.encoding.difference_step))
    elif field.dim not in POINT_DIMS:
        raise PnmpError(f"model.environment: {field.cfg.environment}: a {field.dim}-D C-space without a robot: "
                        f"the distance grid samples a point robot's 2-D or 3-D one only (use index)")
    else:
        field.condition_on(distance_grids(envs, field.dim, field.cfg.encoding.grid).to(field.fourier_b.dtype))
    return (time.perf_counter() - t0) / len(envs)
