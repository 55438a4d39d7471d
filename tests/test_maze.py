"""The maze2d scene family: perfect mazes read back from their geometry, seeded, with corridors FMM can plan."""

from __future__ import annotations

from collections import deque

import numpy as np
import pytest

from pnmp.baselines import make_baseline
from pnmp.errors import PnmpError
from pnmp.planning.metrics import check_path
from pnmp.scenes.scene_config import GeneratorSpec
from pnmp_app.conf import load_scene
from pnmp.scenes.generators import generate
from pnmp.scenes.generators.maze import cell_centers


def openings(scene, env: int) -> set[frozenset]:
    """Neighbouring cells whose shared edge has free space at its midpoint, read from the wall boxes."""
    cells = scene.config.generator.params["cells"]
    c = 1.0 / cells
    pairs = [((i, j), (i + di, j + dj)) for i in range(cells) for j in range(cells) for di, dj in ((1, 0), (0, 1))
             if i + di < cells and j + dj < cells]
    mids = np.array([[-0.5 + (a[0] + b[0] + 1) * c / 2, -0.5 + (a[1] + b[1] + 1) * c / 2] for a, b in pairs])
    free = scene.clearance(env, mids) > 0
    return {frozenset(p) for p, f in zip(pairs, free) if f}


def tree_distances(edges: set[frozenset], start: tuple[int, int]) -> dict[tuple[int, int], int]:
    """Breadth-first number of cell steps from ``start`` through the openings."""
    dist, todo = {start: 0}, deque([start])
    while todo:
        cell = todo.popleft()
        for edge in edges:
            if cell in edge:
                (other,) = edge - {cell}
                if other not in dist:
                    dist[other] = dist[cell] + 1
                    todo.append(other)
    return dist


@pytest.mark.parametrize("name", ["maze4", "maze6"])
def test_every_maze_is_a_spanning_tree_of_its_cells(name):
    scene = load_scene(name)
    cells = scene.config.generator.params["cells"]
    assert len(scene.envs) == 8
    for env in range(len(scene.envs)):
        edges = openings(scene, env)
        assert len(edges) == cells**2 - 1                                 # a tree has n - 1 edges ...
        assert len(tree_distances(edges, (0, 0))) == cells**2             # ... and a connected one no cycle


def test_mazes_are_seeded_and_differ_between_environments():
    a, b = load_scene("maze4"), load_scene("maze4")
    for ea, eb in zip(a.envs, b.envs):
        assert np.array_equal(ea.centers, eb.centers) and np.array_equal(ea.halves, eb.halves)
    trees = [openings(a, e) for e in range(len(a.envs))]
    assert len({frozenset(t) for t in trees}) == len(trees)
    other = generate(GeneratorSpec(type="maze", seed=1, n_envs=1, params={"cells": 4}), 2, "test")[0]
    assert not np.array_equal(other.centers, a.envs[0].centers)


@pytest.mark.parametrize("name", ["maze4", "maze6"])
def test_cell_centres_are_free_and_walls_block_straight_lines(name):
    scene = load_scene(name)
    params = scene.config.generator.params
    corridor = 1.0 / params["cells"] - params["wall"]
    centres = cell_centers(params["cells"])
    for env in range(len(scene.envs)):
        clearance = scene.clearance(env, centres)
        assert np.all(clearance >= corridor / 2 - 1e-9) and np.all(clearance > scene.d_max)
        blocked = [not check_path(scene, env, np.stack([centres[0], g]), centres[0], g).success for g in centres[1:]]
        assert any(blocked)


def test_walls_reach_the_boundary_only_as_the_outer_wall():
    closed = generate(GeneratorSpec(type="maze", n_envs=1, params={"cells": 4, "wall": 0.04}), 2, "t")[0]
    opened = generate(GeneratorSpec(type="maze", n_envs=1, params={"cells": 4, "wall": 0.04, "outer_wall": False}), 2, "t")[0]
    mid = -0.5 + (np.arange(4) + 0.5) / 4                                 # beside each boundary cell
    edge = np.concatenate([np.stack([np.full(4, x), mid], 1) for x in (-0.49, 0.49)]
                          + [np.stack([mid, np.full(4, y)], 1) for y in (-0.49, 0.49)])
    assert np.all(closed.clearance(edge) < 0)
    assert np.all(opened.clearance(edge) > 0)
    for env in (closed, opened):
        assert np.all(np.abs(env.centers) + env.halves <= 0.5 + 1e-12)


def test_fmm_plans_the_longest_detour_through_the_corridors():
    scene = load_scene("maze4")
    cells = scene.config.generator.params["cells"]
    edges = openings(scene, 0)
    far = max(tree_distances(edges, (0, 0)).items(), key=lambda kv: kv[1])
    start, goal = cell_centers(cells)[[0, far[0][0] * cells + far[0][1]]]
    assert far[1] >= cells                                                # a detour of at least `cells` steps
    baseline, params = make_baseline("fmm", {}, "fmm")
    queries = {"starts": start[None], "goals": goal[None], "env": np.zeros(1, np.int64)}
    path = baseline.solve(scene, queries, params, progress=False).paths[0]
    check = check_path(scene, 0, path, start, goal)
    assert check.success, check.reason
    assert check.length > max(np.linalg.norm(goal - start), far[1] / cells / np.sqrt(2))   # corners cut at most


def test_bad_maze_parameters_are_one_line_errors():
    with pytest.raises(PnmpError, match="params.wall"):
        generate(GeneratorSpec(type="maze", params={"cells": 4, "wall": 0.3}), 2, "maze.yaml: generator")
    with pytest.raises(PnmpError, match="2-D workspace"):
        generate(GeneratorSpec(type="maze"), 3, "maze.yaml: generator")
    with pytest.raises(PnmpError, match="params.doors: unknown parameter"):
        generate(GeneratorSpec(type="maze", params={"doors": 2}), 2, "maze.yaml: generator")
