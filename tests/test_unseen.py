"""The environment-conditioned field: its grid read and jets against autograd, the refusals of ``--model``,
and a tiny family model planning in a world it was not trained on."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch
from typer.testing import CliRunner

from conftest import assert_jet_matches_autograd
from pnmp.errors import PnmpError
from pnmp.model.build_field import build_field
from pnmp.model.checkpoint import save_time_field
from pnmp.model.conditioned_network import condition
from pnmp.grid import Grid
from pnmp.model.distance_grid import distance_grids
from pnmp.model.model_config import ModelConfig
from pnmp.model.network import TimeField
from pnmp.scenes.environment import BoxEnvironment
from pnmp_app.cli import app
from pnmp_app.context import make_context

TINY = dict(fourier_features=8, encoder_width=16, encoder_blocks=1, generator_blocks=1)


def boxes(dim: int) -> list[BoxEnvironment]:
    rng = np.random.default_rng(dim)
    return [BoxEnvironment(rng.uniform(-0.3, 0.3, (3, dim)), rng.uniform(0.05, 0.15, (3, dim))) for _ in range(2)]


def family_scene(dim: int, seed: int, n_envs: int, name: str) -> str:
    return f"""name: {name}
dim: {dim}
d_max: 0.1
d_min: 0.01
generator: {{type: random_boxes, seed: {seed}, n_envs: {n_envs}, params: {{n_boxes: 6, sides: [5.0, 8.0], world_half: 20.0}}}}
planner: {{beta: 0.03, d_g: 0.05, max_iters: 200, step: {{rule: free_segment, length: 0.2}}}}
"""


def test_grid_read_is_the_distance_at_nodes_and_its_gradient_autograd_s():
    envs = boxes(3)
    grids, grid = distance_grids(envs, 3, 9).double(), Grid.cube(9, 3)
    nodes = torch.as_tensor(grid.nodes())
    value = grid.read_torch(grids, nodes, torch.ones(len(nodes), dtype=torch.long))
    np.testing.assert_allclose(value.numpy(), envs[1].signed_distance(nodes.numpy()), atol=1e-6)
    points = (torch.rand(50, 4, 3, dtype=torch.float64) * 1.2 - 0.6).requires_grad_(True)   # some outside
    env = torch.randint(0, 2, (50, 4))
    value, grad = grid.read_torch(grids, points, env, chunk=64, gradient=True)   # chunks of the points too
    torch.testing.assert_close(value, grid.read_torch(grids, points, env))
    (auto,) = torch.autograd.grad(value.sum(), points)
    torch.testing.assert_close(grad, auto)
    assert grad.abs().max() > 0.5   # the check would see a missing term


@pytest.mark.parametrize("dim", [2, 3])
def test_conditioned_jet_matches_autograd(dim):
    torch.manual_seed(0)
    field = build_field(dim, 2, ModelConfig(**TINY, environment="local_distance", encoding={"grid": 8})).double()
    condition(field, boxes(dim))
    xs, xg = torch.rand(9, dim, dtype=torch.float64) - 0.5, torch.rand(9, dim, dtype=torch.float64) - 0.5
    env = torch.randint(0, 2, (9,))
    # Laplacians to 1e-7: torch's softplus is linear beyond beta x > 20, where autograd's second derivative
    # is 0 and the jet's beta s (1 - s) is below 1e-7; the distance features reach that far
    tau = assert_jet_matches_autograd(field, xs, xg, env, laplacian_atol=1e-7)
    other = field(xs, xg, 1 - env)   # the other world answers otherwise
    assert (other - tau).abs().max() > 1e-6


def _evaluate_with(tmp_path, monkeypatch, field, meta) -> str:
    monkeypatch.chdir(tmp_path)
    scene = tmp_path / "family.yaml"
    scene.write_text(family_scene(2, 1, 2, "family"))
    save_time_field(tmp_path / "model.pt", field, meta)
    result = CliRunner().invoke(app, ["evaluate", "--scene", str(scene), "--preset", "smoke",
                                      "--model", str(tmp_path / "model.pt")])
    assert result.exit_code != 0
    return result.output.strip()


def test_a_model_of_environment_indices_is_refused_in_one_line(tmp_path, monkeypatch):
    out = _evaluate_with(tmp_path, monkeypatch, TimeField(2, 3, ModelConfig(**TINY)), {"scene": "c3d"})
    assert len(out.splitlines()) == 1
    assert "a model of environment indices (trained on scene 'c3d')" in out and "model.environment" in out


def test_a_model_of_another_dim_is_refused_in_one_line(tmp_path, monkeypatch):
    field = build_field(3, 4, ModelConfig(**TINY, environment="local_distance"))
    out = _evaluate_with(tmp_path, monkeypatch, field, {"scene": "c3d_family"})
    assert len(out.splitlines()) == 1
    assert "a model of 3-D configurations, but scene family" in out and "is 2-D" in out


@pytest.mark.slow
def test_a_family_model_plans_in_an_unseen_world(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    train_scene, new_scene = tmp_path / "family.yaml", tmp_path / "new.yaml"
    train_scene.write_text(family_scene(2, 0, 4, "family"))
    new_scene.write_text(family_scene(2, 1, 1, "new"))
    runner = CliRunner()
    for stage, scene in (("sample", train_scene), ("label", train_scene), ("queries", new_scene)):
        result = runner.invoke(app, [stage, "--scene", str(scene), "--preset", "smoke"])
        assert result.exit_code == 0, result.output
    result = runner.invoke(app, ["train", "--scene", str(train_scene), "--preset", "smoke", "--method", "pntfields_local"])
    assert result.exit_code == 0, result.output
    model = tmp_path / "models" / "family" / "pntfields_local" / "model.pt"
    result = runner.invoke(app, ["evaluate", "--scene", str(new_scene), "--preset", "smoke", "--method",
                                 "pntfields_local", "--model", str(model), "--set", "field_error.sources_per_env=1"])
    assert result.exit_code == 0, result.output
    saved = json.loads((tmp_path / "metrics" / "new" / "pntfields_local@family.json").read_text())
    assert (saved["trained_on"], saved["trained_envs"], saved["model"]) == ("family", 4, str(model))
    assert saved["n_queries"] == 10 and saved["encoding_s"] > 0
    solved = np.load(tmp_path / "paths" / "new" / "pntfields_local@family.npz")["solved"]   # the outcomes it saved
    assert len(solved) == 10 and saved["success_rate"] == solved.mean() >= saved["straight_line_success_rate"]
    result = runner.invoke(app, ["plan", "--scene", str(new_scene), "--preset", "smoke", "--method", "pntfields_local",
                                 "--model", str(model), "--start=-0.45,-0.45", "--goal=-0.4,-0.45"])
    assert result.exit_code == 0, result.output
    out = json.loads(result.stdout)
    assert out["success"] and out["trained_on"] == "family" and out["encoding_s"] > 0



@pytest.mark.slow
def test_adapting_a_family_model_to_a_new_world_lowers_its_loss_there(tmp_path, monkeypatch):
    """``train --init-from``: a tiny ``bellman_local`` model trained on 4 worlds, then trained on an unseen
    world's own pairs starting from its weights: on that world's pairs the adapted model's loss is below the
    zero-shot model's, and its file names the model it started from."""

    from pnmp.data.datamodule import PairDataset
    from pnmp.methods import make_method
    from pnmp.model.checkpoint import load_time_field
    from pnmp_app.context import make_context
    from pnmp_app.train import training_arrays

    monkeypatch.chdir(tmp_path)
    family, new = tmp_path / "family.yaml", tmp_path / "new.yaml"
    family.write_text(family_scene(2, 0, 4, "family"))
    new.write_text(family_scene(2, 1, 1, "new"))
    runner = CliRunner()
    sets = ["method.roadmap_nodes=null", "method.speed_grid=null", "train.epochs=10"]   # seconds, not minutes
    fast = [part for key in sets for part in ("--set", key)]
    start = tmp_path / "models" / "family" / "bellman_local" / "model.pt"
    for args in (["sample", "--scene", str(family)], ["label", "--scene", str(family)],
                 ["sample", "--scene", str(new)], ["label", "--scene", str(new)],
                 ["train", "--scene", str(family), "--method", "bellman_local", *fast],
                 ["train", "--scene", str(new), "--method", "bellman_local", *fast, "--init-from", str(start)]):
        result = runner.invoke(app, [*args, "--preset", "smoke"])
        assert result.exit_code == 0, result.output
    ctx = make_context(str(new), "smoke", "bellman_local", sets)
    pairs = PairDataset(training_arrays(ctx))
    batch = pairs[torch.arange(len(pairs))]
    method = make_method(ctx.run.method, ctx.run.train, ctx.scene)

    def loss(path) -> float:
        field, _ = load_time_field(path)
        condition(field, ctx.scene.envs)
        torch.manual_seed(0)   # the ends and spread directions of the targets
        return float(method.loss(field, batch, 1.0))

    adapted = tmp_path / "models" / "new" / "bellman_local" / "model.pt"
    assert loss(adapted) < loss(start), (loss(adapted), loss(start))
    meta = torch.load(adapted, weights_only=True)["meta"]
    assert (meta["scene"], meta["init_from"], meta["init_from_scene"]) == ("new", str(start), "family")


