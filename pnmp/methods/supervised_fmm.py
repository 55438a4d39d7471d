"""The time-field network regressed on expert FMM travel times (the paper's IEF3D row, without its
point-cloud encoder): what expert data costs. It trains on the ``fmm_data`` stage's pairs."""

from __future__ import annotations

from torch import Tensor, nn

from pnmp.methods import Batch, LearnedMethod, register
from pnmp.scenes import Scene


def supervised_time_loss(tau: Tensor, tau_target: Tensor) -> Tensor:
    """|T / T_expert - 1| = |tau_expert / tau - 1| per pair (a relative error, so short and long pairs
    weigh alike)."""
    return (tau_target / tau - 1).abs()


@register("supervised_fmm")
class SupervisedFMM(LearnedMethod):
    data_stages = ("fmm_data",)

    @classmethod
    def unsupported(cls, scene: Scene) -> str | None:
        """FMM grids a 2-D or 3-D space only (``pnmp fmm-data``)."""
        if scene.dim not in (2, 3):
            return f"trains on FMM travel times, which need a 2-D or 3-D grid; {scene.name} is {scene.dim}-D"
        return None

    def loss(self, field: nn.Module, batch: Batch, alpha: float) -> Tensor:
        xs, xg = batch["starts"], batch["goals"]
        return supervised_time_loss(field(xs, xg, batch["env"]), (xg - xs).norm(dim=1) / batch["time"]).mean()
