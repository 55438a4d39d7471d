"""Training losses on predicted and target speeds at both ends of each pair."""

from __future__ import annotations

from torch import Tensor


def ratio_penalty(r: Tensor) -> Tensor:
    """r + 1/r - 2 for a ratio r = prediction / target: zero exactly at r = 1, alike for r and 1/r."""
    return r + 1 / r - 2


def pntfields_loss(inv_s: Tensor, inv_g: Tensor, target_s: Tensor, target_g: Tensor) -> Tensor:
    """Per pair: S*/S + S/S* at both ends, minus 4 (zero exactly when S = S*); with 1/S predicted,
    S*/S = S* (1/S)."""
    return ratio_penalty(target_s * inv_s) + ratio_penalty(target_g * inv_g)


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
