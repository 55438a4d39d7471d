"""tau and its gradient at both ends for the planner: the network's forward pass and one hand-written
reverse pass, with no autograd, no second order and no per-layer jets.

tau is one number per query, so its gradient with respect to all 2d inputs costs one backward sweep of
row vectors: for y = W x + b, dL/dx = W^T dL/dy; for y = softplus_beta(u) = log(1 + e^(beta u)) / beta,
dL/du = sigmoid(beta u) dL/dy; for the residual block y = softplus(x + W2 softplus(W1 x + b1) + b2) the
skip adds dL/dx once more. The symmetric combination [smax, smin](a, b) passes dL/da = p dL/dsmax +
(1 - p) dL/dsmin (and b with p and 1 - p swapped), p = sigmoid(k (a - b)); the Fourier features
[sin z, cos z], z = 2 pi x B, pass dL/dx = (cos z dL/dsin - sin z dL/dcos) (2 pi B)^T. The result equals
the order-1 jet of ``TimeField.tau_jet`` (tests/test_planning_pass.py) at about a third of its
arithmetic in 2-D and 3-D and a ninth for an arm, since the jet carries d derivative rows per layer.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import Tensor

from pnmp.model.jets import Jet
from pnmp.model.network import PerEnvironmentField, ResidualBlock, TimeField

Tape = list[Tensor]   # the softplus slopes of the forward pass, in order, for the reverse sweep


class _Linear:
    """y = x W^T + b as one addmm, with W and b scaled by ``w_scale`` and ``b_scale`` and detached."""

    def __init__(self, layer: torch.nn.Linear, w_scale: float = 1.0, b_scale: float = 1.0):
        self.weight = (w_scale * layer.weight).detach()
        self.weight_t = self.weight.t().contiguous()
        self.bias = (b_scale * layer.bias).detach()

    def __call__(self, x: Tensor) -> Tensor:
        return torch.addmm(self.bias, x, self.weight_t)


def _softplus(u: Tensor, tape: Tape) -> Tensor:
    """softplus(u) = log(1 + e^u), recording its slope sigmoid(u) on the tape."""
    tape.append(torch.sigmoid(u))
    return F.softplus(u)


class _Field:
    """The planning pass of one TimeField, with its constants folded into the weights (a Python number in a
    tensor operation costs a conversion on every call).

    Hidden states are held as H = beta h (softplus_beta(u) = softplus(beta u) / beta), so a layer between
    two activations keeps its weight and takes beta b as its bias; the encoder's last layer returns
    A = k a (k the combination's sharpness: smax = logaddexp(A, B) / k, smin = (A + B) / k - smax), and the
    generator's last returns Y = s y, tau = sigmoid(Y) (s = tau_scale)."""

    def __init__(self, field: TimeField):
        cfg = field.cfg
        beta, k = cfg.softplus_beta, cfg.smooth_scale
        self.w = (2 * math.pi * field.fourier_b).detach()           # (envs, d, m): dz/dx
        self.c = torch.tensor(beta / k, dtype=self.w.dtype, device=self.w.device)
        self.encoder_in = _Linear(field.encoder_in, beta, beta)
        self.encoder_blocks = [self._block(b, beta) for b in field.encoder_blocks]
        self.encoder_out = _Linear(field.encoder_out, k / beta, k)
        self.generator_blocks = [self._block(b, beta) for b in field.generator_blocks]
        self.generator_hidden = _Linear(field.generator_hidden, 1.0, beta)
        self.generator_out = _Linear(field.generator_out, cfg.tau_scale / beta, cfg.tau_scale)

    @staticmethod
    def _block(block: ResidualBlock, beta: float) -> tuple[_Linear, _Linear]:
        return _Linear(block.inner, 1.0, beta), _Linear(block.outer, 1.0, beta)

    @staticmethod
    def _forward_blocks(h: Tensor, blocks: list, tape: Tape) -> Tensor:
        """H <- softplus(H + W2 softplus(W1 H + beta b1) + beta b2) per block."""
        for inner, outer in blocks:
            h = _softplus(outer(_softplus(inner(h), tape)) + h, tape)
        return h

    @staticmethod
    def _backward_blocks(g: Tensor, blocks: list, tape: Tape) -> Tensor:
        """dL/dH <- dL/dU + ((dL/dU W2) sigmoid(U1)) W1, with dL/dU = sigmoid(U2) dL/dH, per block."""
        for inner, outer in reversed(blocks):
            g = g * tape.pop()
            g = g + torch.mm(torch.mm(g, outer.weight) * tape.pop(), inner.weight)
        return g

    def _encode(self, x: Tensor, w: Tensor, tape: Tape) -> tuple[Tensor, Tensor, Tensor]:
        z = torch.mm(x, w) if w.dim() == 2 else torch.bmm(x[:, None], w)[:, 0]   # (N, m)
        sin, cos = torch.sin(z), torch.cos(z)
        h = _softplus(self.encoder_in(torch.cat([sin, cos], 1)), tape)
        return self.encoder_out(self._forward_blocks(h, self.encoder_blocks, tape)), sin, cos

    def _encode_backward(self, g: Tensor, w: Tensor, sin: Tensor, cos: Tensor, tape: Tape) -> Tensor:
        g = self._backward_blocks(torch.mm(g, self.encoder_out.weight), self.encoder_blocks, tape)
        g_sin, g_cos = torch.mm(g * tape.pop(), self.encoder_in.weight).chunk(2, 1)
        g_z = g_sin * cos - g_cos * sin
        return torch.mm(g_z, w.t()) if w.dim() == 2 else torch.bmm(g_z[:, None], w.transpose(1, 2))[:, 0]

    def __call__(self, xs: Tensor, xg: Tensor, env: Tensor) -> Jet:
        n = len(xs)
        w = self.w[0] if len(self.w) == 1 else self.w[torch.cat([env, env])]   # one environment: (d, m)
        enc_tape: Tape = []
        enc, sin, cos = self._encode(torch.cat([xs, xg]), w, enc_tape)
        a, b = enc[:n], enc[n:]
        smax = torch.logaddexp(a, b)
        p = torch.sigmoid(a - b)                                    # d smax / dA
        tape: Tape = []
        h = self._forward_blocks(torch.cat([smax, a + b - smax], 1) * self.c, self.generator_blocks, tape)
        tau = torch.sigmoid(self.generator_out(_softplus(self.generator_hidden(h), tape)))
        g = (tau - tau * tau) * self.generator_out.weight            # dtau / dH of the hidden layer
        g = self._backward_blocks(torch.mm(g * tape.pop(), self.generator_hidden.weight), self.generator_blocks, tape)
        g_max, g_min = (g * self.c).chunk(2, 1)
        g_enc = p * (g_max - g_min)
        g_x = self._encode_backward(torch.cat([g_min + g_enc, g_max - g_enc]), w, sin, cos, enc_tape)
        return Jet(tau, torch.cat([g_x[:n], g_x[n:]], 1)[:, :, None])


class _Members:
    """One planning pass per member of a PerEnvironmentField, each answering its own environment's rows."""

    def __init__(self, field: PerEnvironmentField):
        self.members = [_Field(m) for m in field.members]

    def __call__(self, xs: Tensor, xg: Tensor, env: Tensor) -> Jet:
        v = xs.new_empty(len(xs), 1)
        g = xs.new_empty(len(xs), 2 * xs.shape[1], 1)
        for e, member in enumerate(self.members):
            idx = (env == e).nonzero()[:, 0]
            if len(idx):
                jet = member(xs[idx], xg[idx], torch.zeros_like(idx))
                v[idx], g[idx] = jet.v, jet.g
        return Jet(v, g)


def planning_pass(field: torch.nn.Module):
    """(xs, xg, env) -> the order-1 jet of tau: values (N, 1), gradient (N, 2d, 1) in (start, goal) order;
    for another kind of field, its own ``tau_jet``. The weights are read once: build it after training."""
    if isinstance(field, PerEnvironmentField):
        return _Members(field)
    if isinstance(field, TimeField):
        return _Field(field)
    return lambda xs, xg, env: field.tau_jet(xs, xg, env, order=1)
