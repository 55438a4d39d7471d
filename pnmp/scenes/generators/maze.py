"""Perfect 2-D mazes: a random spanning tree of a grid of cells, drawn as thin axis-aligned wall boxes.

Cell (i, j) of a ``cells`` x ``cells`` grid covers [-0.5 + i c, -0.5 + (i + 1) c] x [-0.5 + j c, ...] with
c = 1 / cells. The tree comes from a randomized depth-first search (the recursive backtracker), so any two
cells are joined by exactly one corridor route. Every grid-line segment between two cells the tree does not
join is a wall; neighbouring collinear segments are merged into one box ``wall`` thick, centred on its grid
line and extended by wall / 2 past its ends (walls meet at the corners), clipped to the workspace. Every
corridor is then c - wall wide, the outer ones included.
"""

from __future__ import annotations

import itertools
from typing import Annotated

import numpy as np
from pydantic import Field

from pnmp.errors import PnmpError
from pnmp.scenes.environment import BoxEnvironment
from pnmp.scenes.generators import register

Cell = tuple[int, int]
STEPS = ((1, 0), (-1, 0), (0, 1), (0, -1))


def spanning_tree(cells: int, rng: np.random.Generator) -> set[frozenset[Cell]]:
    """Randomized depth-first search from a random cell: step to a random unvisited neighbour, back up when
    there is none; the steps taken are the tree's cells^2 - 1 edges (the openings between cells)."""
    start = (int(rng.integers(cells)), int(rng.integers(cells)))
    visited, stack, edges = {start}, [start], set()
    while stack:
        i, j = stack[-1]
        fresh = [(i + di, j + dj) for di, dj in STEPS
                 if 0 <= i + di < cells and 0 <= j + dj < cells and (i + di, j + dj) not in visited]
        if not fresh:
            stack.pop()
            continue
        nxt = fresh[int(rng.integers(len(fresh)))]
        visited.add(nxt)
        edges.add(frozenset(((i, j), nxt)))
        stack.append(nxt)
    return edges


def _runs(flags: list[bool]) -> list[tuple[int, int]]:
    """(first, last) index of every maximal run of True in ``flags``."""
    out, m = [], 0
    for value, group in itertools.groupby(flags):
        n = len(list(group))
        if value:
            out.append((m, m + n - 1))
        m += n
    return out


def wall_boxes(cells: int, openings: set[frozenset[Cell]], wall: float,
               outer_wall: bool) -> tuple[np.ndarray, np.ndarray]:
    """Corners (lo, hi), each (M, 2), of the merged wall boxes of the maze with these ``openings``.

    Grid line k of ``axis`` (x = -0.5 + k c for axis 0) separates cells k - 1 and k along that axis; its
    segment m is closed when the two cells beside it are not joined (lines 0 and ``cells`` are the outer wall)."""
    c = 1.0 / cells
    los, his = [], []
    for axis, k in itertools.product((0, 1), range(cells + 1)):
        def closed(m: int) -> bool:
            if k in (0, cells):
                return outer_wall
            a, b = ((k - 1, m), (k, m)) if axis == 0 else ((m, k - 1), (m, k))
            return frozenset((a, b)) not in openings

        line = -0.5 + k * c
        for first, last in _runs([closed(m) for m in range(cells)]):
            lo, hi = np.empty(2), np.empty(2)
            lo[axis], hi[axis] = line - wall / 2, line + wall / 2
            lo[1 - axis], hi[1 - axis] = -0.5 + first * c - wall / 2, -0.5 + (last + 1) * c + wall / 2
            los.append(np.clip(lo, -0.5, 0.5))
            his.append(np.clip(hi, -0.5, 0.5))
    return np.array(los).reshape(-1, 2), np.array(his).reshape(-1, 2)


def cell_centers(cells: int) -> np.ndarray:
    """Centres of the cells, (cells^2, 2), cell (i, j) at row i * cells + j."""
    mid = -0.5 + (np.arange(cells) + 0.5) / cells
    return np.stack(np.meshgrid(mid, mid, indexing="ij"), -1).reshape(-1, 2)


@register("maze")
def maze(dim: int, rng: np.random.Generator, cells: Annotated[int, Field(ge=2, le=64)] = 4, wall: float = 0.02,
         outer_wall: bool = True) -> BoxEnvironment:
    """A seeded perfect maze of ``cells`` x ``cells`` cells with walls ``wall`` thick (an outer wall too
    when ``outer_wall``), as boxes in [-0.5, 0.5]^2."""
    if dim != 2:
        raise PnmpError(f"generator maze: builds a 2-D workspace, got dim {dim}")
    if not 0 < wall < 1.0 / cells:
        raise PnmpError(f"generator maze: params.wall: expected a thickness in (0, 1/cells = {1.0 / cells:.4g}), got {wall}")
    lo, hi = wall_boxes(cells, spanning_tree(cells, rng), wall, outer_wall)
    return BoxEnvironment((lo + hi) / 2, (hi - lo) / 2)
