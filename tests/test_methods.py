"""The NTFields loss, one network per environment, FMM's travel time and the field-error metric."""

from __future__ import annotations

import numpy as np
import torch

from pnmp.config import FieldErrorConfig
from pnmp.data.data_config import SupervisedConfig
from pnmp.data.fmm_pairs import fmm_pairs
from pnmp.grid import Grid
from pnmp.methods.ntfields import ntfields_loss
from pnmp.methods.pntfields import pntfields_loss
from pnmp.methods.supervised_fmm import supervised_time_loss
from pnmp.model.model_config import ModelConfig
from pnmp.model.network import PerEnvironmentField, TimeField, TravelTimes
from pnmp.planning.field_error import field_error, fmm_reference
from pnmp_app.conf import load_scene

EMPTY = "name: empty\ndim: 2\nd_max: 0.1\nobstacles: []\n"


def test_losses_vanish_exactly_at_the_target_speed():
    target = torch.tensor([0.2, 0.5, 1.0])
    for loss in (ntfields_loss, pntfields_loss):
        assert torch.allclose(loss(1 / target, 1 / target, target, target), torch.zeros(3), atol=1e-6)
        assert torch.all(loss(2 / target, 1 / target, target, target) > 0.1)
    assert torch.all(supervised_time_loss(torch.tensor([0.5]), torch.tensor([0.5])) == 0)
    # NTFields' per-end term: |1 - sqrt(S/S*)| + |1 - sqrt(S*/S)| at S = 4 S*: 1 + 0.5.
    s_star = torch.tensor([0.25])
    assert torch.allclose(ntfields_loss(1 / (4 * s_star), 1 / s_star, s_star, s_star), torch.tensor([1.5]))


def test_per_environment_members_answer_their_own_environment_only():
    cfg = ModelConfig(fourier_features=8, encoder_width=16, encoder_blocks=1, generator_blocks=1, per_environment=True)
    field = PerEnvironmentField(3, 2, cfg)
    xs, xg = torch.rand(6, 3) - 0.5, torch.rand(6, 3) - 0.5
    env = torch.tensor([1, 0, 1, 0, 0, 1])
    jet = field.tau_jet(xs, xg, env, order=2)
    for e, member in enumerate(field.members):
        sel = env == e
        own = member.tau_jet(xs[sel], xg[sel], torch.zeros(int(sel.sum()), dtype=torch.long), order=2)
        for a, b in zip(jet, own):
            assert torch.allclose(a[sel], b, atol=1e-6)
    field(xs[env == 0], xg[env == 0], env[env == 0]).sum().backward()
    assert all(p.grad is None or torch.all(p.grad == 0) for p in field.members[1].parameters())
    assert any(p.grad is not None and p.grad.abs().sum() > 0 for p in field.members[0].parameters())
    assert not torch.equal(field.members[0].fourier_b, field.members[1].fourier_b)


def test_fmm_travel_time_in_free_space_is_the_distance():
    grid = Grid.cube(129, 2)
    speed = np.ones(grid.shape)
    source = np.array([-0.2, 0.1])
    t = grid.travel_time(speed, source)
    nodes = grid.nodes().reshape(129, 129, 2)
    assert np.abs(t - np.linalg.norm(nodes - source, axis=-1)).max() < 0.02
    halved = grid.travel_time(speed * 0.5, source)
    assert np.allclose(halved, 2 * t, rtol=1e-6, atol=1e-9)


class _Distance(TravelTimes, torch.nn.Module):
    """tau = 1 everywhere, i.e. T = |q_g - q_s|: the exact field of an empty scene."""

    def __init__(self):
        super().__init__()
        self.scale = torch.nn.Parameter(torch.ones(()))

    def forward(self, xs, xg, env):
        return self.scale.expand(len(xs))


def test_field_error_of_the_exact_field_is_the_grid_error(tmp_path):
    path = tmp_path / "empty.yaml"
    path.write_text(EMPTY)
    scene = load_scene(str(path))
    cfg = FieldErrorConfig(sources_per_env=3, points_per_source=500)
    reference = fmm_reference(scene, cfg, 129)
    assert len(reference) == 3 and all(len(r.points) == 500 for r in reference)
    assert field_error(_Distance(), reference) < 0.01
    wrong = TimeField(2, 1, ModelConfig(fourier_features=8, encoder_width=16, encoder_blocks=1, generator_blocks=1))
    assert field_error(wrong, reference) > 0.05
    pairs = fmm_pairs(scene, SupervisedConfig(sources_per_env=2, pairs_per_source=100), 129)
    dist = np.linalg.norm(pairs["goals"] - pairs["starts"], axis=1)
    assert np.abs(pairs["time"] - dist).max() < 0.02 and len(pairs["time"]) > 150


def test_model_files_from_before_the_redesign_load_and_multi_scale_ones_are_refused(tmp_path):
    """Files written with ``model.fourier_scales`` (removed): [1.0] is the same network, anything else is not."""
    import pytest

    from pnmp.errors import PnmpError
    from pnmp.model.checkpoint import load_time_field, save_time_field

    field = TimeField(2, 1, ModelConfig(fourier_features=8, encoder_width=16, encoder_blocks=1, generator_blocks=1))
    save_time_field(tmp_path / "m.pt", field, {})
    payload = torch.load(tmp_path / "m.pt", weights_only=True)
    for scales, loads in (([1.0], True), ([1.0, 4.0], False)):
        payload["model"]["fourier_scales"] = scales
        torch.save(payload, tmp_path / "old.pt")
        if loads:
            old, _ = load_time_field(tmp_path / "old.pt")
            assert torch.equal(old.fourier_b, field.fourier_b)
        else:
            with pytest.raises(PnmpError, match="fourier_scales"):
                load_time_field(tmp_path / "old.pt")
