"""Micro-benchmark of ``Grid.read_torch``, the planner's and bellman's read of S* from a speed grid: its
multilinear read of a stack of grids at random points, and the same read with its gradient (what an
environment-conditioned field's distance features read). With ``--baseline FILE`` (a ``pnmp/grid.py`` of
another commit: ``git show REV:pnmp/grid.py > FILE``), that file's read is timed alternately with this one's
on the same points, so a change is measured under the same load. One thread.
Usage: python benchmarks/grid_read.py [--nodes 128] [--envs 8] [--points 200000] [--repeats 30] [--baseline FILE]
"""

from __future__ import annotations

import argparse
import importlib.util
import statistics
import sys
import time

import torch

from pnmp.grid import Grid


def grid_class(path: str):
    """The ``Grid`` class of the module file ``path``."""
    spec = importlib.util.spec_from_file_location("baseline_grid", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module   # dataclasses look their module up
    spec.loader.exec_module(module)
    return module.Grid


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--nodes", type=int, default=128, help="grid nodes per axis (3-D)")
    parser.add_argument("--envs", type=int, default=8, help="grids in the stack")
    parser.add_argument("--points", type=int, default=200_000)
    parser.add_argument("--repeats", type=int, default=30)
    parser.add_argument("--baseline", help="a grid.py to time against")
    args = parser.parse_args()
    torch.set_num_threads(1)
    gen = torch.Generator().manual_seed(0)
    values = torch.rand(args.envs, *(args.nodes,) * 3, generator=gen)
    points = torch.rand(args.points, 3, generator=gen) - 0.5
    env = torch.randint(0, args.envs, (args.points,), generator=gen)
    reads = {"this": lambda: Grid.cube(args.nodes, 3).read_torch(values, points, env),
             "this, with gradient": lambda: Grid.cube(args.nodes, 3).read_torch(values, points, env, gradient=True)}
    if args.baseline:
        old = grid_class(args.baseline).cube(args.nodes, 3)
        reads["baseline"] = lambda: old.read_torch(values, points, env)
    times = {name: [] for name in reads}
    for _ in range(args.repeats):   # alternately, so that a change in load touches every read alike
        for name, read in reads.items():
            t0 = time.perf_counter()
            read()
            times[name].append(time.perf_counter() - t0)
    for name, seconds in times.items():
        print(f"{name}: median {statistics.median(seconds) * 1e3:.1f} ms, min {min(seconds) * 1e3:.1f} ms "
              f"({args.points} points, {args.envs} x {args.nodes}^3 float32, {args.repeats} repeats)")


if __name__ == "__main__":
    main()
