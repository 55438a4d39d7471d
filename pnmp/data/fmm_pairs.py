"""Expert data for the supervised baseline: pairs labelled with fast-marching travel times.

For each environment, ``sources_per_env`` sources are drawn uniformly in free space (clearance > d_min);
FMM from each gives T(source, node) on the grid, and ``pairs_per_source`` free nodes become goals.
"""

from __future__ import annotations

import numpy as np

from pnmp.bars import Bar
from pnmp.data.data_config import SupervisedConfig
from pnmp.grid import Grid, grid_nodes_where
from pnmp.scenes import Scene
from pnmp.scenes.speed import speed_grid


def fmm_pairs(scene: Scene, cfg: SupervisedConfig, grid: int, progress: bool = False) -> dict[str, np.ndarray]:
    """The pairs, their environments and FMM times on a ``grid``^dim grid over [-0.5, 0.5]^dim."""
    cube = Grid.cube(grid, scene.dim)
    nodes = cube.nodes()
    out: dict[str, list[np.ndarray]] = {"starts": [], "goals": [], "env": [], "time": []}
    total = len(scene.envs) * cfg.sources_per_env
    with Bar(f"FMM labels on a {grid}^{scene.dim} grid", total, disable=not progress) as bar:
        for env in range(len(scene.envs)):
            rng = np.random.default_rng([cfg.seed, env])
            free = grid_nodes_where(scene.clearance(env, nodes) > scene.d_min, f"{scene.source}: environment {env}",
                                    f"with clearance > d_min = {scene.d_min:g}")
            speed = speed_grid(scene, env, cube)
            for source in nodes[rng.choice(free, cfg.sources_per_env)]:
                goals = rng.choice(free, cfg.pairs_per_source)
                t = cube.travel_time(speed, source).ravel()[goals]
                keep = t > 0
                out["starts"].append(np.repeat(source[None], keep.sum(), 0))
                out["goals"].append(nodes[goals[keep]])
                out["time"].append(t[keep])
                out["env"].append(np.full(keep.sum(), env, dtype=np.int64))
                bar.advance()
    arrays = {k: np.concatenate(v) for k, v in out.items()}
    for k in ("starts", "goals", "time"):
        arrays[k] = arrays[k].astype(np.float32)
    return arrays
