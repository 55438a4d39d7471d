"""The planner's loop: the compiled descent and line of sight in compiled chunks against stepping one
iteration at a time, the straight segment first, long steps along free segments, the segment walk."""

import numpy as np
import pytest
import torch

from pnmp.model.model_config import ModelConfig
from pnmp.model.network import TimeField
from pnmp.planning.metrics import segments_free
from pnmp.planning.planner import plan
from pnmp.planning.planner_config import PlannerSpec
from pnmp.planning.time_gradients import SMALL_BATCH, TimeGradients
from pnmp.scenes import build_scene
from pnmp.scenes.environment import BoxEnvironment
from pnmp.scenes.scene import SceneParts, with_speed_model
from pnmp.scenes.scene_config import SceneConfig
from pnmp.scenes.speed import speeds

from unit_tau import UnitTau

CFG = ModelConfig(fourier_features=16, encoder_width=24, encoder_blocks=2, generator_blocks=2, fourier_std=2.0)


def _queries(dim: int, n: int, envs: int, seed: int = 0):
    gen = torch.Generator().manual_seed(seed)
    xs, xg = torch.rand(n, dim, generator=gen) - 0.5, torch.rand(n, dim, generator=gen) - 0.5
    return xs, xg, torch.randint(0, envs, (n,), generator=gen)


@pytest.mark.parametrize("n", [6, SMALL_BATCH + 18])   # a few queries from the start; many, then the last few
def test_the_compiled_descent_takes_the_loops_steps(n):
    """The plain planner (no segment tests, no stalls) descends in one compiled call once a few queries are
    left: the same ends at every iteration, and the same iteration of meeting, as stepping in a loop here."""
    model = TimeField(2, 1, CFG).eval()
    xs, xg, env = (a.numpy() for a in _queries(2, n, 1, seed=3))
    spec = PlannerSpec(beta=0.03, d_g=0.05, max_iters=24, join={"straight_first": False})
    got = plan(model, xs, xg, env, spec)
    grads, qs, qg = TimeGradients.of(model), xs.copy(), xg.copy()
    met, traces = np.full(len(xs), -1), [(qs.copy(), qg.copy())]
    met[np.linalg.norm(qs - qg, axis=1) < spec.d_g] = 0   # ends within d_g from the start: met at once
    for it in range(1, spec.max_iters + 1):
        live = met < 0
        if not live.any():
            break
        qs[live], qg[live] = grads.step(qs[live], qg[live], env[live], spec.beta)
        met[live & (np.linalg.norm(qs - qg, axis=1) < spec.d_g)] = it
        traces.append((qs.copy(), qg.copy()))
    reached = met >= 0
    assert 0 < reached.sum() < len(xs) and met.max() > 5    # some meet after several steps, some never
    if n > SMALL_BATCH:   # the descent took over mid-way, with meetings left to it
        switch = np.sort(met[reached])[n - SMALL_BATCH - 1]
        assert (met[reached] > switch).any()
    np.testing.assert_array_equal(got.reached, reached)
    np.testing.assert_array_equal(got.iterations[reached], met[reached])
    for i in range(len(xs)):
        last = met[i] if reached[i] else len(traces) - 1
        want = np.concatenate([[t[0][i] for t in traces[: last + 1]], [t[1][i] for t in traces[: last + 1]][::-1]])
        np.testing.assert_allclose(got.paths[i], want, atol=1e-6)


def test_straight_segment_first_answers_free_queries_at_iteration_zero():
    scene = build_scene(SceneConfig.model_validate(
        {"name": "wall", "dim": 2, "d_max": 0.1, "obstacles": [{"type": "box", "center": [0.0, 0.0], "size": [0.1, 0.6]}]}),
        None, None)
    starts = np.array([[-0.4, 0.4], [-0.4, 0.0], [-0.4, -0.45]])
    goals = np.array([[0.4, 0.4], [0.4, 0.0], [0.4, -0.45]])      # the middle one crosses the wall
    env = np.zeros(3, int)
    test = lambda a, b, e: segments_free(scene, e, a, b)  # noqa: E731
    model = TimeField(2, 1, CFG).eval()
    spec = PlannerSpec(beta=0.03, d_g=0.05, max_iters=5)
    result = plan(model, starts, goals, env, spec, test)
    assert result.iterations.tolist()[0] == 0 and result.iterations.tolist()[2] == 0
    assert result.iterations[1] > 0
    np.testing.assert_allclose(result.paths[0], np.stack([starts[0], goals[0]]).astype(np.float32))
    off = plan(model, starts, goals, env, spec.changed({"join": {"straight_first": False, "line_of_sight_every": 0}}), test)
    assert (off.iterations > 0).all()


