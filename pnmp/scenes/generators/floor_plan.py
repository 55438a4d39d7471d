"""Procedural indoor floor plans (a stand-in for the paper's Gibson scans).

A building of ``size`` metres (x, y, height) is split recursively into rooms by inner walls, each wall
with one full-height door gap; every room gets a few furniture boxes along its walls, clear of the doors.
Floor, ceiling and outer walls are solid out to the workspace boundary, so the free space is exactly the
building's inside. Metres map to [-0.5, 0.5]^3 with one scale for all axes (aspect ratio kept) unless
``squash_axes`` scales each axis on its own (what the public P-NTFields code did).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Annotated

import numpy as np
from pydantic import Field, PositiveFloat

from pnmp.errors import PnmpError
from pnmp.scenes.environment import BoxEnvironment
from pnmp.scenes.generators import register


@dataclass
class FloorPlan:
    """A building in metres: the inside is [0, size_x] x [0, size_y] x [0, height]."""

    size: np.ndarray                                           # (3,) inside extents
    wall: float                                                # thickness of every wall, floor and ceiling
    boxes: list[tuple[np.ndarray, np.ndarray]] = field(default_factory=list)  # inner walls, furniture: (lo, hi)
    doors: list[np.ndarray] = field(default_factory=list)     # door centres (x, y)
    rooms: list[tuple[np.ndarray, np.ndarray]] = field(default_factory=list)  # (lo, hi) in x-y


def _split(plan: FloorPlan, lo: np.ndarray, hi: np.ndarray, rng: np.random.Generator, min_room: float,
           door: float, depth: int, keep_clear: list[np.ndarray]) -> None:
    """Split the room [lo, hi] (x-y) by a wall across its longer side, with a door, and recurse.

    The wall is placed at least ``min_room`` from the room's sides and ``door`` from every door in
    ``keep_clear`` (so no later wall ends inside a door gap)."""
    extent = hi - lo
    axis = int(np.argmax(extent))
    candidates = np.linspace(lo[axis] + min_room, hi[axis] - min_room, 41)
    candidates = [c for c in candidates if all(abs(c - d[axis]) > door for d in keep_clear)]
    if depth == 0 or extent[axis] < 2 * min_room or not candidates:
        plan.rooms.append((lo.copy(), hi.copy()))
        return
    at = float(rng.choice(candidates))
    other = 1 - axis
    door_at = rng.uniform(lo[other] + door, hi[other] - door)
    half = plan.wall / 2
    for a, b in ((lo[other], door_at - door / 2), (door_at + door / 2, hi[other])):
        wlo, whi = np.zeros(3), np.full(3, plan.size[2])
        wlo[axis], whi[axis] = at - half, at + half
        wlo[other], whi[other] = a, b
        plan.boxes.append((wlo, whi))
    centre = np.zeros(2)
    centre[axis], centre[other] = at, door_at
    plan.doors.append(centre)
    for sub_lo, sub_hi in ((lo, np.where(np.arange(2) == axis, at - half, hi)),
                           (np.where(np.arange(2) == axis, at + half, lo), hi)):
        _split(plan, sub_lo, sub_hi, rng, min_room, door, depth - 1, [*keep_clear, centre])


def _furnish(plan: FloorPlan, rng: np.random.Generator, per_room: int, door: float) -> None:
    """Up to ``per_room`` boxes per room, each against one wall, at most a third of the room deep, and
    at least a door width away from every door centre."""
    for lo, hi in plan.rooms:
        extent = hi - lo
        for _ in range(per_room):
            for _attempt in range(20):
                along = int(rng.integers(2))
                size = np.empty(2)
                size[along] = rng.uniform(0.25, 0.45) * extent[along]
                size[1 - along] = rng.uniform(0.4, min(1.0, extent[1 - along] / 3))
                flo = lo + rng.uniform(0, 1, 2) * (extent - size)
                flo[1 - along] = lo[1 - along] if rng.random() < 0.5 else hi[1 - along] - size[1 - along]
                fhi = flo + size
                doors = np.array(plan.doors).reshape(-1, 2)
                if np.all(np.linalg.norm(np.clip(doors, flo, fhi) - doors, axis=1) > door):
                    height = rng.uniform(0.4, 0.9 * plan.size[2])
                    plan.boxes.append((np.array([*flo, 0.0]), np.array([*fhi, height])))
                    break


def floor_plan_layout(rng: np.random.Generator, size: tuple[float, float, float] = (10.0, 8.0, 2.6),
                      wall: float = 0.25, door: float = 1.0, min_room: float = 2.5, splits: int = 3,
                      furniture_per_room: int = 2) -> FloorPlan:
    """The building in metres: rooms from ``splits`` levels of recursive splitting, doors ``door`` wide."""
    plan = FloorPlan(size=np.asarray(size, float), wall=wall)
    _split(plan, np.zeros(2), plan.size[:2].copy(), rng, min_room, door, splits, [])
    _furnish(plan, rng, furniture_per_room, door)
    return plan


def normalise(plan: FloorPlan, squash_axes: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """The affine map metres -> [-0.5, 0.5]^3, x_n = (x - centre) * scale, with the outer walls, floor and
    ceiling (``wall`` thick) touching the workspace boundary along the largest axis (every axis if
    ``squash_axes``). Returns (centre, scale), scale of shape (3,)."""
    outer = plan.size + 2 * plan.wall
    scale = 1.0 / outer if squash_axes else np.full(3, 1.0 / outer.max())
    return plan.size / 2, scale


def to_environment(plan: FloorPlan, squash_axes: bool = False) -> BoxEnvironment:
    """Boxes in the workspace: the building's boxes, plus solid from the inside's faces out to the
    workspace boundary on all six sides (floor, ceiling, outer walls)."""
    centre, scale = normalise(plan, squash_axes)
    inside_lo, inside_hi = (-centre) * scale, (plan.size - centre) * scale
    los, his = [], []
    for axis in range(3):
        for side in (0, 1):
            lo, hi = np.full(3, -0.5), np.full(3, 0.5)
            if side == 0:
                hi[axis] = inside_lo[axis]
            else:
                lo[axis] = inside_hi[axis]
            los.append(lo)
            his.append(hi)
    for lo, hi in plan.boxes:
        los.append((lo - centre) * scale)
        his.append((hi - centre) * scale)
    los, his = np.array(los), np.array(his)
    return BoxEnvironment((los + his) / 2, (his - los) / 2)


@register("floor_plan")
def floor_plan(dim: int, rng: np.random.Generator,
               size: tuple[PositiveFloat, PositiveFloat, PositiveFloat] = (10.0, 8.0, 2.6),
               wall: PositiveFloat = 0.25, door: PositiveFloat = 1.0, min_room: PositiveFloat = 2.5,
               splits: Annotated[int, Field(ge=0, le=8)] = 3,
               furniture_per_room: Annotated[int, Field(ge=0, le=10)] = 2, squash_axes: bool = False) -> BoxEnvironment:
    """A seeded floor plan (see :func:`floor_plan_layout`) as boxes in [-0.5, 0.5]^3."""
    if dim != 3:
        raise PnmpError(f"floor_plan: floor plans are 3-D scenes, got dim {dim}")
    plan = floor_plan_layout(rng, tuple(size), wall, door, min_room, splits, furniture_per_room)
    return to_environment(plan, squash_axes)
