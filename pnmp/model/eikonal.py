"""The factored Eikonal equation: travel time, speed and its viscosity term from the tau jet.

With T = |D| / tau and D = q_this - q_other at either end,
  grad T = D / (|D| tau) - |D| grad tau / tau^2,
  1/S = |grad T| + eps * lap(tau) = sqrt(tau^2 - 2 tau D.grad tau + |D|^2 |grad tau|^2) / tau^2 + eps lap tau.
"""

from __future__ import annotations

import torch
from torch import Tensor

from pnmp.model.jets import Jet

MIN_INV_SPEED = 1e-4


def inverse_speeds(j: Jet, xs: Tensor, xg: Tensor, eps: float) -> tuple[Tensor, Tensor]:
    """1/S at the start and at the goal, guarded to stay above MIN_INV_SPEED."""
    d = xs.shape[1]
    tau = j.v[:, 0]
    grad = j.g[:, :, 0]
    out = []
    for end, diff in ((0, xs - xg), (1, xg - xs)):
        gt = grad[:, end * d : (end + 1) * d]
        sq = tau * tau - 2 * tau * (diff * gt).sum(1) + (diff * diff).sum(1) * (gt * gt).sum(1)
        inv = torch.sqrt(sq.clamp_min(1e-12)) / (tau * tau)
        if eps:
            inv = inv + eps * j.l[:, end, 0]
        out.append(inv.clamp_min(MIN_INV_SPEED))
    return out[0], out[1]
