"""The forward-mode value, gradient and Laplacians against autograd in float64."""

import pytest
import torch

from conftest import assert_jet_matches_autograd
from pnmp.model.network import TimeField
from pnmp.model.model_config import ModelConfig
from pnmp.model.reference import autograd_time_gradients


@pytest.mark.parametrize("dim", [2, 3, 6])
def test_jet_matches_autograd(dim):
    torch.manual_seed(0)
    cfg = ModelConfig(fourier_features=16, encoder_width=24, encoder_blocks=2, generator_blocks=2)
    model = TimeField(dim, n_envs=3, cfg=cfg).double()
    n = 7
    xs, xg = torch.rand(n, dim, dtype=torch.float64) - 0.5, torch.rand(n, dim, dtype=torch.float64) - 0.5
    env = torch.randint(0, 3, (n,))
    assert_jet_matches_autograd(model, xs, xg, env)


def test_tau_is_symmetric_and_in_unit_interval():
    model = TimeField(3, n_envs=2, cfg=ModelConfig(fourier_features=8, encoder_width=16)).double()
    xs, xg = torch.rand(20, 3, dtype=torch.float64) - 0.5, torch.rand(20, 3, dtype=torch.float64) - 0.5
    env = torch.randint(0, 2, (20,))
    t1, t2 = model(xs, xg, env), model(xg, xs, env)
    torch.testing.assert_close(t1, t2)
    assert torch.all((t1 > 0) & (t1 < 1))


def test_travel_time_gradient_matches_finite_differences():
    torch.manual_seed(1)
    model = TimeField(2, n_envs=1, cfg=ModelConfig(fourier_features=8, encoder_width=16)).double()
    xs, xg = torch.tensor([[-0.3, 0.1]], dtype=torch.float64), torch.tensor([[0.2, -0.25]], dtype=torch.float64)
    env = torch.zeros(1, dtype=torch.long)
    g_s, g_g = autograd_time_gradients(model, xs, xg, env)

    def time(a, b):
        return model.travel_time(a, b, env).item()

    h = 1e-6
    for k in range(2):
        e = torch.zeros(1, 2, dtype=torch.float64)
        e[0, k] = h
        fd_s = (time(xs + e, xg) - time(xs - e, xg)) / (2 * h)
        fd_g = (time(xs, xg + e) - time(xs, xg - e)) / (2 * h)
        assert abs(fd_s - g_s[0, k].item()) < 1e-6
        assert abs(fd_g - g_g[0, k].item()) < 1e-6
