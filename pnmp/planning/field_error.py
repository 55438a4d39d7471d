"""How far a learned travel-time field is from fast marching's on the same speed model.

For ``sources_per_env`` seeded free sources per environment, FMM gives T_FMM(source, node) on the grid;
the error is mean |T(source, node) - T_FMM(source, node)| over ``points_per_source`` random free nodes,
with the network's T = |node - source| / tau (``TimeField.travel_time``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from pnmp.config import FieldErrorConfig
from pnmp.grid import Grid, grid_nodes_where
from pnmp.model.network import TimeField
from pnmp.scenes import Scene
from pnmp.scenes.speed import speed_grid


def field_error_supported(scene: Scene) -> bool:
    return scene.dim in (2, 3)


@torch.no_grad()
def network_times(field: TimeField, env: int, source: np.ndarray, points: np.ndarray) -> np.ndarray:
    device = next(field.parameters()).device
    xg = torch.as_tensor(points, dtype=torch.float32, device=device)
    xs = torch.as_tensor(source, dtype=torch.float32, device=device).expand_as(xg).contiguous()
    e = torch.full((len(xg),), env, dtype=torch.long, device=device)
    return field.travel_time(xs, xg, e).cpu().numpy()


@dataclass(frozen=True)
class ReferenceTimes:
    """FMM's travel times from one source to sampled free grid nodes of one environment."""

    env: int
    source: np.ndarray
    points: np.ndarray
    times: np.ndarray


def fmm_reference(scene: Scene, cfg: FieldErrorConfig, grid: int) -> list[ReferenceTimes]:
    """The seeded sources, nodes and FMM times the error compares with (the same for every field)."""
    cube = Grid.cube(grid, scene.dim)
    nodes = cube.nodes()
    out = []
    for env in range(len(scene.envs)):
        rng = np.random.default_rng([cfg.seed, env])
        clearance = scene.clearance(env, nodes)
        where = f"{scene.source}: environment {env}"
        free = grid_nodes_where(clearance > 0, where, "in free space")
        clear = grid_nodes_where(clearance >= scene.d_max, where, f"with clearance >= d_max = {scene.d_max:g}")
        sources = nodes[rng.choice(clear, cfg.sources_per_env)]
        speed = speed_grid(scene, env, cube)
        for source in sources:
            t_fmm = cube.travel_time(speed, source).ravel()
            pick = rng.choice(free, min(cfg.points_per_source, len(free)), replace=False)
            out.append(ReferenceTimes(env, source, nodes[pick], t_fmm[pick]))
    return out


def field_error(field: TimeField, reference: list[ReferenceTimes]) -> float:
    """Mean |T - T_FMM| over every reference point (see :func:`fmm_reference`)."""
    errors = [np.abs(network_times(field, r.env, r.source, r.points) - r.times) for r in reference]
    return float(np.mean(np.concatenate(errors)))
