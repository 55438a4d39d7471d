"""Fitted value iteration on S* (this project's ``bellman`` method): the time field regressed on its own
Bellman targets, after TD-NTFields (Ni, Pan & Qureshi, ICLR 2025), with no Eikonal residual and so no
derivatives of the network in training.

Each step draws one end q of the first B / reuse pairs of the batch (T is symmetric, so either end's
equation holds) and computes the ``horizon``-step target T_B(q, other) of ``pnmp.model.bellman_targets`` with the
segment cost read from the scheduled S*; the loss is the mean of rho + 1/rho - 2, rho = T / T_B, over a
pool of the last ``reuse`` steps' targets, so that each target is fitted ``reuse`` times. Its YAML gives
it the planner's ``lookahead`` step rule (``lookahead_step``, registered with this package), which steps by
the same rule.
"""

from __future__ import annotations

import math
import time

import torch
from typing import Annotated, Literal

from pydantic import Field, PositiveFloat
from torch import Tensor, nn

from pnmp.errors import PnmpError
from pnmp.methods import Batch, LearnedMethod, ratio_penalty, register, scheduled_speed
from pnmp.methods.bellman import lookahead_step  # noqa: F401  (registers the planner's lookahead step rule)
from pnmp.methods.method_config import MethodConfig
from pnmp.model.bellman_targets import Speed, bellman_target
from pnmp.model.roadmap import Roadmap
from pnmp.scenes import Scene
from pnmp.scenes.speed_oracle import SpeedOracle
from pnmp.training_config import TrainConfig


ROADMAP_BYTES = 2 * 2**30   # the roadmap's all-pairs travel times, float32, summed over environments
POINT_SPEED_GRID = 2**21    # "auto" speed_grid: nodes of the S* grid per environment of a point robot
POINT_ROADMAP_NODES = 4096  # "auto" roadmap_nodes: free configurations per environment of a point robot (fewer
                            # in a family: family_roadmap_nodes)


def by_robot(value: int | str | None, scene: Scene, for_points: int) -> int | None:
    """An ``auto`` setting: ``for_points`` for a point robot (2-D or 3-D), none for a robot, whose S* the
    method reads from its ball distance (a grid of a 6-D joint space is out of reach) and whose roadmap
    (value iteration on a graph of free configurations) is not measured beyond 3-D; any other value as set."""
    if value != "auto":
        return value
    return for_points if scene.robot is None else None


