"""The scene as an OMPL problem, for every part that plans with OMPL (the baselines, the query filter, the
neural planner's repair): one environment's planner on the scene's own validity checker, seeded solves, and
a pool of worker processes (OMPL holds the GIL while it solves) each with its own copy of the scene.

Motions are checked by :class:`BatchedMotionValidator` at the success check's step (``scene.path_resolution``
in ``scene.path_norm``) unless ``motion_step`` is set: the states along a motion are tested in batches,
coarse to fine, stopping at the first collision (for the arm, one batched FK per batch instead of one per
state). RRT* first solves with an infinite cost threshold (so it stops at the first solution), then
continues on the same tree with threshold 0 for the rest of the budget; PRM* grows one roadmap per
environment for ``roadmap_time`` seconds and answers every query on it (``clearQuery`` between queries).
"""

from __future__ import annotations

import multiprocessing as mp
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field

from pnmp.polyline import densify
from pnmp.scenes import Scene, load_scene_file
from pnmp.schema import Seed, Strict

_WORKER: dict = {}


def _init_worker(scene_source: str, cache_dir: str | None, seed: int, counter) -> None:
    from ompl import util as ou

    ou.setLogLevel(ou.LOG_ERROR)
    with counter.get_lock():
        index = counter.value
        counter.value += 1
    ou.RNG.setSeed(seed + index)
    _WORKER.clear()
    _WORKER["scene"] = load_scene_file(Path(scene_source), Path(cache_dir) if cache_dir else None)
    warm_up(_WORKER["scene"])


def warm_up(scene: Scene) -> None:
    """Test one configuration in every environment, so that no planner's time limit pays for what the
    first test of a process costs (numba's compilation of the distance, about 0.6 s)."""
    for env in range(len(scene.envs)):
        scene.is_free(env, np.zeros((1, scene.dim)))


def worker_pool(scene: Scene, workers: int, seed: int) -> ProcessPoolExecutor:
    """``workers`` spawned processes, each with its own copy of ``scene`` (:func:`worker_scene`) and OMPL's
    RNG seeded with ``seed`` + its index."""
    ctx = mp.get_context("spawn")
    return ProcessPoolExecutor(workers, mp_context=ctx, initializer=_init_worker,
                               initargs=(str(scene.source), scene.cache_dir and str(scene.cache_dir), seed,
                                         ctx.Value("i", 0)))


def worker_scene() -> Scene:
    """The scene of this :func:`worker_pool` process."""
    return _WORKER["scene"]


def coarse_to_fine(n: int) -> np.ndarray:
    """The indices 1..n ordered by the largest power of two dividing them, descending (the midpoint first,
    then the quarter points, ...), each once: how a motion's states are tested to find a collision early."""
    i = np.arange(1, n + 1)
    return i[np.argsort(-(i & -i), kind="stable")]


def _motion_validator(ob, si, scene: Scene, env: int, step: float, batch: int = 32):
    """An ``ob.MotionValidator`` whose motions are free when every state ``densify`` puts on them is."""

    class BatchedMotionValidator(ob.MotionValidator):
        def checkMotion(self, s1, s2, *last_valid) -> bool:
            if last_valid:
                raise NotImplementedError("checkMotion with lastValid is not used by RRT*, RRT-Connect or PRM*")
            ends = np.array([[s1[i] for i in range(scene.dim)], [s2[i] for i in range(scene.dim)]])
            states = densify(ends, step, scene.path_norm)
            order = coarse_to_fine(len(states) - 1)
            return all(scene.is_free(env, states[order[k : k + batch]]).all() for k in range(0, len(order), batch))

    return BatchedMotionValidator(si)


