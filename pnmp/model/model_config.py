"""The run's ``model`` section: the time field's network (``pnmp.model.network``)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, PositiveFloat

from pnmp.schema import Seed, Strict


class EncodingConfig(Strict):
    """How an environment-conditioned field (``model.environment`` other than ``index``) reads its world:
    the scene's signed distance sampled once per environment on a grid (``pnmp.model.distance_grid``)."""

    grid: int = Field(32, ge=4, le=256)   # grid nodes per axis over [-0.5, 0.5]^dim
    radii: list[PositiveFloat] = Field([0.05, 0.15], min_length=1, max_length=8)   # offsets along +-each axis at which d is read
    distance_scale: float = Field(0.1, gt=0)   # distances are divided by this before the network reads them
    # a robot's features (its clearance, pnmp.model.robot_clearances): the step h of their gradient's central
    # differences, in normalised joint units
    difference_step: float = Field(0.005, gt=0, le=0.1)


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
    # what tells environments apart: index, a Fourier matrix per environment of the training scene (the model
    # answers those environments only); local_distance, the scene's distance at fixed offsets around each
    # end, read from the environment's distance grid (the model plans in any scene of its dim)
    environment: Literal["index", "local_distance"] = "index"
    encoding: EncodingConfig = EncodingConfig()
    seed: Seed = 0
