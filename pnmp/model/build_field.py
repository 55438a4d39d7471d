"""The network a model config asks for: a TimeField, one per environment, or an environment-conditioned one."""

from __future__ import annotations

from pnmp.model.conditioned_network import ConditionedField
from pnmp.model.model_config import ModelConfig
from pnmp.model.network import PerEnvironmentField, TimeField


def build_field(dim: int, n_envs: int, cfg: ModelConfig) -> TimeField | PerEnvironmentField:
    """The network ``cfg`` asks for (an environment-conditioned one is conditioned on a scene's environments,
    ``pnmp.model.conditioned_network.condition``, before it answers)."""
    if cfg.environment != "index":
        return ConditionedField(dim, n_envs, cfg)
    return PerEnvironmentField(dim, n_envs, cfg) if cfg.per_environment else TimeField(dim, n_envs, cfg)
