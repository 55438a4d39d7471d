"""A stage's trained field: the method's model file (or a given one) loaded on the device, checked against
the scene and, when it is environment-conditioned, conditioned on the scene's environments."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import torch

from pnmp.errors import PnmpError, short_repr
from pnmp.model.checkpoint import load_time_field
from pnmp.model.conditioned_network import ConditionedField, condition
from pnmp.model.network import TimeField
from pnmp_app.context import StageContext


def device() -> torch.device:
    """CUDA when present, else CPU."""
    return torch.device("cuda" if torch.cuda.is_available() else "cpu")


def trained_field(ctx: StageContext, path: Path | None = None, foreign: bool = False,
                  world: int | None = None) -> tuple[TimeField, dict[str, Any]]:
    """The field in ``path`` (default: the method's model file) on :func:`device`, and its metadata with
    ``encoding_s``, the seconds per environment of conditioning it on the scene's environments (only on
    environment ``world``, then its index 0, when given; absent for a field of environment indices) and
    ``trained_envs``. A one-line error when it was trained for another dimension or, unless it is
    environment-conditioned, another scene or number of environments; with ``foreign`` (``--model``: a
    model trained on any scene), when it is not environment-conditioned."""
    path = path or ctx.model_file
    field, meta = load_time_field(path, device())
    scene = ctx.scene
    trained_on = short_repr(meta.get("scene"))
    if foreign and not isinstance(field, ConditionedField):
        raise PnmpError(f"--model: {path}: a model of environment indices (trained on scene {trained_on}): it "
                        f"answers that scene's environments only; plan in a new scene with an "
                        f"environment-conditioned model (model.environment: local_distance)")
    if field.dim != scene.dim:
        raise PnmpError(f"{path}: a model of {field.dim}-D configurations, but scene {scene.name} "
                        f"({scene.source}) is {scene.dim}-D")
    if not isinstance(field, ConditionedField):
        if field.n_envs != len(scene.envs):
            raise PnmpError(f"{path}: a model of {field.n_envs} environment(s), but scene {scene.name} "
                            f"({scene.source}) has {len(scene.envs)} (train this method on this scene again)")
        if meta.get("scene") != scene.name:
            raise PnmpError(f"{path}: meta.scene: a model trained on scene {trained_on}, not "
                            f"{scene.name} (train this method on this scene again)")
        return field, meta
    trained_envs = field.n_envs   # the training scene's, until conditioned on this one
    envs = scene.envs if world is None else scene.one_world(world).envs
    return field, {**meta, "trained_envs": trained_envs, "encoding_s": condition(field, envs)}


def answering_model(model: Path | str | None, meta: dict[str, Any]) -> dict[str, Any]:
    """What a result says about a model given by ``--model``: its file, the scene (the family) it was
    trained on and on how many environments (``trained_field``'s ``meta``); empty for the method's own model."""
    if model is None:
        return {}
    return {"model": str(model), "trained_on": meta.get("scene"), "trained_envs": meta.get("trained_envs")}
