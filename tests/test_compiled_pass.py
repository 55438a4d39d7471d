"""The compiled backend (``pnmp.model.compiled``) against the torch module: tau and grad tau against the
module's forward and autograd, the planner's step, the lookahead's candidates, new weights; and a network
it does not compute (another layer, another activation, another device or dtype) refused, not answered."""

import numpy as np
import pytest
import torch
from numba import njit
from torch import nn

from pnmp.planning.planner_config import PlannerSpec
from pnmp.model.model_config import ModelConfig
from pnmp.errors import PnmpError
from pnmp.model.network import TimeField
from pnmp.model.compiled.cpu_pass import cpu_passes
from pnmp.model.compiled.float32_math import exp_nonpositive, log1p_unit, sin_cos
from pnmp.model.compiled.folded_layers import UnsupportedNetwork
from pnmp.model.compiled.kernels import BLAS_ROWS
from pnmp.model.network import PerEnvironmentField, ResidualBlock
from pnmp.model.reference import autograd_time_gradients
from pnmp.planning.planner import plan
from pnmp.planning.time_gradients import TimeGradients

CFG = ModelConfig(fourier_features=16, encoder_width=24, encoder_blocks=2, generator_blocks=2, fourier_std=2.0)


def _queries(dim: int, n: int, envs: int, seed: int = 0):
    gen = torch.Generator().manual_seed(seed)
    xs, xg = torch.rand(n, dim, generator=gen) - 0.5, torch.rand(n, dim, generator=gen) - 0.5
    return xs, xg, torch.randint(0, envs, (n,), generator=gen)


@pytest.mark.parametrize("n", [5, 2 * BLAS_ROWS + 8])   # every layer by the compiled loops; every one by BLAS
@pytest.mark.parametrize("field_type", [TimeField, PerEnvironmentField])
def test_passes_match_autograd_of_the_travel_time(field_type, n):
    model = field_type(3, 2, CFG).eval()
    xs, xg, env = _queries(3, n, 2, seed=1)   # (40 queries: at least BLAS_ROWS in either environment)
    j_s, j_g = (g.detach() for g in autograd_time_gradients(model, xs, xg, env))
    grads = TimeGradients(model, backend="compiled")
    assert grads.compiled is not None
    for g_s, g_g in (grads(xs.numpy(), xg.numpy(), env.numpy()),
                     TimeGradients(model, backend="torch")(xs.numpy(), xg.numpy(), env.numpy())):
        np.testing.assert_allclose(g_s, j_s.numpy(), rtol=1e-4, atol=1e-5)
        np.testing.assert_allclose(g_g, j_g.numpy(), rtol=1e-4, atol=1e-5)


def test_the_compiled_exponential_logarithm_sine_and_cosine_are_within_float32_rounding():
    """exp_nonpositive, log1p_unit and sin_cos (called from the compiled layers) against float64 numpy over
    their ranges, the underflow end included, each called from a kernel with the layers' fastmath=True."""
    y = np.concatenate([np.linspace(-100, 0, 200_001), -np.logspace(-30, 0, 1001)]).astype(np.float32)
    e = np.concatenate([np.linspace(0, 1, 100_001), np.logspace(-38, 0, 1001)]).astype(np.float32)
    z = np.concatenate([np.linspace(-1000, 1000, 400_001), np.linspace(-4, 4, 10_001)]).astype(np.float32)
    got_exp, got_log = _apply(exp_nonpositive, y), _apply(log1p_unit, e)
    want_exp, want_log = np.exp(y.astype(np.float64)), np.log1p(e.astype(np.float64))
    normal = y >= -87   # below, e^y is taken as e^-87 = 1.6e-38
    np.testing.assert_allclose(got_exp[normal], want_exp[normal], rtol=3e-7, atol=0)
    assert np.all(got_exp[~normal] <= 1.65e-38)
    np.testing.assert_allclose(got_log, want_log, rtol=3e-7, atol=1e-45)
    got_sin, got_cos = _apply_pair(sin_cos, z)
    np.testing.assert_allclose(got_sin, np.sin(z.astype(np.float64)), rtol=0, atol=3e-7)
    np.testing.assert_allclose(got_cos, np.cos(z.astype(np.float64)), rtol=0, atol=3e-7)