def test_plan_with_a_model_reads_only_the_world_it_plans_in(tmp_path, monkeypatch):
    import pnmp.model.conditioned_network as conditioned

    monkeypatch.chdir(tmp_path)
    scene = tmp_path / "new.yaml"
    scene.write_text(family_scene(2, 1, 3, "new"))
    torch.manual_seed(0)
    save_time_field(tmp_path / "model.pt", build_field(2, 4, ModelConfig(**TINY, environment="local_distance")),
                    {"scene": "family"})
    read = []
    monkeypatch.setattr(conditioned, "distance_grids", lambda envs, *a: read.append(envs) or distance_grids(envs, *a))
    result = CliRunner().invoke(app, ["plan", "--scene", str(scene), "--preset", "smoke", "--method", "pntfields_local",
                                      "--model", "model.pt", "--env", "2", "--start=-0.45,-0.45", "--goal=-0.4,-0.45"])
    assert result.exit_code == 0, result.output
    out = json.loads(result.stdout)
    assert (out["env"], out["trained_on"], out["trained_envs"], out["model"]) == (2, "family", 4, "model.pt")
    world = make_context(str(scene), "smoke").scene.envs[2]
    assert len(read) == 1 and len(read[0]) == 1   # one grid, of environment 2
    np.testing.assert_array_equal(read[0][0].centers, world.centers)


