"""The run's ``model`` section: the time field's network (``pnmp.model.network``)."""

from __future__ import annotations

from pydantic import Field

from pnmp.schema import Seed, Strict


class ModelConfig(Strict):
    fourier_features: int = Field(128, ge=1, le=4096)
    fourier_std: float = Field(0.5, gt=0)
    encoder_width: int = Field(128, ge=1, le=4096)
    encoder_blocks: int = Field(2, ge=0, le=64)
    generator_blocks: int = Field(3, ge=0, le=64)
    softplus_beta: float = Field(10.0, gt=0)
    smooth_scale: float = Field(10.0, gt=0)
    tau_scale: float = Field(0.1, gt=0)
    per_environment: bool = False   # one network per environment (NTFields) instead of one for all
    seed: Seed = 0
