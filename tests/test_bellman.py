"""The Bellman operator, the `bellman` method that fits its targets, and the checked and lookahead planners."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from pnmp.errors import PnmpError
from pnmp.model.bellman_targets import bellman_target, pieces_for, segment_cost
from pnmp.model.model_config import ModelConfig
from pnmp.planning.metrics import check_path, segments_free
from pnmp.planning.planner import plan
from pnmp.planning.planner_config import PlannerSpec
from pnmp.methods.bellman import Bellman
from pnmp.model.network import TimeField
from pnmp.scenes.speed import speeds
from pnmp.scenes.speed_oracle import SpeedOracle
from pnmp.training.module import TimeFieldModule
from pnmp_app.conf import load_scene

from unit_tau import UnitTau


def euclidean(cand: torch.Tensor, other: torch.Tensor, env: torch.Tensor) -> torch.Tensor:
    """T = |other - q'| for candidates (N, K, d)."""
    return (other[:, None] - cand).norm(dim=2)


def free_space(points: torch.Tensor, env: torch.Tensor) -> torch.Tensor:
    return torch.ones(len(points), dtype=points.dtype)


def slab(points: torch.Tensor, env: torch.Tensor) -> torch.Tensor:
    """Speed 0.02 in the slab 0 < x < 0.04 (a wall), 1 elsewhere."""
    x = points[:, 0]
    return torch.where((x > 0) & (x < 0.04), 0.02, 1.0).to(points.dtype)


def test_segment_cost_is_the_integral_of_slowness():
    a = torch.tensor([[-0.5, 0.0]], dtype=torch.float64)
    b = torch.tensor([[0.5, 0.0]], dtype=torch.float64)
    linear = lambda p, e: 1.0 + p[:, 0] + 0.5          # S = 1.5 + x on (-0.5, 0.5)
    exact = np.log(2.0 / 1.0)                          # int_{-0.5}^{0.5} dx / (1.5 + x)
    assert abs(float(segment_cost(a, b, torch.zeros(1, dtype=torch.long), linear, 64)) - exact) < 1e-4


def test_exact_free_space_field_is_its_own_bellman_target():
    gen = torch.Generator().manual_seed(0)
    q = torch.rand(200, 2, generator=gen, dtype=torch.float64) * 0.6 - 0.3
    g = torch.rand(200, 2, generator=gen, dtype=torch.float64) * 0.6 - 0.3
    target = bellman_target(euclidean, q, g, torch.zeros(200, dtype=torch.long), free_space, [0.1], 3, 0.025)
    assert torch.allclose(target, (g - q).norm(dim=1), atol=1e-9)


def test_target_charges_the_wall_a_field_cuts_through():
    q = torch.tensor([[-0.06, 0.0]], dtype=torch.float64)
    g = torch.tensor([[0.3, 0.0]], dtype=torch.float64)
    env = torch.zeros(1, dtype=torch.long)
    target = bellman_target(euclidean, q, g, env, slab, [0.1], 0, 0.01)
    # one step of 0.1 towards g crosses the whole 0.04 slab at speed 0.02 (4 of its 10 pieces):
    # 0.06 + 0.04 / 0.02 = 2.06, then the Euclidean 0.26 that remains
    assert abs(float(target) - (2.06 + 0.26)) < 1e-6
    assert float(target) > 5 * float((g - q).norm())


def test_a_longer_horizon_charges_the_wall_from_further_away():
    """From 0.25 before the slab, a Euclidean field's one-step target (steps of 0.1) is the straight 0.55:
    the wall is out of reach. Four steps reach it (greedy steps slide along it or cross it), so the target
    rises; in free space every horizon keeps the exact distance (the step towards g is a candidate)."""
    q = torch.tensor([[-0.25, 0.0]] * 50, dtype=torch.float64)
    g = torch.tensor([[0.3, 0.0]] * 50, dtype=torch.float64)
    env = torch.zeros(50, dtype=torch.long)
    torch.manual_seed(0)
    one = bellman_target(euclidean, q, g, env, slab, [0.1], 8, 0.01, horizon=1)
    four = bellman_target(euclidean, q, g, env, slab, [0.1], 8, 0.01, horizon=4)
    assert torch.allclose(one, torch.full_like(one, 0.55))
    assert float(four.min()) > 0.65
    for horizon in (1, 3, 6):
        free = bellman_target(euclidean, q, g, env, free_space, [0.1, 0.3], 8, 0.01, horizon=horizon)
        assert torch.allclose(free, torch.full_like(free, 0.55))