class BallWorld:
    """A robot's world stand-in: clearance |x - c| - 0.1 in joint space, float32 on the CPU, as
    ``ArmEnvironment.signed_distance_torch`` gives it."""

    def __init__(self, centre):
        self.centre = torch.tensor(centre, dtype=torch.float32)

    def signed_distance_torch(self, x):
        return (x - self.centre).norm(dim=-1) - 0.1


def test_a_robot_reads_its_clearance_with_a_differenced_gradient_and_no_second_derivatives():
    torch.manual_seed(0)
    worlds = [BallWorld([0.3] * 6), BallWorld([-0.2] * 6)]
    field = build_field(6, 2, ModelConfig(**TINY, environment="local_distance", encoding={"difference_step": 1e-3}))
    condition(field, worlds)
    xs, xg, env = torch.rand(7, 6) - 0.5, torch.rand(7, 6) - 0.5, torch.tensor([0, 1, 0, 1, 0, 1, 1])
    value, grad = field.robot.read(env, xs[:, None], 1)
    centres = torch.stack([worlds[e].centre for e in env])
    torch.testing.assert_close(value[:, 0], (xs - centres).norm(dim=-1) - 0.1)
    torch.testing.assert_close(grad[:, 0], (xs - centres) / (xs - centres).norm(dim=-1, keepdim=True), atol=2e-3, rtol=0)
    j = field.tau_jet(xs, xg, env, order=1)   # the jet's gradient and autograd's through the differenced read
    x = xs.clone().requires_grad_(True)
    (auto,) = torch.autograd.grad(field.tau_jet(x, xg, env, order=0).v[:, 0].sum(), x)
    torch.testing.assert_close(j.g[:, :6, 0], auto)
    assert auto.abs().max() > 1e-3
    with pytest.raises(PnmpError, match="no second derivatives.*train with bellman"):
        field.tau_jet(xs, xg, env, order=2)
