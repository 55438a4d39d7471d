"""A training's starting weights from another model file (``pnmp train --init-from PATH``): fast adaptation of
a trained field to a new scene, the fine-tuning of a trained network on the new scene's own pairs and labels.

The starting model must be the network the run builds: the same dim and every ``model`` key alike but those
that only draw the initial weights (:data:`INIT_ONLY`, which the start's weights replace). A field of
environment indices (``model.environment: index``) holds one Fourier matrix per environment of its training
scene, so it starts only a training on a scene with as many environments; an environment-conditioned field
starts a training on any scene of its dim.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pnmp.errors import PnmpError, short_repr
from pnmp.model.checkpoint import load_time_field
from pnmp.model.model_config import ModelConfig
from pnmp.model.network import TimeField
from pnmp.schema import flatten

INIT_ONLY = ("fourier_std", "seed")   # model keys that only draw the initial weights


@dataclass(frozen=True)
class StartingModel:
    """The model a training starts from: its file, the scene it was trained on and its weights."""

    path: Path
    scene: str | None
    field: TimeField

    def meta(self) -> dict[str, Any]:
        """What the adapted model's file and MLflow run say about where it started."""
        return {"init_from": str(self.path), "init_from_scene": self.scene or ""}


def starting_model(path: Path, dim: int, n_envs: int, scene: str, cfg: ModelConfig) -> StartingModel:
    """The model in ``path``, checked to start a training of ``cfg``'s network on the ``dim``-D scene ``scene``
    of ``n_envs`` environments (module docstring); a one-line error naming ``--init-from``, the file and the
    first key that differs otherwise."""
    where = f"--init-from: {path}"
    try:
        field, meta = load_time_field(path)
    except PnmpError as exc:
        raise PnmpError(f"--init-from: {exc}") from None
    if field.dim != dim:
        raise PnmpError(f"{where}: a model of {field.dim}-D configurations, but scene {scene} is {dim}-D")
    have, want = flatten(field.cfg.model_dump()), flatten(cfg.model_dump())
    key = next((k for k in want if k not in INIT_ONLY and have.get(k) != want[k]), None)
    if key is not None:
        raise PnmpError(f"{where}: model.{key}: {short_repr(have.get(key))} in the starting model, "
                        f"{short_repr(want[key])} in this run (it starts from the same network only)")
    if field.cfg.environment == "index" and field.n_envs != n_envs:
        raise PnmpError(f"{where}: a model of environment indices for {field.n_envs} environment(s) (trained on "
                        f"scene {short_repr(meta.get('scene'))}), but scene {scene} has {n_envs}; an "
                        f"environment-conditioned model (model.environment: local_distance) starts any scene")
    return StartingModel(path, meta.get("scene"), field)
