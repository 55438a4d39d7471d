"""Derivatives by autograd: the references the forward-mode jets and the compiled pass are tested and timed
against, and the planner's grad tau where the compiled pass does not answer (``TimeGradients``)."""

from __future__ import annotations

import torch
from torch import Tensor

from pnmp.model.network import TimeField


def autograd_tau_derivatives(field: TimeField, xs: Tensor, xg: Tensor, env: Tensor,
                             create_graph: bool = False) -> tuple[Tensor, Tensor, Tensor]:
    """tau (N,), grad tau (N, 2d) and the start/goal Laplacians (N, 2), by double backward."""
    d = xs.shape[1]
    x = torch.cat([xs, xg], 1).detach().requires_grad_(True)
    tau = field(x[:, :d], x[:, d:], env)
    (grad,) = torch.autograd.grad(tau.sum(), x, create_graph=True)
    laps = []
    for k in range(2 * d):
        (h,) = torch.autograd.grad(grad[:, k].sum(), x, retain_graph=True, create_graph=create_graph)
        laps.append(h[:, k])
    lap = torch.stack([sum(laps[:d]), sum(laps[d:])], 1)
    return tau, grad, lap


def autograd_time_gradients(field: TimeField, xs: Tensor, xg: Tensor, env: Tensor) -> tuple[Tensor, Tensor]:
    """grad_s T and grad_g T (N, d) of T = |q_g - q_s| / tau(q_s, q_g), by one backward pass."""
    d = xs.shape[1]
    x = torch.cat([xs, xg], 1).detach().requires_grad_(True)
    (grad,) = torch.autograd.grad(field.travel_time(x[:, :d], x[:, d:], env).sum(), x)
    return grad[:, :d], grad[:, d:]


def autograd_tau_gradient(field: torch.nn.Module, xs: Tensor, xg: Tensor, env: Tensor) -> tuple[Tensor, Tensor]:
    """tau (N,) and grad tau (N, 2d) in (start, goal) order, by one backward pass of the module's forward."""
    d = xs.shape[1]
    with torch.enable_grad():
        x = torch.cat([xs, xg], 1).detach().requires_grad_(True)
        tau = field(x[:, :d], x[:, d:], env)
        (grad,) = torch.autograd.grad(tau.sum(), x, allow_unused=True, materialize_grads=True)   # a constant: 0
    return tau.detach(), grad
