"""Sampling is seeded to the byte, respects the band and the box, gives up with a one-line error when the band or
the free space cannot be filled, and labels follow S* = clip(d)/d_max."""

from __future__ import annotations

import numpy as np
import pytest

from pnmp.atomic import write_npz
from pnmp.data.labels import label_pairs
from pnmp.data.sampling import sample_pairs_env, sample_queries
from pnmp.errors import PnmpError
from pnmp_app.conf import load_scene


def test_same_seed_same_bytes(tmp_path):
    scene = load_scene("c3d")
    for name in ("a", "b"):
        write_npz(tmp_path / f"{name}.npz", **sample_pairs_env(scene, 3, 500, seed=7))
    assert (tmp_path / "a.npz").read_bytes() == (tmp_path / "b.npz").read_bytes()
    other = sample_pairs_env(scene, 3, 500, seed=8)["starts"]
    assert not np.array_equal(other, sample_pairs_env(scene, 3, 500, seed=7)["starts"])


def test_starts_in_band_goals_in_box_and_labels():
    scene = load_scene("demo2d")
    pairs = sample_pairs_env(scene, 0, 2000, seed=0)
    d = scene.envs[0].signed_distance(pairs["starts"].astype(np.float64))
    assert np.all((d > scene.d_min - 1e-6) & (d < scene.d_max + 1e-6))
    assert np.all(np.abs(pairs["goals"]) <= 0.5)
    labels = label_pairs(scene, pairs["starts"], pairs["goals"], pairs["env"])
    dg = scene.envs[0].signed_distance(pairs["goals"].astype(np.float64))
    np.testing.assert_allclose(labels["speed_goal"], np.clip(dg, scene.d_min, scene.d_max) / scene.d_max, rtol=1e-6)
    inside = dg < 0
    assert inside.any() and np.allclose(labels["speed_goal"][inside], scene.d_min / scene.d_max)


def test_queries_have_clearance():
    scene = load_scene("c3d")
    q = sample_queries(scene, 20, seed=1, clearance=scene.d_max)
    for e in range(len(scene.envs)):
        sel = q["env"] == e
        assert sel.sum() == 20
        for pts in (q["starts"][sel], q["goals"][sel]):
            assert np.all(scene.envs[e].signed_distance(pts) >= scene.d_max)


def test_box_signed_distance_is_exact():
    from pnmp.boxes import box_signed_distance

    c, h = np.zeros((1, 2)), np.full((1, 2), 0.5)
    pts = np.array([[1.0, 0.0], [1.0, 1.0], [0.4, 0.0], [0.0, 0.0]])
    np.testing.assert_allclose(box_signed_distance(pts, c, h), [0.5, np.sqrt(0.5), -0.1, -0.5])
    two = box_signed_distance(np.array([[0.0, 2.0]]), np.array([[0.0, 0.0], [0.0, 3.0]]), np.full((2, 2), 0.5))
    np.testing.assert_allclose(two, [0.5])


def test_an_empty_scene_samples_pairs_anywhere_but_has_no_band(tmp_path):
    path = tmp_path / "empty.yaml"
    path.write_text("name: empty\ndim: 2\nobstacles: []\n")
    scene = load_scene(str(path))
    pairs = sample_pairs_env(scene, 0, 500, seed=0, band_fraction=0.0)
    assert pairs["starts"].shape == (500, 2) and np.all(np.abs(pairs["goals"]) <= 0.5)
    with pytest.raises(PnmpError, match=r"found 0 of 500 after 1,000,000 candidates .* data\.band_fraction=0"):
        sample_pairs_env(scene, 0, 500, seed=0)
    assert sample_queries(scene, 5, seed=0, clearance=0.1)["starts"].shape == (5, 2)


def test_a_full_workspace_is_an_error_not_a_hang(tmp_path):
    path = tmp_path / "full.yaml"
    path.write_text("name: full\ndim: 2\nobstacles:\n  - {center: [0, 0], size: [1, 1]}\n")
    scene = load_scene(str(path))
    with pytest.raises(PnmpError, match="100% in collision"):
        sample_pairs_env(scene, 0, 100, seed=0)
    with pytest.raises(PnmpError, match="query ends with clearance >= 0.1: found 0 of 10"):
        sample_queries(scene, 5, seed=0, clearance=0.1)


def test_every_rank_takes_the_same_number_of_batches(monkeypatch):
    """DDP pairs the ranks' collectives step by step: a rank with one batch fewer hangs the others. Each
    rank takes ceil(steps / world) batches, disjoint, from the one permutation; one rank takes them all."""
    import torch

    from pnmp.data.datamodule import EpochBatchSampler

    def batches(rank, world, steps=5):
        monkeypatch.setattr(EpochBatchSampler, "_rank_world", staticmethod(lambda: (rank, world)))
        sampler = EpochBatchSampler(100, 8, steps, seed=3)
        out = list(sampler)
        assert len(out) == len(sampler)
        return out

    alone = batches(0, 1)
    assert len(alone) == 5 and all(len(b) == 8 for b in alone)
    for world in (2, 3, 4, 5, 7):
        ranks = [batches(r, world) for r in range(world)]
        assert {len(b) for b in ranks} == {-(-5 // world)}
        every = torch.cat([b for r in ranks for b in r])
        assert len(every) == 8 * world * -(-5 // world)
        # rank r's j-th batch is batch r + j * world of the epoch; the first five are the single process's
        merged = [ranks[i % world][i // world] for i in range(world * len(ranks[0]))]
        assert all(torch.equal(a, b) for a, b in zip(merged, alone))


def test_pairs_that_would_not_fit_in_memory_are_refused_before_sampling(wall_scene, monkeypatch):
    from typer.testing import CliRunner

    from pnmp_app import sample
    from pnmp_app.cli import app

    monkeypatch.setattr(sample, "memory_bytes", lambda: 2**20)   # a machine of 1 MiB
    result = CliRunner().invoke(app, ["sample", "--scene", str(wall_scene), "--preset", "smoke",
                                      "--set", "data.pairs_per_env=100000"])
    assert result.exit_code == 2 and "data.pairs_per_env: 100000 pairs x 1 environments need" in result.output
    assert not (wall_scene.parent / "data").exists()
