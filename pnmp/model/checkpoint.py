"""The exported model file: weights, the per-environment Fourier matrices and the config to rebuild it."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import torch

from pnmp.atomic import atomic_path
from pnmp.errors import PnmpError, one_line
from pnmp.model.model_config import ModelConfig
from pnmp.model.build_field import build_field
from pnmp.model.network import TimeField

SNAPSHOT_SUFFIX = ".pt"


def snapshot_name(train_seconds: float) -> str:
    """A field snapshot's file name, ``t0000120.35.pt``: zero-padded, so that names sort by training time."""
    return f"t{train_seconds:010.2f}{SNAPSHOT_SUFFIX}"


def snapshot_files(directory: Path) -> list[Path]:
    """The field snapshots in ``directory``, in order of training time."""
    return sorted(directory.glob(f"t*{SNAPSHOT_SUFFIX}"))

FORMAT = "pnmp-timefield/1"


def save_time_field(path: str | Path, field: TimeField, meta: dict[str, Any]) -> None:
    payload = {
        "format": FORMAT,
        "dim": field.dim,
        "n_envs": field.n_envs,
        "model": field.cfg.model_dump(),
        "state_dict": {k: v.detach().cpu() for k, v in field.state_dict().items()},
        "meta": meta,
    }
    with atomic_path(path) as tmp:
        torch.save(payload, tmp)


def nonfinite_weights(state: dict[str, Any]) -> list[str]:
    """The names of the floating tensors of a state dict that hold a NaN or an infinity."""
    return [name for name, t in state.items()
            if isinstance(t, torch.Tensor) and t.is_floating_point() and not torch.isfinite(t).all()]


def load_time_field(path: str | Path, device: torch.device | str = "cpu") -> tuple[TimeField, dict[str, Any]]:
    """Rebuild a TimeField from its file, or raise a one-line error naming the file."""
    path = Path(path)
    if not path.is_file():
        raise PnmpError(f"{path}: model checkpoint not found (run `pnmp train` for this scene first)")
    try:
        payload = torch.load(path, map_location=device, weights_only=True)
    except Exception as exc:  # a truncated or foreign file
        raise PnmpError(f"{path}: not a readable pnmp model file ({type(exc).__name__})") from None
    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        raise PnmpError(f"{path}: format: expected {FORMAT!r}, got {payload.get('format') if isinstance(payload, dict) else None!r}")
    missing = [k for k in ("dim", "n_envs", "model", "state_dict", "meta") if k not in payload]
    if missing:
        raise PnmpError(f"{path}: {missing[0]}: missing from the model file")
    model = dict(payload["model"])
    if model.pop("fourier_scales", [1.0]) != [1.0]:   # files written before multi-scale features were removed
        raise PnmpError(f"{path}: model.fourier_scales: multi-scale Fourier features are not supported any more")
    try:
        field = build_field(payload["dim"], payload["n_envs"], ModelConfig(**model))
        field.load_state_dict(payload["state_dict"])
    except Exception as exc:   # a config or weights that do not make this network
        raise PnmpError(f"{path}: model, state_dict: not a network this version builds ({one_line(exc)})") from None
    bad = nonfinite_weights(field.state_dict())
    if bad:
        raise PnmpError(f"{path}: state_dict.{bad[0]}: weights not finite (train this method again)")
    return field.to(device).eval(), payload["meta"]