def family_roadmap_nodes(n_envs: int) -> int:
    """``auto`` roadmap nodes per environment of a point robot: POINT_ROADMAP_NODES, or fewer where the
    all-pairs tables of ``n_envs`` environments would pass ROADMAP_BYTES: the largest n with
    n_envs n^2 4 bytes <= ROADMAP_BYTES (2048 at 128 environments)."""
    return min(POINT_ROADMAP_NODES, math.isqrt(ROADMAP_BYTES // (4 * n_envs)))


@register("bellman")
class Bellman(LearnedMethod):
    class Config(MethodConfig):
        """``steps``: step lengths in configuration-space units; ``directions``: spread unit vectors tried
        at each length (besides the step towards the other end); ``piece_length``: the longest piece of a
        step at which S is read (thinner than the thinnest obstacle with its slow band); ``reuse``: how
        many steps each target is fitted for; ``horizon``: h - 1 greedy steps before the one-step minimum
        (an h-step return); ``speed_grid``: read S* from a grid of at most this many nodes per environment
        (point robots in 2-D or 3-D) instead of the scene's distance; ``auto`` for it and ``roadmap_nodes``:
        :func:`by_robot`."""

        steps: list[PositiveFloat] = Field([0.1], min_length=1)
        directions: int = Field(4, ge=0)
        piece_length: PositiveFloat = 0.02
        reuse: int = Field(1, ge=1)
        horizon: int = Field(1, ge=1)
        speed_grid: Annotated[int, Field(ge=9)] | Literal["auto"] | None = None
        roadmap_nodes: Annotated[int, Field(ge=2)] | Literal["auto"] | None = None
        roadmap_neighbours: int = Field(12, ge=1)
        roadmap_connect: int = Field(4, ge=1)
        roadmap_slack: float | None = Field(None, ge=0)

    def __init__(self, cfg: Config, train: TrainConfig, scene: Scene):
        cfg = cfg.model_copy(update={"speed_grid": by_robot(cfg.speed_grid, scene, POINT_SPEED_GRID),
                                     "roadmap_nodes": by_robot(cfg.roadmap_nodes, scene,
                                                                family_roadmap_nodes(len(scene.envs)))})
        super().__init__(cfg, train, scene)
        self.speed = SpeedOracle(scene, cfg.speed_grid)
        self.pool: list[tuple[Tensor, ...]] = []   # the targets of the last ``reuse`` steps
        self.rho = scene.d_min / scene.d_max
        self.n_envs, self.dim = len(scene.envs), scene.dim
        self.roadmap: tuple[float, Roadmap] | None = None   # (the alpha it was built at, the roadmap)
        if cfg.roadmap_nodes is not None:
            table = self.n_envs * cfg.roadmap_nodes ** 2 * 4
            if table > ROADMAP_BYTES:
                raise PnmpError(f"method {cfg.name}: roadmap_nodes ({cfg.roadmap_nodes}): the all-pairs table would "
                                f"take {table / 2**30:.1f} GiB for {self.n_envs} environments (at most "
                                f"{ROADMAP_BYTES / 2**30:.0f} GiB): set a smaller roadmap_nodes, or null")

    def _roadmap(self, speed: Speed, alpha: float) -> Roadmap:
        """The roadmap on the speed of this alpha, built again when alpha has moved by more than 0.01."""
        if self.roadmap is None or abs(self.roadmap[0] - alpha) > 0.01:
            cfg = self.cfg
            say = not (torch.distributed.is_initialized() and torch.distributed.get_rank() > 0)   # rank 0 only
            t0 = time.perf_counter()
            if say:
                print(f"bellman: a roadmap of {cfg.roadmap_nodes} nodes in each of {self.n_envs} environments "
                      f"(alpha {alpha:g})...", flush=True)
            self.roadmap = alpha, Roadmap(speed, self.n_envs, self.dim, scheduled_speed(self.rho, alpha),
                                          cfg.roadmap_nodes, cfg.roadmap_neighbours, cfg.roadmap_connect,
                                          cfg.piece_length)
            if say:
                print(f"bellman: roadmap built in {time.perf_counter() - t0:.0f} s, stretch "
                      f"{self.roadmap[1].stretch:.3f}", flush=True)
        return self.roadmap[1]

    def loss(self, field: nn.Module, batch: Batch, alpha: float) -> Tensor:
        cfg = self.cfg
        xs, xg, env = batch["starts"], batch["goals"], batch["env"]
        m = max(1, len(xs) // cfg.reuse)
        xs, xg, env = xs[:m], xg[:m], env[:m]
        at_start = (torch.rand(m, device=xs.device) < 0.5)[:, None]
        q, other = torch.where(at_start, xs, xg), torch.where(at_start, xg, xs)

        def speed(points: Tensor, e: Tensor) -> Tensor:
            return scheduled_speed(self.speed(points, e), alpha)

        target = bellman_target(field.travel_time_candidates, q, other, env, speed, cfg.steps, cfg.directions, cfg.piece_length,
                                cfg.horizon)
        if cfg.roadmap_nodes is not None:
            target = self._roadmap(speed, alpha).bracket(target, q, other, env, cfg.roadmap_slack)
        self.pool = (self.pool + [(q, other, env, target)])[-cfg.reuse:]
        q, other, env, target = (torch.cat(part) for part in zip(*self.pool))
        t = field.travel_time(q, other, env)
        return ratio_penalty(t.clamp_min(1e-6) / target.clamp_min(1e-6)).mean()
