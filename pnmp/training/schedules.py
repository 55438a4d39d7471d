"""The progressive speed schedule alpha(epoch) of P-NTFields."""

from __future__ import annotations

import math

from pnmp.training_config import AlphaConfig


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
