"""Exact forward-mode propagation of value, input gradient and Laplacian through the network's layers.

A :class:`Jet` carries, for a batch of N inputs with K input coordinates split into G equal groups,
  v: (N, F)     the values,
  g: (N, K, F)  d v / d x_k,
  l: (N, G, F)  sum over k in group of d^2 v / d x_k^2  (the Laplacian restricted to that group).
The time field needs G = 2: the Laplacian at the start and at the goal separately. ``g`` and ``l`` are
``None`` when the order asked for does not need them (0: value, 1: + gradient, 2: + Laplacian).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import torch
import torch.nn.functional as F
from torch import Tensor


class Jet(NamedTuple):
    v: Tensor
    g: Tensor | None = None
    l: Tensor | None = None


def group_square_sum(g: Tensor, groups: int) -> Tensor:
    """sum_{k in group} g_k^2, shape (N, G, F)."""
    n, k, f = g.shape
    return (g * g).reshape(n, groups, k // groups, f).sum(2)


def linear(j: Jet, layer: torch.nn.Linear) -> Jet:
    """y = W x + b: gradient and Laplacian are mapped by W alone."""
    w = layer.weight
    return Jet(
        F.linear(j.v, w, layer.bias),
        None if j.g is None else F.linear(j.g, w),
        None if j.l is None else F.linear(j.l, w),
    )


def add(a: Jet, b: Jet) -> Jet:
    return Jet(a.v + b.v, None if a.g is None else a.g + b.g, None if a.l is None else a.l + b.l)


def elementwise(j: Jet, f: Tensor, df: Tensor, d2f: Tensor | None) -> Jet:
    """Chain rule for y = f(v): g' = f'(v) g, l' = f'(v) l + f''(v) sum_group g^2."""
    g = None if j.g is None else flush_tiny(df.unsqueeze(1) * j.g)
    lap = None
    if j.l is not None:
        lap = df.unsqueeze(1) * j.l + d2f.unsqueeze(1) * group_square_sum(j.g, j.l.shape[1])
    return Jet(f, g, lap)


TINY = 1e-30


def flush_tiny(t: Tensor) -> Tensor:
    """Zero values below 1e-30 in magnitude. Softplus and sigmoid tails otherwise produce subnormal
    floats, which make CPU matrix products several times slower as training saturates units."""
    return torch.where(t.abs() < TINY, 0.0, t)


def softplus(j: Jet, beta: float) -> Jet:
    """Softplus(beta): f' = sigmoid(beta v), f'' = beta f' (1 - f'); values only for an order-0 jet."""
    if j.g is None:   # softplus > 0: one threshold flushes its subnormal tail (see flush_tiny)
        return Jet(F.threshold(F.softplus(j.v, beta=beta), TINY, 0.0))
    s = flush_tiny(torch.sigmoid(beta * j.v))
    d2 = beta * s * (1 - s) if j.l is not None else None
    return elementwise(j, flush_tiny(F.softplus(j.v, beta=beta)), s, d2)


def sigmoid_scaled(j: Jet, scale: float) -> Jet:
    """y = sigmoid(scale v): f' = scale y (1 - y), f'' = scale^2 y (1 - y)(1 - 2y)."""
    y = torch.sigmoid(scale * j.v)
    dy = scale * y * (1 - y)
    d2 = scale * dy * (1 - 2 * y) if j.l is not None else None
    return elementwise(j, y, dy, d2)


def fourier(x: Tensor, b: Tensor, order: int) -> Jet:
    """Features [sin z, cos z] with z = 2 pi x B; x (N, d), B (N, d, m). One group (the point's d coords).

    dz/dx = 2 pi B is constant, so d sin z = cos z * 2 pi B and lap sin z = -sin z * sum_k (2 pi B_k)^2.
    """
    w = 2 * math.pi * b
    z = torch.einsum("nd,ndm->nm", x, w)
    sin, cos = torch.sin(z), torch.cos(z)
    v = torch.cat([sin, cos], -1)
    g = torch.cat([cos.unsqueeze(1) * w, -sin.unsqueeze(1) * w], -1) if order >= 1 else None
    lap = None
    if order >= 2:
        w2 = (w * w).sum(1)
        lap = torch.cat([-sin * w2, -cos * w2], -1).unsqueeze(1)
    return Jet(v, g, lap)


def smooth_max_min(a: Jet, b: Jet, k: float) -> Jet:
    """Symmetric combination [smax(a, b), smin(a, b)] with smax = logsumexp(k a, k b) / k.

    ``a`` depends on the start only, ``b`` on the goal only (one group each); the result has the start's
    coordinates first, then the goal's (two groups). With p = sigmoid(k (a - b)) and c = k p (1 - p):
    d smax/da = p, d^2 smax/da^2 = c; d smin/da = 1 - p, d^2 smin/da^2 = -c (and symmetrically in b).
    """
    p = torch.sigmoid(k * (a.v - b.v))
    q = 1 - p
    v = torch.cat([torch.logaddexp(k * a.v, k * b.v) / k, -torch.logaddexp(-k * a.v, -k * b.v) / k], -1)
    g = lap = None
    if a.g is not None:
        pu, qu = p.unsqueeze(1), q.unsqueeze(1)
        g = torch.cat([torch.cat([pu * a.g, qu * a.g], -1), torch.cat([qu * b.g, pu * b.g], -1)], 1)
    if a.l is not None:
        c = k * p * q
        sa, sb = (a.g * a.g).sum(1), (b.g * b.g).sum(1)
        la, lb = a.l[:, 0], b.l[:, 0]
        lap = torch.stack(
            [torch.cat([p * la + c * sa, q * la - c * sa], -1), torch.cat([q * lb + c * sb, p * lb - c * sb], -1)],
            1,
        )
    return Jet(v, g, lap)


def split(j: Jet, n: int) -> tuple[Jet, Jet]:
    """Split a batch stacked as [first n; rest] into two jets."""
    def part(t: Tensor | None, sl: slice) -> Tensor | None:
        return None if t is None else t[sl]

    first, rest = slice(0, n), slice(n, None)
    return Jet(j.v[first], part(j.g, first), part(j.l, first)), Jet(j.v[rest], part(j.g, rest), part(j.l, rest))