def test_long_steps_are_cut_finely_enough_to_see_a_thin_wall():
    """A 0.3 step across the whole 0.04 slab (exact cost 0.26 + 0.04 / 0.02 = 2.26), at every offset: in
    pieces of at most 0.02 at least one midpoint is in the wall (cost >= 0.02 x (50 + 14) = 1.28); in 4
    pieces it can step over it at the free-space price."""
    offsets = torch.linspace(-0.1, 0.1, 81, dtype=torch.float64)
    a = torch.stack([offsets - 0.15, torch.zeros_like(offsets)], 1)
    b = a + torch.tensor([0.3, 0.0], dtype=torch.float64)
    env = torch.zeros(len(a), dtype=torch.long)
    fine = segment_cost(a, b, env, slab, pieces_for(0.3, 0.02))
    assert float(fine.min()) > 1.2
    assert float(segment_cost(a, b, env, slab, 4).min()) < 0.35


def test_segment_test_agrees_with_the_success_check():
    scene = load_scene("maze4")
    rng = np.random.default_rng(3)
    a, b = rng.uniform(-0.45, 0.45, (300, 2)), rng.uniform(-0.45, 0.45, (300, 2))
    env = rng.integers(0, len(scene.envs), 300)
    free = segments_free(scene, env, a, b)
    expected = [check_path(scene, int(e), np.stack([s, g]), s, g).success for s, g, e in zip(a, b, env)]
    assert free.tolist() == expected
    assert 0 < free.sum() < 300


def _joins(result) -> tuple[np.ndarray, np.ndarray]:
    """The segment by which each reached path joins its two traces."""
    k = result.iterations[result.reached]
    paths = [p for p, r in zip(result.paths, result.reached) if r]
    return np.array([p[i] for p, i in zip(paths, k)]), np.array([p[i + 1] for p, i in zip(paths, k)])


def test_checked_planner_joins_only_through_free_segments_and_restarts_stalls():
    scene = load_scene("maze4")
    rng = np.random.default_rng(0)
    a, b = rng.uniform(-0.45, 0.45, (400, 2)), rng.uniform(-0.45, 0.45, (400, 2))
    blocked = ~segments_free(scene, np.zeros(400, int), a, b)
    starts, goals, env = a[blocked][:40], b[blocked][:40], np.zeros(40, int)
    spec = PlannerSpec(beta=0.01, d_g=0.02, max_iters=200)
    test = lambda s, g, e: segments_free(scene, e, s, g)
    # T = |q_g - q_s| walks both ends along the blocked straight line; unchecked, some meet inside a wall
    unchecked = plan(UnitTau(), starts, goals, env, spec)
    assert not segments_free(scene, env[unchecked.reached], *_joins(unchecked)).all()
    checked = plan(UnitTau(), starts, goals, env, spec.changed({"join": {"checked": True}}), test)
    assert checked.reached.any() and segments_free(scene, env[checked.reached], *_joins(checked)).all()
    restarting = spec.changed({"join": {"checked": True}, "restart": {"window": 20}})
    assert plan(UnitTau(), starts, goals, env, restarting, test).restarts.sum() > 0


def _maze_queries() -> tuple:
    """maze4 and 30 pairs of free points whose straight segment is not free."""
    scene = load_scene("maze4")
    rng = np.random.default_rng(1)
    a, b = rng.uniform(-0.45, 0.45, (400, 2)), rng.uniform(-0.45, 0.45, (400, 2))
    env = np.zeros(400, int)
    keep = segments_free(scene, env, a, a) & segments_free(scene, env, b, b) & ~segments_free(scene, env, a, b)
    return scene, a[keep][:30], b[keep][:30], env[:30]


