"""The regular grid: multilinear reads (numpy and torch, one grid or one per environment), their error
bound, and fast marching in free space."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from pnmp.grid import Grid

BOX = Grid((-0.5, -0.2, 0.1), (0.5, 0.6, 0.4), (5, 7, 4))   # anisotropic: h = (0.25, 0.133, 0.1)
SLOPE, OFFSET = np.array([1.5, -2.0, 0.7]), 0.3


def linear(q: np.ndarray) -> np.ndarray:
    return q @ SLOPE + OFFSET


def test_reads_of_a_linear_function_are_exact_and_clamp_outside():
    values = BOX.sample(linear, chunk=11)   # chunks that do not divide the node count
    assert values.shape == BOX.shape
    points = np.random.default_rng(0).uniform(np.array(BOX.lower) - 0.3, np.array(BOX.upper) + 0.3, (2000, 3))
    truth = linear(np.clip(points, BOX.lower, BOX.upper))   # outside: the nearest boundary point
    assert not np.array_equal(truth, linear(points))         # some points are outside
    by_numpy = BOX.read(values, points)
    by_torch = BOX.read_torch(torch.from_numpy(values), torch.from_numpy(points), chunk=300).numpy()
    np.testing.assert_allclose(by_numpy, truth, rtol=0, atol=1e-12)
    np.testing.assert_allclose(by_torch, truth, rtol=0, atol=1e-12)
    np.testing.assert_allclose(by_torch, by_numpy, rtol=0, atol=1e-12)
    leading = BOX.read_torch(torch.from_numpy(values), torch.from_numpy(points).reshape(40, 50, 3))
    assert leading.shape == (40, 50) and torch.equal(leading.reshape(-1), torch.from_numpy(by_torch))


@pytest.mark.parametrize("lipschitz", [1.0, 2.5])
def test_error_bound_holds_and_is_reached_at_a_cell_centre(lipschitz):
    """f = L |x - c| with c the centre of a cell: the read errs by at most L |h| / 2, and by exactly that
    at c (every corner is |h| / 2 away)."""
    centre = np.array(BOX.lower) + 1.5 * BOX.spacing

    def cone(q: np.ndarray) -> np.ndarray:
        return lipschitz * np.linalg.norm(q - centre, axis=1)

    values = BOX.sample(cone)
    points = np.concatenate([centre[None], np.random.default_rng(1).uniform(BOX.lower, BOX.upper, (5000, 3))])
    bound = BOX.error_bound(lipschitz)
    np.testing.assert_allclose(bound, lipschitz * np.linalg.norm(BOX.spacing) / 2)
    for read in (BOX.read(values, points),
                 BOX.read_torch(torch.from_numpy(values), torch.from_numpy(points)).numpy()):
        error = np.abs(read - cone(points))
        assert error.max() <= bound + 1e-12
        assert error[0] == pytest.approx(bound, abs=1e-12)


def test_per_environment_read_picks_each_points_environment():
    """Environment e holds linear + 10 e: a read from the stack equals the read of grid env[j] alone."""
    base = BOX.sample(linear)
    stack = torch.from_numpy(np.stack([base + 10 * e for e in range(3)]))
    gen = torch.Generator().manual_seed(0)
    points = torch.rand(600, 3, generator=gen, dtype=torch.float64) * torch.tensor([1.0, 0.8, 0.3]) \
        + torch.tensor(BOX.lower)
    env = torch.randint(0, 3, (600,), generator=gen)
    read = BOX.read_torch(stack, points, env, chunk=128)
    torch.testing.assert_close(read, torch.from_numpy(linear(points.numpy())) + 10 * env, rtol=0, atol=1e-12)
    for e in range(3):
        sel = env == e
        assert torch.equal(read[sel], BOX.read_torch(stack[e], points[sel]))


@pytest.mark.parametrize("grid, source", [(Grid.cube(65, 2), [-0.2, 0.1]), (Grid.cube(33, 3), [0.1, -0.2, 0.3]),
                                          (Grid((-1.0, 0.0), (1.0, 0.5), (41, 21)), [0.3, 0.2])])
def test_fmm_travel_time_in_free_space_is_the_distance_over_the_speed(grid, source):
    """At speed 1/2 everywhere, T = 2 |x - source| within 1.5 cells of travel (measured: 1.1)."""
    source = np.array(source)
    distance = np.linalg.norm(grid.nodes() - source, axis=1).reshape(grid.shape)
    t = grid.travel_time(np.full(grid.shape, 0.5), source)
    assert np.abs(t - 2 * distance).max() <= 2 * 1.5 * grid.spacing.max()
