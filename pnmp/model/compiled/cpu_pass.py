"""The compiled CPU pass of a trained field: built from the module's own layers (``folded_layers``) and
checked against the module's tau and autograd's grad tau at a few points before it is used, so that a
network the kernels do not compute is refused, never answered differently."""

from __future__ import annotations

import numpy as np
import torch

from pnmp.model.compiled.folded_layers import UnsupportedNetwork, folded_layers
from pnmp.model.compiled.kernels import _tau_rows, tau_and_gradient
from pnmp.model.network import PerEnvironmentField, TimeField
from pnmp.model.reference import autograd_tau_gradient

PROBES = 8   # points per check, drawn from a fixed seed in [-0.5, 0.5]^d
PROBE_TOLERANCE = 1e-3   # largest |difference| allowed, relative to the module's largest |tau| or |grad tau|


class CpuPass:
    """(xs, xg, env) numpy -> tau (N,) and its gradient (N, 2d), float32, for one TimeField on the CPU;
    ``tau_rows`` the forward pass alone, for the lookahead planner's candidates.
    Its layers' matrices lie one after another in two flat arrays, each W_i (out, in) in ``w`` and W_i^T
    (in, out) in ``wt`` at offset dims[i, 2], and the biases zero-padded in one (L, out) array: a call passes
    a few arrays, not forty, and each matrix is contiguous for BLAS."""

    def __init__(self, field: TimeField):
        net = folded_layers(field)
        shapes = np.array([w.shape for w, _ in net.layers], np.int64)   # (out, in) per layer
        sizes = shapes.prod(1)
        self.dims = np.concatenate([shapes, (np.cumsum(sizes) - sizes)[:, None]], 1)   # (out, in, offset)
        self.w = np.concatenate([w.ravel() for w, _ in net.layers])
        self.wt = np.concatenate([w.T.ravel() for w, _ in net.layers])
        self.bias = np.zeros((len(net.layers), shapes[:, 0].max()), np.float32)
        for i, (_, b) in enumerate(net.layers):
            self.bias[i, : len(b)] = b
        self.fourier, self.n_enc, self.n_gen, self.c = net.fourier, net.n_enc, net.n_gen, net.c
        # what every kernel taking the whole network gets after the queries (tau_and_gradient's order)
        self.weights = (self.fourier, self.w, self.wt, self.bias, self.dims, self.n_enc, self.n_gen, self.c)
        self._check(field)

    def _check(self, field: TimeField) -> None:
        """Refuse (UnsupportedNetwork) where tau or grad tau at PROBES points differ from the module's."""
        gen = torch.Generator().manual_seed(0)
        xs, xg = (torch.rand(PROBES, field.dim, generator=gen) - 0.5 for _ in range(2))
        env = torch.arange(PROBES) % field.n_envs
        tau, grad = (t.detach().numpy() for t in autograd_tau_gradient(field, xs, xg, env))
        got_tau, got_grad = self(xs.numpy(), xg.numpy(), env.numpy())
        for name, got, want in (("tau", got_tau, tau), ("grad tau", got_grad, grad)):
            gap = float(np.abs(got - want).max() / max(np.abs(want).max(), 1e-12))
            if not gap <= PROBE_TOLERANCE:
                raise UnsupportedNetwork(f"compiled backend: its {name} differs from the module's by {gap:.2g} "
                                         f"(relative, at {PROBES} points): a network it does not compute")

    @staticmethod
    def inputs(xs: np.ndarray, xg: np.ndarray, env: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The queries as the kernels take them: contiguous float32 ends, int64 environments."""
        return (np.ascontiguousarray(xs, np.float32), np.ascontiguousarray(xg, np.float32),
                np.ascontiguousarray(env, np.int64))

    def __call__(self, xs: np.ndarray, xg: np.ndarray, env: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return tau_and_gradient(*self.inputs(xs, xg, env), *self.weights)

    def tau_rows(self, points: np.ndarray, rows: np.ndarray, other: np.ndarray, env: np.ndarray) -> np.ndarray:
        """tau(points_m, other_{rows_m}) (M,) for points (M, d), rows (M,), other (N, d), env (N,); each row's
        ``other`` encoded once (``TimeField.tau_rows``)."""
        m = len(points)
        x = np.concatenate([points, other]).astype(np.float32)
        env = np.asarray(env, np.int64)
        rows = np.asarray(rows, np.int64)
        return _tau_rows(x, np.concatenate([env[rows], env]), np.arange(m), m + rows, self.fourier, self.wt,
                         self.bias, self.dims, self.n_enc, self.n_gen, self.c)


def cpu_passes(field: torch.nn.Module) -> list[CpuPass]:
    """The compiled passes of a float32 field on the CPU: one for a TimeField, one per member of a
    PerEnvironmentField (member e answering environment e as its environment 0); raises UnsupportedNetwork
    for a field, device or dtype they do not compute."""
    param = next(field.parameters())
    if param.device.type != "cpu" or param.dtype != torch.float32:
        raise UnsupportedNetwork(f"compiled backend: a {param.dtype} field on {param.device}: it computes float32 "
                                 "on the CPU")
    if type(field) is PerEnvironmentField:
        return [CpuPass(m) for m in field.members]
    return [CpuPass(field)]
