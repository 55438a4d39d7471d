"""The P-NTFields time-field network.

Each point q is encoded as Fourier features [sin, cos](2 pi q B_e), with B_e a fixed (d x m) matrix per
environment e (the environment's code, stored in the model's buffers) with entries N(0, std^2), then by an encoder MLP with residual blocks. The two encodings are combined symmetrically as
[smax(f_s, f_g), smin(f_s, f_g)], so tau(q_s, q_g) = tau(q_g, q_s), and a generator MLP maps them to
tau = sigmoid(0.1 y) in (0, 1). The travel time is T(q_s, q_g) = |q_g - q_s| / tau.
"""

from __future__ import annotations

import math

import torch
from torch import Tensor, nn

import pnmp.model.jets as jets
from pnmp.model.jets import Jet
from pnmp.model.model_config import ModelConfig


class ResidualBlock(nn.Module):
    """y = act(x + W2 act(W1 x + b1) + b2)."""

    def __init__(self, width: int):
        super().__init__()
        self.inner = nn.Linear(width, width)
        self.outer = nn.Linear(width, width)

    def jet(self, j: Jet, beta: float) -> Jet:
        h = jets.softplus(jets.linear(j, self.inner), beta)
        return jets.softplus(jets.add(jets.linear(h, self.outer), j), beta)


def travel_time_from_tau(a: Tensor, b: Tensor, tau: Tensor) -> Tensor:
    """T(a, b) = |b - a| / tau over the last axis (a and b broadcast against each other)."""
    return (b - a).norm(dim=-1) / tau


class TravelTimes:
    """T from a field's tau (its forward) and ``tau_rows``, for TimeField and PerEnvironmentField."""

    def tau_candidates(self, cand: Tensor, other: Tensor, env: Tensor) -> Tensor:
        """tau(q'_k, other) for K candidates per row, cand (N, K, d), other (N, d) -> (N, K) (``tau_rows``)."""
        n, k, d = cand.shape
        rows = torch.arange(n, device=cand.device).repeat_interleave(k)
        return self.tau_rows(cand.reshape(-1, d), rows, other, env).reshape(n, k)

    def travel_time(self, xs: Tensor, xg: Tensor, env: Tensor) -> Tensor:
        """T(q_s, q_g) = |q_g - q_s| / tau(q_s, q_g), shape (N,)."""
        return travel_time_from_tau(xs, xg, self(xs, xg, env))

    def travel_time_candidates(self, cand: Tensor, other: Tensor, env: Tensor) -> Tensor:
        """T(q'_k, other) = |other - q'_k| / tau(q'_k, other) for candidates (N, K, d), other (N, d) -> (N, K)."""
        return travel_time_from_tau(cand, other[:, None], self.tau_candidates(cand, other, env))