def _edges(result, env) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The edges of every reached path: their starts, ends and environments."""
    edges = [(p[:-1], p[1:], np.full(len(p) - 1, e)) for p, e, ok in zip(result.paths, env, result.reached) if ok]
    return tuple(np.concatenate(part) for part in zip(*edges))


LOOKAHEAD = {"rule": "lookahead", "directions": 8, "pieces": 5, "free_only": True}


def test_long_gradient_steps_first_then_the_lookahead():
    """With the ``free_segment`` step rule and the lookahead as its fallback, the planner takes a gradient step
    of the long length where its segment is free and the lookahead's step of beta where it is not: every edge
    of a reached path free, long ones and short ones."""
    scene, starts, goals, env = _maze_queries()
    spec = PlannerSpec.model_validate({"beta": 0.05, "d_g": 0.07, "max_iters": 120, "join": {"checked": True},
                                       "step": {"rule": "free_segment", "length": 0.15, "fallback": LOOKAHEAD},
                                       "restart": {"window": 10, "jump": 4}})
    test = lambda s, g, e: segments_free(scene, e, s, g)  # noqa: E731
    result = plan(UnitTau(), starts, goals, env, spec, test, lambda p, e: speeds(scene, p, e))
    assert result.reached.any()
    a, b, e = _edges(result, env)
    assert segments_free(scene, e, a, b).all()
    steps = lambda r: np.concatenate([np.linalg.norm(np.diff(p, axis=0), axis=1) for p in r.paths])  # noqa: E731
    lengths = steps(result)
    assert np.isclose(lengths, 0.15, atol=1e-5).sum() > 10 and np.isclose(lengths, 0.05, atol=1e-5).sum() > 10
    plain = plan(UnitTau(), starts, goals, env, spec.changed({"step": LOOKAHEAD}), test,
                 lambda p, e: speeds(scene, p, e))
    assert not np.isclose(steps(plain), 0.15, atol=1e-5).any()


def test_free_steps_and_restarts_leave_every_edge_of_a_path_free():
    """A lookahead planner with ``free_only`` that restarts stalled pairs: every edge of every reached path
    passes the segment test (a restart records where its jump starts, so the path holds the tested
    jump, not a step and a jump in one edge); the iterations count iterations, not recorded points."""
    scene, starts, goals, env = _maze_queries()
    spec = PlannerSpec.model_validate({"beta": 0.05, "d_g": 0.07, "max_iters": 120, "step": LOOKAHEAD,
                                       "join": {"checked": True}, "restart": {"window": 10, "jump": 3}})
    result = plan(UnitTau(), starts, goals, env, spec, lambda s, g, e: segments_free(scene, e, s, g),
                  lambda p, e: speeds(scene, p, e))
    assert result.restarts.sum() > 0 and result.reached.any()
    a, b, e = _edges(result, env)
    assert segments_free(scene, e, a, b).all()
    lengths = np.concatenate([np.linalg.norm(np.diff(p, axis=0), axis=1) for p in result.paths])
    jumps = np.abs(lengths - spec.restart.jump * spec.beta) < 1e-5   # the jumps themselves are edges
    assert jumps.sum() >= result.restarts.sum() / 2   # each restart jumps both ends (unless blocked or clipped)
    assert (result.iterations[~result.reached] == spec.max_iters).all()


EMPTY = "name: empty\ndim: 2\nd_max: 0.1\nobstacles: []\n"


@pytest.mark.parametrize("reuse", [1, 4])
def test_value_iteration_method_fits_its_own_targets(tmp_path, tiny_training, reuse):
    """The bellman method (forward passes only) in an empty scene: a few steps lower its loss; with
    ``reuse`` r a step adds targets for a batch / r of the pairs and fits the last r steps' targets."""
    _, data, cfg = tiny_training(1)
    (tmp_path / "empty.yaml").write_text(EMPTY)
    method = Bellman(Bellman.Config(name="vi", type="bellman", steps=[0.1, 0.2], directions=4, piece_length=0.05,
                                    reuse=reuse), cfg, load_scene(str(tmp_path / "empty.yaml")))
    model = ModelConfig(fourier_features=8, encoder_width=16, encoder_blocks=1, generator_blocks=1)
    vi = TimeFieldModule(TimeField(2, 1, model), method, cfg)
    opt = torch.optim.Adam(vi.field.parameters(), lr=1e-2)
    batch = data.dataset[torch.arange(256)]
    torch.manual_seed(0)
    losses = []
    for _ in range(60):
        opt.zero_grad()
        loss = vi.training_step(batch, 0)
        loss.backward()
        opt.step()
        losses.append(float(loss))
    assert np.mean(losses[-10:]) < 0.5 * np.mean(losses[:10])
    assert [len(pool[0]) for pool in method.pool] == [256 // reuse] * reuse


def test_bellman_method_configs_are_checked():
    """Bad values and the options that were removed (greedy, fresh_fraction, weight) are refused."""
    import pydantic
    for bad in ({"greedy": True}, {"fresh_fraction": 0.5}, {"weight": 1.0}, {"steps": []}, {"reuse": 0},
                {"horizon": 0}, {"speed_grid": 4}):
        with pytest.raises(pydantic.ValidationError):
            Bellman.Config(name="x", type="bellman", **bad)


def test_lookahead_steps_around_what_the_gradient_walks_into(wall_scene):
    from pnmp.planning.evaluation import plan_queries

    scene = load_scene(str(wall_scene))
    start, goal = np.array([[-0.08, -0.3]]), np.array([[0.25, -0.3]])   # the wall spans -0.06 < x < 0.06
    spec = PlannerSpec(beta=0.03, d_g=0.05, max_iters=1)
    gradient = plan_queries(scene, UnitTau(), start, goal, np.zeros(1, int), spec)
    assert not scene.is_free(0, gradient.paths[0][1:2])[0]        # one step of -grad T lands in the wall
    lookahead = plan_queries(scene, UnitTau(), start, goal, np.zeros(1, int),
                             spec.changed({"step": {"rule": "lookahead", "directions": 8}}))
    step = lookahead.paths[0][1]
    assert scene.is_free(0, step[None])[0] and abs(np.linalg.norm(step - start[0]) - 0.03) < 1e-6


def test_speed_grid_reads_the_scene_speed_within_its_bound(wall_scene):
    """The grid oracle against the exact one at random points: within sqrt(2) h / (2 d_max), and refused for
    a scene it cannot hold."""
    scene = load_scene(str(wall_scene))
    gen = torch.Generator().manual_seed(0)
    points = torch.rand(4000, 2, generator=gen, dtype=torch.float64) - 0.5
    env = torch.zeros(len(points), dtype=torch.long)
    exact = SpeedOracle(scene)(points, env)
    oracle = SpeedOracle(scene, 129**2)
    gridded = oracle(points, env)
    bound = oracle.grid.error_bound(1 / scene.d_max)
    assert bound == pytest.approx(2**0.5 / 128 / scene.d_max / 2)
    assert float((gridded - exact).abs().max()) <= bound
    assert float((gridded - exact).abs().mean()) < bound / 10
    with pytest.raises(PnmpError, match="speed_grid"):
        SpeedOracle(dataclasses.replace(scene, robot=object()), 81)   # an arm's joint space


@pytest.mark.parametrize("per_environment", [False, True])
def test_candidate_times_match_the_field_pair_by_pair(per_environment):
    """tau_candidates (the other end encoded once per row) equals the field's own tau on the pairs."""
    from pnmp.model.build_field import build_field

    cfg = ModelConfig(fourier_features=8, encoder_width=16, encoder_blocks=1, generator_blocks=1,
                      per_environment=per_environment)
    field = build_field(2, 3, cfg)
    gen = torch.Generator().manual_seed(0)
    cand, other = torch.rand(40, 5, 2, generator=gen) - 0.5, torch.rand(40, 2, generator=gen) - 0.5
    env = torch.randint(0, 3, (40,), generator=gen)
    pairwise = field(cand.reshape(-1, 2), other.repeat_interleave(5, 0), env.repeat_interleave(5)).reshape(40, 5)
    assert torch.allclose(field.tau_candidates(cand, other, env), pairwise, atol=1e-6)


@pytest.mark.parametrize("per_environment", [False, True])
def test_planner_lookahead_decides_as_best_step(per_environment):
    """The planner's numpy step (tau of the candidates by the compiled forward pass, the speed on arrays)
    picks the candidate ``best_step`` picks with the field's own torch pass and the speed on tensors, given
    the same spread directions: the same points, to float32 rounding, among joins, spread steps and steps
    towards the other end."""
    from pnmp.model.bellman_targets import best_step, spread_directions
    from pnmp.model.build_field import build_field
    from pnmp.methods.bellman.lookahead_step import lookahead_step
    from pnmp.planning.time_gradients import TimeGradients

    scene = load_scene("maze4")   # 8 environments, walls 0.04 thick
    cfg = ModelConfig(fourier_features=16, encoder_width=24, encoder_blocks=2, generator_blocks=2,
                      fourier_std=2.0, per_environment=per_environment)
    field = build_field(2, 2, cfg).eval()
    rng = np.random.default_rng(0)
    q = rng.uniform(-0.45, 0.45, (40, 2)).astype(np.float32)
    other = np.concatenate([rng.uniform(-0.45, 0.45, (30, 2)), q[30:] + 0.02]).astype(np.float32)  # 10 near
    env = rng.integers(0, 2, 40)
    passes = TimeGradients(field, small_candidates=40 * 9)   # all 40 rows' 9 candidates compiled
    assert passes.compiled is not None
    spread = spread_directions(40, 8, 2, torch.empty(0), torch.Generator().manual_seed(3)).numpy()
    fast = lookahead_step(passes, q, other, env, spread, lambda p, e: speeds(scene, p, e), 0.03, 4)
    with torch.no_grad():
        _, _, point, joined = best_step(field.travel_time_candidates, torch.from_numpy(q), torch.from_numpy(other),
                                        torch.from_numpy(env), SpeedOracle(scene), [0.03], 8, 0.03 / 4,
                                        torch.Generator().manual_seed(3))
    np.testing.assert_allclose(fast, point.numpy(), atol=1e-6)
    toward = q + 0.03 * (other - q) / np.linalg.norm(other - q, axis=1, keepdims=True)
    spread = ~np.isclose(fast, toward, atol=1e-6).all(1) & ~joined.numpy()
    assert 0 < joined.sum() and 0 < spread.sum() < 40


def test_auto_grid_and_roadmap_serve_point_robots_and_stay_off_for_a_robot(wall_scene, tmp_path):
    """``auto`` (the method file's): the S* grid and the roadmap for a point robot, neither for an arm, so
    `bellman` trains on any robot without a line of YAML; a value set explicitly is kept; a family's roadmap
    has as many nodes per environment as its all-pairs tables' budget allows."""
    from test_moveit import write_world

    from pnmp.methods.bellman import POINT_ROADMAP_NODES, POINT_SPEED_GRID, ROADMAP_BYTES, Bellman, family_roadmap_nodes
    from pnmp.scenes.scene import load_scene_file
    from pnmp.training_config import TrainConfig

    train = TrainConfig(epochs=1, steps_per_epoch=1, batch_size=8)
    auto = Bellman.Config(name="bellman", type="bellman", speed_grid="auto", roadmap_nodes="auto")
    point = Bellman(auto, train, load_scene_file(wall_scene))
    assert (point.cfg.speed_grid, point.cfg.roadmap_nodes) == (POINT_SPEED_GRID, POINT_ROADMAP_NODES)
    arm = Bellman(auto, train, load_scene_file(write_world(tmp_path / "arm")))
    assert (arm.cfg.speed_grid, arm.cfg.roadmap_nodes) == (None, None)
    kept = Bellman(auto.model_copy(update={"roadmap_nodes": 64}), train, load_scene_file(wall_scene))
    assert kept.cfg.roadmap_nodes == 64
    for n_envs in (1, 32, 100, 128, 1000):   # a family: the most nodes whose tables fit the budget
        n = family_roadmap_nodes(n_envs)
        assert n <= POINT_ROADMAP_NODES and n_envs * n ** 2 * 4 <= ROADMAP_BYTES
        assert n == POINT_ROADMAP_NODES or n_envs * (n + 1) ** 2 * 4 > ROADMAP_BYTES
