"""The compiled pass's view of a TimeField: its layers walked in order and checked against the ones the
kernels compute, their constants folded into the weights.

Hidden states are held as H = beta h (softplus_beta(u) = softplus(beta u) / beta), so a layer between two
activations keeps its weight and takes beta b as its bias; the encoder's last layer returns A = k a (k the
combination's sharpness: smax = logaddexp(A, B) / k, smin = (A + B) / k - smax), the generator takes
c [k smax, k smin] with c = beta / k, and its last layer returns Y = s y, tau = sigmoid(Y) (s = tau_scale).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from torch import nn

from pnmp.model.network import ResidualBlock, TimeField

# the module's children in order, as the kernels compute them: a Linear, or a list of residual blocks
LAYOUT = (("encoder_in", nn.Linear), ("encoder_blocks", nn.ModuleList), ("encoder_out", nn.Linear),
          ("generator_blocks", nn.ModuleList), ("generator_hidden", nn.Linear), ("generator_out", nn.Linear))
BLOCK_LAYOUT = (("inner", nn.Linear), ("outer", nn.Linear))
# the ModelConfig options whose meaning the kernels follow (the rest of a config refuses the network);
# environment and encoding as a TimeField has them (index; an environment-conditioned field is refused as
# another class)
KNOWN_OPTIONS = {"fourier_features", "fourier_std", "encoder_width", "encoder_blocks", "generator_blocks",
                 "softplus_beta", "smooth_scale", "tau_scale", "per_environment", "environment", "encoding", "seed"}


class UnsupportedNetwork(ValueError):
    """A network with a layer, a buffer or an option that the compiled kernels do not compute."""


@dataclass
class FoldedNetwork:
    """The layers (weight (out, in), bias (out,)) in the kernels' order: encoder_in, the encoder blocks'
    (inner, outer), encoder_out, the generator blocks', generator_hidden, generator_out; all float32."""

    layers: list[tuple[np.ndarray, np.ndarray]]
    fourier: np.ndarray   # (envs, d, m): 2 pi B_e, dz/dx
    n_enc: int
    n_gen: int
    c: np.float32         # beta / k


def _children(module: nn.Module, layout: tuple, where: str) -> list[nn.Module]:
    """The children of ``module`` if they are exactly ``layout`` (names and types, Linear with a bias)."""
    children = list(module.named_children())
    for i, (name, child) in enumerate(children):
        want = layout[i] if i < len(layout) else None
        if want is None or name != want[0] or type(child) is not want[1]:
            raise UnsupportedNetwork(f"compiled backend: {where}{name}: a {type(child).__name__} it does not compute")
        if isinstance(child, nn.Linear) and child.bias is None:
            raise UnsupportedNetwork(f"compiled backend: {where}{name}: a Linear without a bias")
    if len(children) < len(layout):
        raise UnsupportedNetwork(f"compiled backend: {where}{layout[len(children)][0]}: missing")
    return [child for _, child in children]


def _blocks(blocks: nn.ModuleList, where: str) -> list[tuple[nn.Linear, nn.Linear]]:
    for i, block in enumerate(blocks):
        if type(block) is not ResidualBlock:
            raise UnsupportedNetwork(f"compiled backend: {where}.{i}: a {type(block).__name__} it does not compute")
    return [tuple(_children(b, BLOCK_LAYOUT, f"{where}.{i}.")) for i, b in enumerate(blocks)]


def folded_layers(field: TimeField) -> FoldedNetwork:
    """The layers of ``field``, folded; raises UnsupportedNetwork naming the first part it does not know."""
    if type(field) is not TimeField:
        raise UnsupportedNetwork(f"compiled backend: a {type(field).__name__}, not a TimeField")
    unknown = sorted(set(type(field.cfg).model_fields) - KNOWN_OPTIONS)
    if unknown:
        raise UnsupportedNetwork(f"compiled backend: model.{unknown[0]}: an option it does not compute")
    buffers = [name for name, _ in field.named_buffers(recurse=False)]
    if buffers != ["fourier_b"]:
        raise UnsupportedNetwork(f"compiled backend: buffers {buffers}: expected only fourier_b")
    enc_in, enc_blocks, enc_out, gen_blocks, gen_hidden, gen_out = _children(field, LAYOUT, "")
    cfg = field.cfg
    beta, k, s = cfg.softplus_beta, cfg.smooth_scale, cfg.tau_scale

    def fold(layer: nn.Linear, w_scale: float, b_scale: float) -> tuple[np.ndarray, np.ndarray]:
        return ((w_scale * layer.weight).detach().cpu().numpy().astype(np.float32),
                (b_scale * layer.bias).detach().cpu().numpy().astype(np.float32))

    def blocks(mods: nn.ModuleList, where: str) -> list[tuple[np.ndarray, np.ndarray]]:
        return [fold(layer, 1.0, beta) for pair in _blocks(mods, where) for layer in pair]

    layers = [fold(enc_in, beta, beta), *blocks(enc_blocks, "encoder_blocks"), fold(enc_out, k / beta, k),
              *blocks(gen_blocks, "generator_blocks"), fold(gen_hidden, 1.0, beta), fold(gen_out, s / beta, s)]
    fourier = (2 * math.pi * field.fourier_b).detach().cpu().numpy().astype(np.float32)
    return FoldedNetwork(layers, np.ascontiguousarray(fourier), len(enc_blocks), len(gen_blocks),
                         np.float32(beta / k))
