"""Training losses on predicted and target speeds at both ends of each pair."""

from __future__ import annotations

from torch import Tensor


def pntfields_loss(inv_s: Tensor, inv_g: Tensor, target_s: Tensor, target_g: Tensor) -> Tensor:
    """Per pair: S*/S + S/S* at both ends, minus 4 (zero exactly when S = S*); with 1/S predicted,
    S*/S = S* (1/S) and S/S* = 1 / (S* (1/S))."""
    r_s = target_s * inv_s
    r_g = target_g * inv_g
    return r_s + 1 / r_s + r_g + 1 / r_g - 4


LOSSES = {"pntfields": pntfields_loss}
