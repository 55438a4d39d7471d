"""Learned methods as plug-ins: each module here registers one method type with ``@register("type")``.

A method type is a :class:`LearnedMethod` subclass with its config model (a
:class:`~pnmp.methods.method_config.MethodConfig` subclass: the fields its YAML may set), its loss on a batch
and the data stages it trains on. A method config (``conf/methods/<name>.yaml``) names its ``type``; several
configs of one type are its variants (the P-NTFields ablations). A new method is one module here (or in
another package, through the ``pnmp.methods`` entry-point group) plus one YAML.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

from pnmp.methods.method_config import MethodConfig
from pnmp.registry import Registry
from pnmp.scenes import Scene
from pnmp.training_config import TrainConfig

if TYPE_CHECKING:   # a run's config names its method's config model: the registry imports without torch
    from torch import Tensor, nn

Batch = dict[str, "Tensor"]   # starts, goals, env and the targets the method's data stages wrote


class LearnedMethod:
    """One learned method: built from its config, the run's training config and the scene; ``loss`` is
    the mean training loss of a batch for the field at the current alpha of the speed schedule."""

    Config: ClassVar[type[MethodConfig]] = MethodConfig
    data_stages: ClassVar[tuple[str, ...]] = ("sample", "label")   # whose outputs it trains on

    def __init__(self, cfg: MethodConfig, train: TrainConfig, scene: Scene):
        self.cfg, self.train = cfg, train

    @classmethod
    def unsupported(cls, scene: Scene) -> str | None:
        """Why the method cannot train on ``scene``, or None where it can."""
        return None

    def loss(self, field: nn.Module, batch: Batch, alpha: float) -> Tensor:
        raise NotImplementedError


def ratio_penalty(r: Tensor) -> Tensor:
    """r + 1/r - 2 for a ratio r = prediction / target: zero exactly at r = 1, alike for r and 1/r."""
    return r + 1 / r - 2


def scheduled_speed(speed: Tensor, alpha: float) -> Tensor:
    """The speed trained to at this alpha: S_alpha = alpha S* + 1 - alpha (the paper's progressive
    schedule), 1 in free space and S* at alpha = 1."""
    return alpha * speed + 1 - alpha


_METHODS = Registry("method type", __name__, entry_points="pnmp.methods")
register = _METHODS.register


def method_type(kind: str, where: str) -> type[LearnedMethod]:
    """The registered method type ``kind``; a one-line error at ``where`` listing the known ones."""
    return _METHODS.get(kind, where)


def make_method(cfg: MethodConfig, train: TrainConfig, scene: Scene) -> LearnedMethod:
    """The method a validated config asks for."""
    return method_type(cfg.type, f"method {cfg.name}: type")(cfg, train, scene)
