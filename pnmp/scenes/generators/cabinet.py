"""A cabinet in front of an arm: side panels, back, top, bottom, thin shelves, and optionally a closed door
over one half of its front. Boxes in the robot's world frame (metres, z up, the arm's base at the origin)."""

from __future__ import annotations

from typing import Annotated

import numpy as np
from pydantic import Field, PositiveFloat

from pnmp.errors import PnmpError
from pnmp.scenes.environment import BoxEnvironment
from pnmp.scenes.generators import register


@register("cabinet")
def cabinet(
    dim: int,
    rng: np.random.Generator,
    index: int = 0,
    doors: Annotated[tuple[bool, ...], Field(min_length=1)] = (False, True),
    shelves: Annotated[tuple[Annotated[int, Field(ge=0, le=50)], ...], Field(min_length=1)] = (2, 3),
    front: tuple[float, float] = (0.30, 0.38),
    bottom: tuple[float, float] = (-0.15, -0.05),
    lateral: tuple[float, float] = (-0.08, 0.08),
    width: PositiveFloat = 0.8,
    depth: PositiveFloat = 0.35,
    height: PositiveFloat = 0.9,
    thickness: PositiveFloat = 0.02,
) -> BoxEnvironment:
    """Front plane x0 ~ U(front), bottom z0 ~ U(bottom), centre y0 ~ U(lateral); ``shelves`` thin shelves
    (a number drawn from the list) at evenly spaced heights jittered by 10% of a compartment; a closed door
    on a random half of the front when ``doors[index]`` (the list repeats for more environments)."""
    if dim != 3:
        raise PnmpError(f"generator cabinet: builds a 3-D workspace, got dim {dim}")
    x0, z0, y0 = rng.uniform(*front), rng.uniform(*bottom), rng.uniform(*lateral)
    t, w, d, h = thickness, width, depth, height
    boxes = [
        ((x0 + d / 2, y0 - w / 2 + t / 2, z0 + h / 2), (d, t, h)),   # side panels
        ((x0 + d / 2, y0 + w / 2 - t / 2, z0 + h / 2), (d, t, h)),
        ((x0 + d - t / 2, y0, z0 + h / 2), (t, w, h)),               # back
        ((x0 + d / 2, y0, z0 + t / 2), (d, w, t)),                   # bottom
        ((x0 + d / 2, y0, z0 + h - t / 2), (d, w, t)),               # top
    ]
    n = int(rng.choice(np.asarray(shelves)))
    gap = (h - 2 * t) / (n + 1)
    for k in range(1, n + 1):
        z = z0 + t + k * gap + rng.uniform(-0.1, 0.1) * gap
        boxes.append(((x0 + (d - t) / 2, y0, z), (d - t, w - 2 * t, t)))
    if doors[index % len(doors)]:
        side = rng.choice([-1.0, 1.0])
        boxes.append(((x0 - t / 2, y0 + side * w / 4, z0 + h / 2), (t, w / 2, h)))
    centers = np.array([c for c, _ in boxes], float)
    halves = np.array([s for _, s in boxes], float) / 2
    return BoxEnvironment(centers, halves)
