"""A stage's trained field: the method's model file loaded on the device and checked against the scene."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import torch

from pnmp.errors import PnmpError, short_repr
from pnmp.model.network import TimeField
from pnmp.model.checkpoint import load_time_field
from pnmp_app.context import StageContext


def device() -> torch.device:
    """CUDA when present, else CPU."""
    return torch.device("cuda" if torch.cuda.is_available() else "cpu")


def trained_field(ctx: StageContext, path: Path | None = None) -> tuple[TimeField, dict[str, Any]]:
    """The field in ``path`` (default: the method's model file) on :func:`device`, and its metadata; a
    one-line error when it was trained for another dimension or number of environments than the scene's."""
    path = path or ctx.model_file
    field, meta = load_time_field(path, device())
    scene = ctx.scene
    if (field.dim, field.n_envs) != (scene.dim, len(scene.envs)):
        raise PnmpError(f"{path}: a model of {field.dim}-D configurations in {field.n_envs} environment(s), but "
                        f"scene {scene.name} ({scene.source}) is {scene.dim}-D with {len(scene.envs)} "
                        f"(train this method on this scene again)")
    if meta.get("scene") != scene.name:
        raise PnmpError(f"{path}: meta.scene: a model trained on scene {short_repr(meta.get('scene'))}, not "
                        f"{scene.name} (train this method on this scene again)")
    return field, meta