class EnvPlanner:
    """One OMPL SimpleSetup for one environment of the scene (also what ``pnmp.planning.repair`` joins gaps with)."""

    def __init__(self, scene: Scene, env: int, params: "OmplParams"):
        from ompl import base as ob, geometric as og

        self.ob, self.dim, self.params = ob, scene.dim, params
        self.space = ob.RealVectorStateSpace(scene.dim)
        bounds = ob.RealVectorBounds(scene.dim)
        bounds.setLow(-0.5)
        bounds.setHigh(0.5)
        self.space.setBounds(bounds)
        self.setup = og.SimpleSetup(self.space)
        dim = scene.dim
        self.setup.setStateValidityChecker(lambda s: scene.is_valid(env, np.array([s[i] for i in range(dim)])))
        si = self.setup.getSpaceInformation()
        self.validator = _motion_validator(ob, si, scene, env, params.motion_step or scene.path_resolution)
        si.setMotionValidator(self.validator)
        self.planner = getattr(og, params.planner)(si)
        if params.range is not None and hasattr(self.planner, "setRange"):
            self.planner.setRange(params.range)
        self.setup.setPlanner(self.planner)
        self.objective = ob.PathLengthOptimizationObjective(si)
        self.setup.setOptimizationObjective(self.objective)
        self.roadmap_time = 0.0

    def _state(self, q: np.ndarray):
        s = self.space.allocState()
        for i, v in enumerate(q):
            s[i] = float(v)
        return s

    def _path(self) -> np.ndarray:
        path = self.setup.getSolutionPath()
        return np.array([[path.getState(i)[j] for j in range(self.dim)] for i in range(path.getStateCount())])

    def _clock(self) -> float:
        """The clock that ``time_limit`` is measured on (``OmplParams.clock``)."""
        return time.process_time() if self.params.clock == "cpu" else time.perf_counter()

    def _budget(self, seconds: float):
        """``seconds`` as OMPL's termination condition: OMPL's own on the wall clock, or this process's CPU time."""
        if self.params.clock == "wall":
            return seconds
        end = time.process_time() + seconds
        return self.ob.PlannerTerminationCondition(lambda: time.process_time() >= end)

    def solve(self, start: np.ndarray, goal: np.ndarray) -> tuple[np.ndarray | None, float, float]:
        """(path or None, wall-clock seconds, seconds to the first solution)."""
        ob, p = self.ob, self.params
        if p.planner == "PRMstar":
            if self.roadmap_time == 0.0:
                t0 = time.perf_counter()
                self.setup.setup()
                self.planner.growRoadmap(p.roadmap_time)
                self.roadmap_time = time.perf_counter() - t0
            self.planner.clearQuery()
        else:
            self.setup.clear()
        self.setup.setStartAndGoalStates(self._state(start), self._state(goal))
        t0, c0 = time.perf_counter(), self._clock()
        self.objective.setCostThreshold(ob.Cost(float("inf")))
        self.setup.solve(self._budget(p.time_limit))
        first = time.perf_counter() - t0
        if not self.setup.haveExactSolutionPath():
            return None, first, float("nan")
        if p.planner == "RRTstar" and not p.stop_at_first_solution and self._clock() - c0 < p.time_limit:
            self.objective.setCostThreshold(ob.Cost(0.0))
            self.setup.solve(self._budget(p.time_limit - (self._clock() - c0)))
        if p.simplify:
            self.setup.simplifySolution(self._budget(max(1e-3, p.time_limit - (self._clock() - c0))))
        path = self._path()
        path[0], path[-1] = start, goal
        return path, time.perf_counter() - t0, first


def solve_seeded(scene: Scene, env: int, start: np.ndarray, goal: np.ndarray, params: "OmplParams",
                 seed: int) -> tuple[np.ndarray | None, float]:
    """(path or None, seconds) of one query by a new planner whose random numbers all come from ``seed``
    (1 to 2^31 - 1): OMPL's seed generator is reset before the planner and its samplers are made, so the
    same query and seed give the same path wherever it runs, as long as the time limit does not cut it."""
    from ompl import util as ou

    ou.setLogLevel(ou.LOG_NONE)   # resetting the seed after the first draw logs an error: here it is meant
    ou.RNG.setSeed(seed)
    ou.setLogLevel(ou.LOG_ERROR)
    path, seconds, _ = EnvPlanner(scene, env, params).solve(start, goal)
    return path, seconds


class OmplParams(Strict):
    planner: Literal["RRTstar", "RRTConnect", "PRMstar"]
    time_limit: float = Field(1.0, gt=0)
    clock: Literal["wall", "cpu"] = "wall"   # what time_limit counts: wall-clock seconds, or the planning
                                             # process's CPU seconds (the same budget on a loaded machine)
    simplify: bool = False
    stop_at_first_solution: bool = False
    roadmap_time: float = Field(1.0, ge=0)
    motion_step: float | None = Field(None, gt=0)   # between checked states; None: the success check's step
    range: float | None = Field(None, gt=0)
    workers: int = Field(2, ge=1)
    chunk: int = Field(25, ge=1)
    seed: Seed = 0
