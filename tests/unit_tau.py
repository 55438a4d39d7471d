"""A travel-time field with known steps, for planner tests."""

from __future__ import annotations

import torch

from pnmp.model.network import TravelTimes


class UnitTau(TravelTimes, torch.nn.Module):
    """tau = 1 and a zero gradient of tau: T = |q_g - q_s|, whose gradient points the ends at each other,
    so that every planner step is beta long."""

    def __init__(self):
        super().__init__()
        self.w = torch.nn.Parameter(torch.zeros(1))

    def forward(self, xs, xg, env):
        return torch.ones(len(xs)) + 0 * self.w

    def tau_rows(self, points, rows, other, env):
        return torch.ones(len(points)) + 0 * self.w