class TimeField(TravelTimes, nn.Module):
    def __init__(self, dim: int, n_envs: int, cfg: ModelConfig, extra_inputs: int = 0):
        """``extra_inputs``: features a subclass's :meth:`_first_layer` reads beside the Fourier features."""
        super().__init__()
        self.dim, self.n_envs, self.cfg = dim, n_envs, cfg
        w, m = cfg.encoder_width, cfg.fourier_features
        gen = torch.Generator().manual_seed(cfg.seed)
        self.register_buffer("fourier_b", torch.randn(n_envs, dim, m, generator=gen) * cfg.fourier_std)
        self.encoder_in = nn.Linear(2 * m + extra_inputs, w)
        self.encoder_blocks = nn.ModuleList(ResidualBlock(w) for _ in range(cfg.encoder_blocks))
        self.encoder_out = nn.Linear(w, w)
        self.generator_blocks = nn.ModuleList(ResidualBlock(2 * w) for _ in range(cfg.generator_blocks))
        self.generator_hidden = nn.Linear(2 * w, w)
        self.generator_out = nn.Linear(w, 1)
        self.reset_parameters(gen)

    def reset_parameters(self, gen: torch.Generator) -> None:
        """Uniform(-2/sqrt(fan_in), 2/sqrt(fan_in)) for weights and biases, as in the P-NTFields code."""
        for mod in self.modules():
            if isinstance(mod, nn.Linear):
                bound = 2.0 / math.sqrt(mod.weight.shape[1])
                with torch.no_grad():
                    mod.weight.uniform_(-bound, bound, generator=gen)
                    mod.bias.uniform_(-bound, bound, generator=gen)

    def _first_layer(self, x: Tensor, env: Tensor, order: int) -> Jet:
        """The encoder's first layer before its activation: W [sin, cos](2 pi x B_env) + b."""
        return jets.linear(jets.fourier(x, self.fourier_b[env], order), self.encoder_in)

    def _encode(self, x: Tensor, env: Tensor, order: int) -> Jet:
        beta = self.cfg.softplus_beta
        j = jets.softplus(self._first_layer(x, env, order), beta)
        for block in self.encoder_blocks:
            j = block.jet(j, beta)
        return jets.linear(j, self.encoder_out)

    def tau_jet(self, xs: Tensor, xg: Tensor, env: Tensor, order: int = 2) -> Jet:
        """tau and, to ``order``, its gradient (N, 2d, 1) and start/goal Laplacians (N, 2, 1)."""
        n = xs.shape[0]
        enc = self._encode(torch.cat([xs, xg]), torch.cat([env, env]), order)
        return self._generate(*jets.split(enc, n))

    def tau_rows(self, points: Tensor, rows: Tensor, other: Tensor, env: Tensor) -> Tensor:
        """tau(points_m, other_{rows_m}) in environment env_{rows_m}, shape (M,), for points (M, d), rows (M,),
        other (N, d), env (N,): each row's other end is encoded once, however many points pair with it."""
        enc_points = self._encode(points, env[rows], 0)
        enc_other = Jet(self._encode(other, env, 0).v[rows])
        return self._generate(enc_points, enc_other).v[:, 0]

    def _generate(self, enc_a: Jet, enc_b: Jet) -> Jet:
        j = jets.smooth_max_min(enc_a, enc_b, self.cfg.smooth_scale)
        beta = self.cfg.softplus_beta
        for block in self.generator_blocks:
            j = block.jet(j, beta)
        j = jets.softplus(jets.linear(j, self.generator_hidden), beta)
        return jets.sigmoid_scaled(jets.linear(j, self.generator_out), self.cfg.tau_scale)

    def forward(self, xs: Tensor, xg: Tensor, env: Tensor) -> Tensor:
        """tau(q_s, q_g) for environment indices ``env``, shape (N,)."""
        return self.tau_jet(xs, xg, env, order=0).v[:, 0]


class PerEnvironmentField(TravelTimes, nn.Module):
    """One TimeField per environment, as NTFields trains one model per scene: environment e is answered by
    member e (seeded ``seed + e``). Trained together, the members share nothing: each one's gradient comes
    from its own environment's pairs only."""

    def __init__(self, dim: int, n_envs: int, cfg: ModelConfig):
        super().__init__()
        self.dim, self.n_envs, self.cfg = dim, n_envs, cfg
        self.members = nn.ModuleList(
            TimeField(dim, 1, cfg.model_copy(update={"seed": cfg.seed + e})) for e in range(n_envs))

    def tau_jet(self, xs: Tensor, xg: Tensor, env: Tensor, order: int = 2) -> Jet:
        parts = []
        for e, member in enumerate(self.members):
            idx = (env == e).nonzero()[:, 0]
            if len(idx):
                parts.append((idx, member.tau_jet(xs[idx], xg[idx], torch.zeros_like(idx), order)))
        fields = [[j[k] for _, j in parts] for k in range(3)]
        order_back = torch.argsort(torch.cat([idx for idx, _ in parts]))
        return Jet(*[torch.cat(f)[order_back] if f[0] is not None else None for f in fields])

    def forward(self, xs: Tensor, xg: Tensor, env: Tensor) -> Tensor:
        return self.tau_jet(xs, xg, env, order=0).v[:, 0]

    def tau_rows(self, points: Tensor, rows: Tensor, other: Tensor, env: Tensor) -> Tensor:
        out = points.new_empty(len(points))
        local = torch.empty_like(env)   # each row's index among its member's rows
        for e, member in enumerate(self.members):
            idx = (env == e).nonzero()[:, 0]
            mine = (env[rows] == e).nonzero()[:, 0]
            if len(mine):
                local[idx] = torch.arange(len(idx), device=env.device)
                out[mine] = member.tau_rows(points[mine], local[rows[mine]], other[idx], torch.zeros_like(idx))
        return out
