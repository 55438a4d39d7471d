"""Training losses on predicted and target speeds at both ends of each pair."""

from __future__ import annotations

from torch import Tensor


def pntfields_loss(inv_s: Tensor, inv_g: Tensor, target_s: Tensor, target_g: Tensor) -> Tensor:
    """Per pair: S*/S + S/S* at both ends, minus 4 (zero exactly when S = S*); with 1/S predicted,
    S*/S = S* (1/S) and S/S* = 1 / (S* (1/S))."""
    r_s = target_s * inv_s
    r_g = target_g * inv_g
    return r_s + 1 / r_s + r_g + 1 / r_g - 4


def ntfields_loss(inv_s: Tensor, inv_g: Tensor, target_s: Tensor, target_g: Tensor) -> Tensor:
    """NTFields (Ni & Qureshi, ICLR 2023), per pair: |1 - sqrt(S/S*)| + |1 - sqrt(S*/S)| at both ends."""
    out = 0
    for inv, target in ((inv_s, target_s), (inv_g, target_g)):
        root = (target * inv).sqrt()   # sqrt(S*/S)
        out = out + (1 - 1 / root).abs() + (1 - root).abs()
    return out


def supervised_time_loss(tau: Tensor, tau_target: Tensor) -> Tensor:
    """Regression on expert travel times, |T / T_expert - 1| = |tau_expert / tau - 1| per pair (a relative
    error, so short and long pairs weigh alike)."""
    return (tau_target / tau - 1).abs()


LOSSES = {"pntfields": pntfields_loss, "ntfields": ntfields_loss}
