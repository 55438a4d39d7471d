"""The roadmap's travel times (value iteration on a sampled graph, solved exactly) against the exact detour
round a wall with a door, and the bracket they put on a Bellman target."""

from __future__ import annotations

import math

import pytest
import torch

from pnmp.errors import PnmpError
from pnmp.methods.bellman import Bellman
from pnmp.model.roadmap import Roadmap
from pnmp.training_config import TrainConfig
from pnmp_app.conf import load_scene

WALL, DOOR = (0.0, 0.04), (0.25, 0.35)   # a wall 0 < x < 0.04 with a door 0.25 < y < 0.35
INSIDE = 0.02                            # the speed inside the wall


def door_wall(points: torch.Tensor, env: torch.Tensor) -> torch.Tensor:
    x, y = points[:, 0], points[:, 1]
    wall = (x > WALL[0]) & (x < WALL[1]) & ~((y > DOOR[0]) & (y < DOOR[1]))
    return torch.where(wall, INSIDE, 1.0).to(points.dtype)


def roadmap(nodes: int) -> Roadmap:
    return Roadmap(door_wall, 1, 2, INSIDE, nodes, neighbours=12, connect=4, piece_length=0.01, seed=0)


def test_roadmap_times_are_real_detours_close_to_the_shortest():
    """From (-0.3, y) to (0.3, y) below the door the shortest path touches the door's lower corners:
    T = |a - (0, 0.25)| + 0.04 + |(0.04, 0.25) - b|, against 0.56 + 0.04 / 0.02 straight through the wall.
    R is the cost of a path, so at least T, and within 12% of it on 2000 nodes joined to their 12 nearest."""
    ys = torch.linspace(-0.4, 0.1, 6)
    a = torch.stack([torch.full_like(ys, -0.3), ys], 1)
    b = torch.stack([torch.full_like(ys, 0.3), ys], 1)
    corner = lambda x, y: math.hypot(x, DOOR[0] - y)
    exact = torch.tensor([corner(0.3, float(y)) + 0.04 + corner(0.26, float(y)) for y in ys])
    r = roadmap(2000).upper_times(a, b, torch.zeros(len(a), dtype=torch.long))
    assert (r >= 0.995 * exact).all() and (r <= 1.12 * exact).all(), (r / exact).tolist()
    assert (r < 0.56 + 0.04 / INSIDE).all()


def test_bracket_keeps_a_target_between_the_graph_value_and_its_slack():
    a, b = torch.tensor([[-0.3, -0.2]] * 3), torch.tensor([[0.3, -0.2]] * 3)
    env = torch.zeros(3, dtype=torch.long)
    graph = roadmap(500)
    r = graph.upper_times(a, b, env)
    target = torch.stack([0.5 * r[0], 0.95 * r[1], 2 * r[2]])   # too low, within, too high
    kept = graph.bracket(target, a, b, env, slack=0.1)
    assert torch.allclose(kept, torch.stack([r[0] / 1.1, 0.95 * r[1], r[2]]))


def test_a_near_pair_in_free_space_gets_its_straight_segment():
    a, b = torch.tensor([[-0.3, 0.0]]), torch.tensor([[-0.25, 0.01]])
    r = roadmap(200).upper_times(a, b, torch.zeros(1, dtype=torch.long))
    assert torch.allclose(r, (b - a).norm(dim=1))


def test_the_measured_stretch_shrinks_as_the_graph_grows():
    """The 95th percentile of D / |n_j - n_i| over free pairs: above 1 (graph paths zigzag), and lower on a
    denser graph."""
    sparse, dense = roadmap(300).stretch, roadmap(2000).stretch
    assert 1 < dense < sparse < 1.5


def test_a_roadmap_too_large_for_memory_is_a_one_line_error(tmp_path):
    """8 environments of 9000 nodes would hold 2.4 GiB of all-pairs times: refused, naming the key."""
    cfg = Bellman.Config(name="bellman", type="bellman", roadmap_nodes=9000)
    with pytest.raises(PnmpError, match=r"roadmap_nodes \(9000\).*2\.4 GiB for 8 environments"):
        Bellman(cfg, TrainConfig.model_construct(), load_scene("maze4"))
