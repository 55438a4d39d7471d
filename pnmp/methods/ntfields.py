"""NTFields (Ni & Qureshi, ICLR 2023): its L1 loss on square-root speed ratios, without viscosity; its
config adds one network per environment and no progressive schedule."""

from __future__ import annotations

from torch import Tensor, nn

from pnmp.methods import Batch, LearnedMethod, register, scheduled_speed
from pnmp.model.eikonal import inverse_speeds


def ntfields_loss(inv_s: Tensor, inv_g: Tensor, target_s: Tensor, target_g: Tensor) -> Tensor:
    """Per pair: |1 - sqrt(S/S*)| + |1 - sqrt(S*/S)| at both ends."""
    out = 0
    for inv, target in ((inv_s, target_s), (inv_g, target_g)):
        root = (target * inv).sqrt()   # sqrt(S*/S)
        out = out + (1 - 1 / root).abs() + (1 - root).abs()
    return out


@register("ntfields")
class NTFields(LearnedMethod):
    def loss(self, field: nn.Module, batch: Batch, alpha: float) -> Tensor:
        xs, xg, env = batch["starts"], batch["goals"], batch["env"]
        inv_s, inv_g = inverse_speeds(field.tau_jet(xs, xg, env, order=1), xs, xg, 0.0)
        target_s, target_g = (scheduled_speed(batch[k], alpha) for k in ("speed_start", "speed_goal"))
        return ntfields_loss(inv_s, inv_g, target_s, target_g).mean()
