"""C3D-style random boxes (as in the MPNet / NTFields C3D set)."""

from __future__ import annotations

from typing import Annotated

import numpy as np
from pydantic import Field, PositiveFloat

from pnmp.scenes.environment import BoxEnvironment
from pnmp.scenes.generators import register
from pnmp.scenes.scene_config import MAX_BOXES


@register("random_boxes")
def random_boxes(
    dim: int,
    rng: np.random.Generator,
    n_boxes: Annotated[int, Field(ge=0, le=MAX_BOXES)] = 10,
    sides: Annotated[tuple[PositiveFloat, ...], Field(min_length=1)] = (5.0, 10.0),
    world_half: PositiveFloat = 20.0,
) -> BoxEnvironment:
    """``n_boxes`` axis-aligned boxes, each side drawn from ``sides``, centres uniform in
    [-world_half, world_half]^dim, all divided by 2 * world_half to land in [-0.5, 0.5]^dim."""
    scale = 2.0 * world_half
    centers = rng.uniform(-world_half, world_half, size=(n_boxes, dim)) / scale
    halves = rng.choice(np.asarray(sides, float), size=(n_boxes, dim)) / scale / 2.0
    return BoxEnvironment(centers, halves)
