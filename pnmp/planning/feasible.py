"""Feasible query sets: of the candidate queries (both ends with clearance, in draw order), those that a
classical planner connects.

A candidate is connected when an OMPL planner (``pnmp.ompl_planning``) finds a path within its
time limit and that path passes the shared success check (:func:`check_path`); its witness length is that
path's length. Each environment's candidates are decided in draw order, in a pool of processes (one
candidate per task, at most ``workers`` at a time), until the environment has n connected ones: its result
is its first k candidates, k - 1 the index of its n-th connected one, i.e. the n kept queries and every
dropped candidate drawn before the last of them.

Deterministic: the candidates (drawn by seed), each candidate's planner seed (from the planner's seed, the
environment and the candidate's index, :func:`candidate_seed`), hence its path, length and verdict whenever
the planner finishes within its limit, and which candidates are kept given the verdicts (by draw order, not
by the order in which tasks finish). With ``params.clock`` "cpu" the limit counts the worker's CPU time, so
the machine's load hardly changes a verdict. Not deterministic: a verdict that the clock decides (a
candidate that the planner connects only near its time limit may go either way), and the work spent on
candidates still running when their environment is complete (at most ``workers`` - 1 time limits per
environment, never part of the result).
"""

from __future__ import annotations

from collections.abc import Iterator
from concurrent.futures import FIRST_COMPLETED, Future, wait
from dataclasses import dataclass

import numpy as np

from pnmp.bars import Bar
from pnmp.ompl_planning import OmplParams, solve_seeded, warm_up, worker_pool, worker_scene
from pnmp.errors import PnmpError
from pnmp.planning.metrics import check_path
from pnmp.scenes import Scene


@dataclass(frozen=True)
class Verdict:
    connected: bool
    length: float    # the witness path's length; NaN unless connected
    seconds: float   # the planner's time


@dataclass(frozen=True)
class EnvQueries:
    """One environment's decided candidates, in draw order: the first k."""

    connected: np.ndarray   # (k,) bool
    length: np.ndarray      # (k,) float64, NaN where not connected
    seconds: np.ndarray     # (k,) float64, the planner's time of each


def candidate_seed(seed: int, env: int, index: int) -> int:
    """OMPL's seed for candidate ``index`` of environment ``env``: in 1 .. 2^31 - 1, from a SeedSequence."""
    return int(np.random.SeedSequence([seed, env, index]).generate_state(1)[0] % (2**31 - 1)) + 1


def connect(env: int, start: np.ndarray, goal: np.ndarray, params: dict, seed: int,
            scene: Scene | None = None) -> Verdict:
    """Plan one candidate with a planner seeded by ``seed`` and judge the path by the success check (in a
    :func:`worker_pool` process, whose scene it uses, unless ``scene`` is given)."""
    scene = scene if scene is not None else worker_scene()
    path, seconds = solve_seeded(scene, env, start, goal, OmplParams(**params), seed)
    check = check_path(scene, env, path, start, goal)
    return Verdict(check.success, check.length if check.success else float("nan"), seconds)


class InProcess:
    """The executor of one worker: each task runs here, when it is submitted (no process to start)."""

    def __init__(self, scene: Scene):
        self.scene = scene
        warm_up(scene)

    def __enter__(self) -> InProcess:
        return self

    def __exit__(self, *exc) -> None:
        return None

    def submit(self, fn, *args) -> Future:
        done: Future = Future()
        done.set_result(fn(*args, scene=self.scene))
        return done


def feasible_queries(scene: Scene, starts: list[np.ndarray], goals: list[np.ndarray], n: int,
                     params: OmplParams, progress: bool = False) -> list[EnvQueries]:
    """Per environment e, its candidates ``starts[e]``, ``goals[e]`` (draw order) decided by ``params``'
    planner until n are connected (module docstring); a one-line error when an environment's candidates
    run out first."""
    n_envs = len(starts)
    verdicts: list[dict[int, Verdict]] = [{} for _ in range(n_envs)]

    def wanted(e: int, i: int) -> bool:
        """Whether candidate i can still be among environment e's first n connected ones."""
        return sum(v.connected for j, v in verdicts[e].items() if j < i) < n

    def tasks() -> Iterator[tuple[int, int]]:
        for e in range(n_envs):
            for i in range(len(starts[e])):
                if not wanted(e, i):
                    break
                yield e, i

    pending = tasks()
    pool = worker_pool(scene, params.workers, params.seed) if params.workers > 1 else InProcess(scene)
    with pool, Bar(f"feasible queries ({params.planner})", n * n_envs, disable=not progress) as bar:
        running: dict[Future, tuple[int, int]] = {}
        while True:
            while len(running) < params.workers and (task := next(pending, None)) is not None:
                e, i = task
                running[pool.submit(connect, e, starts[e][i], goals[e][i], params.model_dump(),
                                    candidate_seed(params.seed, e, i))] = task
            if not running:
                break
            done, _ = wait(running, return_when=FIRST_COMPLETED)
            for future in done:
                e, i = running.pop(future)
                verdicts[e][i] = future.result()
            kept = [min(n, sum(v.connected for v in by_index.values())) for by_index in verdicts]
            dropped = sum(not v.connected for by_index in verdicts for v in by_index.values())
            bar.update(completed=sum(kept), description=f"feasible queries ({params.planner}, {dropped} dropped)")
    return [_first_n(scene, e, verdicts[e], n, len(starts[e]), params) for e in range(n_envs)]


def _first_n(scene: Scene, env: int, verdicts: dict[int, Verdict], n: int, drawn: int,
             params: OmplParams) -> EnvQueries:
    """The candidates up to the n-th connected one; a one-line error when fewer than n are connected."""
    connected = sorted(i for i, v in verdicts.items() if v.connected)
    if len(connected) < n:
        raise PnmpError(f"{scene.source}: environment {env}: {params.planner} connected {len(connected)} of {drawn} "
                        f"candidate queries within {params.time_limit:g} s, fewer than the {n} wanted: raise "
                        f"evaluate.feasible.candidates_per_query or evaluate.feasible.time_limit")
    rows = [verdicts[i] for i in range(connected[n - 1] + 1)]
    return EnvQueries(np.array([v.connected for v in rows]), np.array([v.length for v in rows], np.float64),
                      np.array([v.seconds for v in rows], np.float64))
