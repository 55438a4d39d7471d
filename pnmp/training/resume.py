"""Checkpoints a run resumes from: what they record about the run that wrote them, and the checks made
before a resume starts (so a checkpoint that cannot continue this run is one line, not a traceback)."""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any

import torch
from lightning.pytorch.callbacks import Callback

from pnmp.errors import PnmpError, short_repr
from pnmp.model.checkpoint import nonfinite_weights

LIGHTNING_KEYS = ("epoch", "global_step", "state_dict", "loops", "callbacks", "optimizer_states")


class CheckpointIdentity(Callback):
    """Stores ``identity`` (e.g. scene, method, preset) in every checkpoint, under ``callbacks``."""

    def __init__(self, identity: dict[str, str]):
        self.identity = dict(identity)

    def state_dict(self) -> dict[str, str]:
        return dict(self.identity)


def load_checkpoint(path: Path) -> dict[str, Any]:
    """``path`` loaded with ``weights_only=True`` (passed explicitly, so that no environment variable makes
    it unpickle code), holding the keys Lightning resumes from."""
    try:
        with warnings.catch_warnings():   # torch's notes on a foreign pickle: the error line says it all
            warnings.simplefilter("ignore")
            ckpt = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:   # truncated, random bytes, or a pickle of something other than weights
        raise PnmpError(f"{path}: not a readable checkpoint ({type(exc).__name__}); train without --resume") from None
    missing = [k for k in LIGHTNING_KEYS if not isinstance(ckpt, dict) or k not in ckpt]
    if missing:
        raise PnmpError(f"{path}: not a Lightning checkpoint (no {', '.join(missing)}); train without --resume")
    return ckpt


def check_identity(path: Path, ckpt: dict[str, Any], identity: dict[str, str]) -> None:
    """The checkpoint was written by a run of this ``identity``."""
    recorded = ckpt["callbacks"].get(CheckpointIdentity.__qualname__) if isinstance(ckpt["callbacks"], dict) else None
    for key, want in identity.items():
        got = recorded.get(key) if isinstance(recorded, dict) else None
        if got != want:
            raise PnmpError(f"{path}: written by a run with {key} {short_repr(got)}, this run's is {want!r} "
                            f"(resume with the same {key}, or train without --resume)")


def check_weights(path: Path, ckpt: dict[str, Any], expected: dict[str, torch.Tensor]) -> None:
    """The checkpoint holds weights of the same names and shapes as ``expected``, all finite."""
    state = ckpt["state_dict"]
    if not isinstance(state, dict) or set(state) != set(expected):
        raise PnmpError(f"{path}: state_dict: not the weights of this model; train without --resume")
    for name, want in expected.items():
        got = state[name]
        if not isinstance(got, torch.Tensor) or got.shape != want.shape:
            shape = tuple(got.shape) if isinstance(got, torch.Tensor) else type(got).__name__
            raise PnmpError(f"{path}: state_dict.{name}: shape {shape}, this model's is {tuple(want.shape)}; "
                            f"train without --resume")
    bad = nonfinite_weights(state)
    if bad:
        raise PnmpError(f"{path}: state_dict.{bad[0]}: weights not finite; train without --resume")


def check_checkpoint(path: Path, identity: dict[str, str], expected: dict[str, torch.Tensor]) -> None:
    """A one-line error unless ``path`` can continue the run of ``identity`` whose module has the
    weights ``expected`` (names and shapes)."""
    if not path.is_file():
        raise PnmpError(f"{path}: no checkpoint to resume from (train without --resume first)")
    ckpt = load_checkpoint(path)
    check_identity(path, ckpt, identity)
    check_weights(path, ckpt, expected)
