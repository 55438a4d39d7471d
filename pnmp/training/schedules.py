"""The progressive speed schedule alpha(epoch) of P-NTFields."""

from __future__ import annotations

import math

from torch import Tensor

from pnmp.config import AlphaConfig


def paper_alpha(epoch: float, cfg: AlphaConfig) -> float:
    """alpha = clip(0.25 + 0.5 I(u), start, final) with u = epoch / period and I(u) = int_0^u ds / (floor(s) + 1).

    This is the published schedule (period 4000 epochs): alpha holds at 0.5 for half a period, reaches
    0.75 after one period and 1.0 after two, then rises ever slower to 1.07 (at about 2.4 periods).
    Presets compress it by choosing ``period_epochs``.
    """
    if cfg.schedule == "constant":
        return cfg.final
    u = max(0.0, epoch / cfg.period_epochs)
    k = math.floor(u)
    integral = sum(1.0 / i for i in range(1, k + 1)) + (u - k) / (k + 1)
    return min(max(0.25 + 0.5 * integral, cfg.start), cfg.final)


def scheduled_speed(speed: Tensor, alpha: float, blend: str) -> Tensor:
    """The speed trained to at this alpha: the paper's linear S_alpha = alpha S* + 1 - alpha, or the
    geometric S_alpha = S*^alpha. Both are 1 in free space and S* at alpha = 1; below 1, inside an obstacle
    (S* = d_min / d_max) the linear one is about 1 - alpha, the geometric one (d_min / d_max)^alpha, so
    crossing a wall stays dear at every alpha."""
    return alpha * speed + 1 - alpha if blend == "linear" else speed ** alpha