def test_long_steps_are_taken_along_free_segments_only():
    """With the ``free_segment`` step rule, a step is its length long where its segment is free and beta long
    where it is not:
    ends pointed at each other (tau = 1, so every step is the step length) step long in the open and short
    at a wall; in the open they meet in a third of the iterations that steps of beta take."""
    scene = build_scene(SceneConfig.model_validate(
        {"name": "wall", "dim": 2, "d_max": 0.1, "obstacles": [{"type": "box", "center": [0.0, -0.25], "size": [0.12, 0.5]}]}),
        None, None)
    starts, goals = np.array([[-0.4, -0.2], [-0.4, 0.3]]), np.array([[0.4, -0.2], [0.4, 0.3]])   # across the wall; in the open
    env = np.zeros(2, int)
    test = lambda a, b, e: segments_free(scene, e, a, b)  # noqa: E731
    spec = PlannerSpec(beta=0.02, d_g=0.07, max_iters=30, step={"rule": "free_segment", "length": 0.06},
                       join={"straight_first": False, "line_of_sight_every": 0})
    result = plan(UnitTau(), starts, goals, env, spec, test)
    trace = result.paths[0][: result.iterations[0] + 1]              # the start's end, across the wall
    lengths = np.linalg.norm(np.diff(trace, axis=0), axis=1)
    long = np.isclose(lengths, 0.06, atol=1e-6)
    assert (long | np.isclose(lengths, 0.02, atol=1e-6)).all() and long.any() and not long.all()
    assert test(trace[:-1][long], trace[1:][long], env[:1].repeat(long.sum())).all()
    short = trace[:-1][~long]                                         # where a long step would not be free
    assert not test(short, short + [0.06, 0.0], env[:1].repeat(len(short))).any()
    plain = plan(UnitTau(), starts[1:], goals[1:], env[1:], spec.changed({"step": {"rule": "gradient"}}), test)
    assert result.iterations[1] == 7 and plain.iterations[0] == 19   # gaps 0.8 - 0.12 k and 0.8 - 0.04 k below 0.07
    with pytest.raises(ValueError, match="step.length"):
        PlannerSpec(beta=0.03, step={"rule": "free_segment", "length": 0.03})


def test_line_of_sight_in_compiled_chunks_decides_as_the_loop(monkeypatch):
    """With ``join.line_of_sight_every`` k, a few queries descend in compiled calls of up to k steps and are joined at
    every k-th iteration when their segment is free: the same iterations and paths as the loop that steps
    one iteration at a time (the torch pass) and tests the segment at the same iterations."""
    scene = build_scene(SceneConfig.model_validate(
        {"name": "wall", "dim": 2, "d_max": 0.1, "obstacles": [{"type": "box", "center": [0.0, 0.0], "size": [0.1, 0.6]}]}),
        None, None)
    rng = np.random.default_rng(5)
    y = rng.uniform(-0.25, 0.25, (2, 10))
    xs = np.stack([rng.uniform(-0.45, -0.15, 10), y[0]], 1).astype(np.float32)   # the wall between each start
    xg = np.stack([rng.uniform(0.15, 0.45, 10), y[1]], 1).astype(np.float32)     # and its goal
    env = np.zeros(10, int)
    test = lambda a, b, e: segments_free(scene, e, a, b)  # noqa: E731
    model = TimeField(2, 1, CFG).eval()
    spec = PlannerSpec(beta=0.03, d_g=0.05, max_iters=60, join={"line_of_sight_every": 3})
    chunked = plan(model, xs, xg, env, spec, test)
    monkeypatch.setattr(TimeGradients, "compiled_one", lambda self, n: None)
    looped = plan(model, xs, xg, env, spec, test)
    joined = chunked.reached & (chunked.iterations > 0) & (chunked.iterations % 3 == 0)
    assert joined.any() and (chunked.iterations % 3 > 0).any()   # joined by line of sight, and met within d_g
    np.testing.assert_array_equal(chunked.reached, looped.reached)
    np.testing.assert_array_equal(chunked.iterations, looped.iterations)
    for got, want in zip(chunked.paths, looped.paths):
        np.testing.assert_allclose(got, want, atol=1e-4)


@pytest.mark.parametrize("dim", [2, 3])
def test_the_compiled_segment_walk_gives_the_verdicts_of_every_check_point(dim):
    """Among boxes, ``segments_free`` walks each segment by conservative advancement in compiled code: the
    same verdicts as testing all of its check points (n = ceil(L / resolution) + 1, both ends in the
    workspace), on random segments, some leaving the workspace, in three environments of 12, 5 and 9 boxes
    tested in one call (``Scene.boxes``); and ``speeds`` of the rows is each environment's own S*."""
    rng = np.random.default_rng(dim)

    def environment(count: int) -> BoxEnvironment:
        centers, sizes = rng.uniform(-0.4, 0.4, (count, dim)), rng.uniform(0.02, 0.2, (count, dim))
        return BoxEnvironment(centers, sizes / 2)

    config = SceneConfig.model_validate({"name": "boxes", "dim": dim, "d_max": 0.1, "generator": {
        "type": "random_boxes", "seed": 0, "n_envs": 3}})
    scene = with_speed_model(SceneParts(config=config, envs=tuple(environment(m) for m in (12, 5, 9)), source=None))
    a, b = rng.uniform(-0.52, 0.52, (2, 600, dim))
    env = rng.integers(0, 3, 600)
    got = segments_free(scene, env, a, b)
    n = np.maximum(1, np.ceil(np.linalg.norm(b - a, axis=1) / scene.path_resolution)).astype(int) + 1
    every = [scene.in_workspace(a[i : i + 1])[0] and scene.in_workspace(b[i : i + 1])[0]
             and bool((scene.clearance(env[i], a[i] + np.linspace(0, 1, n[i])[:, None] * (b[i] - a[i])) > 0).all())
             for i in range(len(a))]
    np.testing.assert_array_equal(got, every)
    assert 0.1 < got.mean() < 0.9
    own = np.concatenate([scene.speed(int(e), a[env == e]) for e in range(3)])
    np.testing.assert_array_equal(speeds(scene, a, env)[np.argsort(env, kind="stable")], own.astype(np.float32))
