"""OMPL sampling-based planners as baselines (RRT*, RRT-Connect with path simplification, PRM*), planned by
``pnmp.ompl_planning``'s environment planners in its pool of worker processes.

Queries are split into one task per (environment, chunk); every worker process seeds OMPL's RNG once with
``seed + worker index``. RRT* reports the time to its first solution and the path length at its budget;
PRM* answers all of an environment's queries on one roadmap. OMPL's Python wheel does not bind LazyPRM*.
"""

from __future__ import annotations

from concurrent.futures import as_completed

import numpy as np

from pnmp.bars import Bar
from pnmp.baselines import BaselineResult, register
from pnmp.ompl_planning import EnvPlanner, OmplParams, worker_pool, worker_scene
from pnmp.scenes import Scene

_PLANNERS: dict[int, EnvPlanner] = {}   # this worker process's planner of each environment


def _run_task(env: int, index: np.ndarray, starts: np.ndarray, goals: np.ndarray, params: dict):
    if env not in _PLANNERS:
        _PLANNERS[env] = EnvPlanner(worker_scene(), env, OmplParams(**params))
    planner = _PLANNERS[env]
    out = [(int(i), *planner.solve(s, g)) for i, s, g in zip(index, starts, goals)]
    return out, planner.roadmap_time


@register("ompl")
class Ompl:
    Params = OmplParams

    def supports(self, scene: Scene) -> str | None:
        return None

    def solve(self, scene: Scene, queries: dict[str, np.ndarray], params: OmplParams, progress: bool) -> BaselineResult:
        n = len(queries["env"])
        tasks = []
        for e in np.unique(queries["env"]):
            idx = np.flatnonzero(queries["env"] == e)
            step = len(idx) if params.planner == "PRMstar" else params.chunk
            tasks += [(int(e), idx[i : i + step]) for i in range(0, len(idx), step)]
        paths: list[np.ndarray | None] = [None] * n
        times, firsts = np.full(n, np.nan), np.full(n, np.nan)
        roadmaps: list[float] = []
        with (worker_pool(scene, params.workers, params.seed) as pool,
              Bar(f"OMPL {params.planner}", n, disable=not progress) as bar):
            futures = [pool.submit(_run_task, e, idx, queries["starts"][idx], queries["goals"][idx],
                                   params.model_dump()) for e, idx in tasks]
            for fut in as_completed(futures):
                results, roadmap = fut.result()
                roadmaps.append(roadmap)
                for i, path, seconds, first in results:
                    paths[i], times[i], firsts[i] = path, seconds, first
                bar.advance(len(results))
        extra = {"first_solution_time_s": float(np.nanmean(firsts)) if np.isfinite(firsts).any() else float("nan")}
        if params.planner == "PRMstar":
            extra["roadmap_time_s"] = float(np.mean(roadmaps))
        return BaselineResult(paths, times, extra)
