"""P-NTFields (Ni & Qureshi, RSS 2023): the viscosity-regularised Eikonal loss on speeds scheduled by alpha.

Per pair: S*_a/S + S/S*_a at both ends, minus 4, with 1/S = |grad T| + eps lap(tau) from the exact
forward-mode jets (``pnmp.model.eikonal``), eps = viscosity x train.viscosity_scale (presets that compress
the schedule raise the scale). Its ablations are configs: ``viscosity: 0`` and a constant schedule.
"""

from __future__ import annotations

from pydantic import Field
from torch import Tensor, nn

from pnmp.methods import Batch, LearnedMethod, ratio_penalty, register, scheduled_speed
from pnmp.methods.method_config import MethodConfig
from pnmp.model.eikonal import inverse_speeds


def pntfields_loss(inv_s: Tensor, inv_g: Tensor, target_s: Tensor, target_g: Tensor) -> Tensor:
    """Per pair: S*/S + S/S* at both ends, minus 4 (zero exactly when S = S*); with 1/S predicted,
    S*/S = S* (1/S)."""
    return ratio_penalty(target_s * inv_s) + ratio_penalty(target_g * inv_g)


@register("pntfields")
class PNTFields(LearnedMethod):
    class Config(MethodConfig):
        viscosity: float = Field(1e-3, ge=0)   # eps of the Laplacian term, before train.viscosity_scale

    def loss(self, field: nn.Module, batch: Batch, alpha: float) -> Tensor:
        xs, xg, env = batch["starts"], batch["goals"], batch["env"]
        eps = self.cfg.viscosity * self.train.viscosity_scale
        jet = field.tau_jet(xs, xg, env, order=2 if eps > 0 else 1)
        inv_s, inv_g = inverse_speeds(jet, xs, xg, eps)
        target_s, target_g = (scheduled_speed(batch[k], alpha) for k in ("speed_start", "speed_goal"))
        return pntfields_loss(inv_s, inv_g, target_s, target_g).mean()