@njit(fastmath=True)
def _apply_kernel(f, x, out):
    for i in range(len(x)):
        out[i] = f(x[i])


@njit(fastmath=True)
def _apply_pair_kernel(f, x, a, b):
    for i in range(len(x)):
        a[i], b[i] = f(x[i])


def _apply(f, x: np.ndarray) -> np.ndarray:
    out = np.empty_like(x)
    _apply_kernel(f, x, out)
    return out


def _apply_pair(f, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    a, b = np.empty_like(x), np.empty_like(x)
    _apply_pair_kernel(f, x, a, b)
    return a, b


def test_the_compiled_step_is_the_planners_step_formula():
    """One compiled call (pass, grad T, step) against the torch pass's grad T stepped by q - beta g / |g|^2,
    clipped to the box, for steps short enough to stay inside and long enough to leave it."""
    model = TimeField(2, 2, CFG).eval()
    xs, xg, env = _queries(2, 8, 2, seed=2)
    j_s, j_g = (g.detach().numpy() for g in autograd_time_gradients(model, xs, xg, env))
    for beta in (0.01, 3.0):
        moved = [np.clip(q.numpy() - beta * g / (g * g).sum(1, keepdims=True), -0.5, 0.5) for q, g in ((xs, j_s), (xg, j_g))]
        for grads in (TimeGradients(model, backend="compiled"), TimeGradients(model, backend="torch")):
            for got, want in zip(grads.step(xs.numpy(), xg.numpy(), env.numpy(), beta), moved):
                np.testing.assert_allclose(got, want, rtol=1e-4, atol=1e-5)
        assert (np.abs(moved[0]) == 0.5).any() == (beta > 1)   # the long steps left the box


@pytest.mark.parametrize("copies", [1, 3])   # 14 candidates: compiled loops in the generator; 42: BLAS
@pytest.mark.parametrize("field_type", [TimeField, PerEnvironmentField])
def test_compiled_candidate_pass_matches_the_field(field_type, copies):
    """tau of the lookahead planner's candidates (any number per row, some rows none): the compiled forward
    pass and the torch one against the field's own tau of each pair."""
    model = field_type(3, 2, CFG).eval()
    gen = torch.Generator().manual_seed(2)
    other, env = torch.rand(7, 3, generator=gen) - 0.5, torch.randint(0, 2, (7,), generator=gen)
    rows = torch.tensor([0, 0, 0, 2, 3, 3, 5, 5, 5, 5, 6, 1, 0, 6]).repeat(copies)   # row 4 has none
    points = torch.rand(len(rows), 3, generator=gen) - 0.5
    with torch.no_grad():
        expected = model(points, other[rows], env[rows]).numpy()
    for passes in (TimeGradients(model, backend="compiled"), TimeGradients(model, backend="torch")):
        got = passes.tau_rows(points.numpy(), rows.numpy(), other.numpy(), env.numpy())
        np.testing.assert_allclose(got, expected, rtol=1e-5, atol=1e-6)
    assert expected.std() > 1e-3


def test_passes_follow_the_weights_after_training_steps():
    model = TimeField(2, 1, CFG)
    xs, xg, env = _queries(2, 3, 1)
    before = TimeGradients.of(model)(xs.numpy(), xg.numpy(), env.numpy())[0]
    with torch.no_grad():
        for p in model.parameters():
            p.mul_(1.1)
    after = TimeGradients.of(model)(xs.numpy(), xg.numpy(), env.numpy())[0]
    expected, _ = autograd_time_gradients(model, xs, xg, env)
    assert not np.allclose(before, after)
    np.testing.assert_allclose(after, expected.detach().numpy(), rtol=1e-4, atol=1e-5)




class _TanhBlock(ResidualBlock):
    """Another activation: y = tanh(x + W2 tanh(W1 x + b1) + b2), through the jets."""

    def jet(self, j, beta):
        v = torch.tanh(self.outer(torch.tanh(self.inner(j.v))) + j.v)
        return type(j)(v)


class _ShiftedTimeField(TimeField):
    """A subclass whose tau differs from the layers' (the compiled pass would not follow its forward)."""

    def forward(self, xs, xg, env):
        return 0.5 * super().forward(xs, xg, env)


def _with_extra_block(model: TimeField) -> TimeField:
    model.encoder_blocks.append(_TanhBlock(CFG.encoder_width))
    return model


@pytest.mark.parametrize("change, message", [
    (lambda m: _with_extra_block(m), "encoder_blocks.2: a _TanhBlock"),
    (lambda m: setattr(m, "extra", nn.Linear(2, 2)) or m, "extra: a Linear"),
    (lambda m: setattr(m.generator_blocks, "0", _TanhBlock(2 * CFG.encoder_width)) or m, "generator_blocks.0: a _TanhBlock"),
    (lambda m: setattr(m, "generator_out", nn.Linear(CFG.encoder_width, 1, bias=False)) or m, "without a bias"),
    (lambda m: m.double(), "float64 field"),
])
def test_a_network_the_kernels_do_not_compute_is_refused(change, message):
    """Another layer, activation or dtype: backend compiled refuses it in one line naming the part, auto
    answers by the module (its forward and autograd), the same as backend torch."""
    model = change(TimeField(2, 1, CFG).eval())
    with pytest.raises(UnsupportedNetwork, match=message):
        cpu_passes(model)
    with pytest.raises(PnmpError, match=f"planner.backend: compiled: .*{message}"):
        TimeGradients(model, backend="compiled")
    xs, xg, env = (a.numpy() for a in _queries(2, 5, 1))
    auto = TimeGradients(model)
    assert auto.compiled is None
    for got, want in zip(auto(xs, xg, env), TimeGradients(model, backend="torch")(xs, xg, env)):
        np.testing.assert_array_equal(got, want)


def test_a_field_whose_tau_is_not_its_layers_is_refused_by_the_probe(monkeypatch):
    """A change the walk of the layers cannot see (a subclass's forward; an activation changed inside the
    module's code) is found by the check of tau and grad tau against the module at a few points."""
    with pytest.raises(UnsupportedNetwork, match="a _ShiftedTimeField, not a TimeField"):
        cpu_passes(_ShiftedTimeField(2, 1, CFG).eval())
    model = TimeField(2, 1, CFG).eval()
    monkeypatch.setattr(ResidualBlock, "jet", _TanhBlock.jet)
    with pytest.raises(UnsupportedNetwork, match="its tau differs from the module's"):
        cpu_passes(model)


@pytest.mark.parametrize("blocks", [(0, 0), (1, 3)])
def test_the_backend_follows_other_widths_and_numbers_of_blocks(blocks):
    """Another architecture the kernels do compute (no residual blocks; more in the generator than the
    encoder, other widths): the compiled pass follows it."""
    cfg = CFG.model_copy(update={"encoder_blocks": blocks[0], "generator_blocks": blocks[1], "encoder_width": 12,
                                 "fourier_features": 5})
    model = TimeField(3, 2, cfg).eval()
    xs, xg, env = _queries(3, 2 * BLAS_ROWS + 3, 2, seed=4)
    j_s, j_g = (g.detach().numpy() for g in autograd_time_gradients(model, xs, xg, env))
    g_s, g_g = TimeGradients(model, backend="compiled")(xs.numpy(), xg.numpy(), env.numpy())
    np.testing.assert_allclose(g_s, j_s, rtol=1e-4, atol=1e-5)
    np.testing.assert_allclose(g_g, j_g, rtol=1e-4, atol=1e-5)


def test_the_planner_takes_the_backend_of_its_settings():
    """planner.backend torch, compiled and auto plan the same paths (auto: compiled for these few queries)."""
    model = TimeField(2, 1, CFG).eval()
    xs, xg, env = (a.numpy() for a in _queries(2, 6, 1, seed=5))
    results = {b: plan(model, xs, xg, env, PlannerSpec(beta=0.03, d_g=0.05, max_iters=20, backend=b,
                                                       join={"straight_first": False})) for b in ("torch", "compiled", "auto")}
    assert TimeGradients.of(model, "auto").compiled is not None
    for b in ("torch", "compiled"):
        np.testing.assert_array_equal(results[b].iterations, results["auto"].iterations)
        for got, want in zip(results[b].paths, results["auto"].paths):
            np.testing.assert_allclose(got, want, atol=1e-4)
    with pytest.raises(ValueError, match="backend"):
        PlannerSpec(backend="gpu")
