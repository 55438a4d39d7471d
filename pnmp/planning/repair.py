"""Repair of a learned planner's failed paths with OMPL's RRT-Connect.

For every query whose path fails: keep its longest free prefix (from the start) and its longest free
suffix (to the goal), both by the success check's own segment test
(:func:`pnmp.planning.metrics.segments_free`), and join the gap between them: by the straight segment
when it is free, else by RRT-Connect (the set-up the OMPL baselines plan with,
:class:`pnmp.ompl_planning.EnvPlanner`: the scene's validity checker, motions checked at the
success check's step) within ``time_limit_s``. A query the planner did not finish is repaired from its
two traces (the start's and the goal's), whose joining jump is the gap. The repaired paths are then
smoothed (:func:`pnmp.planning.smoothing.shortcut`, in place of OMPL's simplifier, whose time limit is
loose) and judged by the caller with the shared check.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from pydantic import Field

from pnmp.schema import Seed, Strict
from pnmp.planning.metrics import segments_free
from pnmp.planning.smoothing import SmoothingSpec, shortcut
from pnmp.scenes import Scene

_SEEDED: list[int] = []   # OMPL's RNG is seeded once per process (a later seed does not apply)


class RepairSpec(Strict):
    """Repair of a learned planner's failed paths (``pnmp.planning.repair``): the longest free prefix and
    suffix are kept and the gap between them is joined by OMPL's RRT-Connect, then smoothed. Reported as
    its own row (``repair_*`` metrics); the method's own row never includes it."""

    enabled: bool = False
    time_limit_s: float = Field(0.5, gt=0)     # RRT-Connect's budget per repaired query
    smoothing_time_budget_s: float = Field(0.2, gt=0)   # smoothing's per repaired path (it keeps the planner's
                                                        # long traces: more vertices than a finished path)
    seed: Seed = 0                             # of OMPL's random number generator


@dataclass
class Repaired:
    paths: list[np.ndarray | None]   # the repaired paths where repair was tried, else the path given
    tried: np.ndarray                # (Q,) bool: repair was tried (the query was in ``needed``)
    joined: np.ndarray               # (Q,) bool: the gap was joined (straight or by RRT-Connect)
    by_rrt: np.ndarray               # (Q,) bool: RRT-Connect was run for the gap
    seconds: np.ndarray              # (Q,) repair seconds per query, its share of the batched steps included


def free_ends(free: np.ndarray) -> tuple[int, int]:
    """From which of a path's n - 1 segments are free, (a, b): vertices 0..a are its longest free prefix
    and b..n-1 its longest free suffix. With no blocked segment (a path the check fails for another
    reason), (0, n - 1): the whole path is the gap."""
    blocked = np.flatnonzero(~free)
    if not len(blocked):
        return 0, len(free)
    return int(blocked[0]), int(blocked[-1]) + 1


def _seed_ompl(seed: int) -> None:
    from ompl import util as ou

    ou.setLogLevel(ou.LOG_ERROR)
    if not _SEEDED:
        ou.RNG.setSeed(seed)
        _SEEDED.append(seed)


def repair(scene: Scene, paths: list[np.ndarray | None], starts: np.ndarray, goals: np.ndarray, env: np.ndarray,
           needed: np.ndarray, spec: RepairSpec, smoothing: SmoothingSpec | None = None) -> Repaired:
    """Repair the ``needed`` queries' ``paths`` (None: from start to goal, all of it a gap); smoothed
    with ``smoothing`` when given and enabled, within ``spec.smoothing_time_budget_s`` per repaired path."""
    from pnmp.ompl_planning import EnvPlanner, OmplParams

    n = len(paths)
    env = np.asarray(env)
    out = list(paths)
    joined, by_rrt, seconds = np.zeros(n, bool), np.zeros(n, bool), np.zeros(n)
    idx = np.flatnonzero(needed)
    tried = np.zeros(n, bool)
    tried[idx] = True
    if not len(idx):
        return Repaired(out, tried, joined, by_rrt, seconds)
    t0 = time.perf_counter()
    full = {}
    for i in idx:
        p = paths[i] if paths[i] is not None and len(paths[i]) >= 2 else np.stack([starts[i], goals[i]])
        full[i] = np.concatenate([starts[i][None], np.asarray(p, np.float64)[1:-1], goals[i][None]])
    owner = np.repeat(idx, [len(full[i]) - 1 for i in idx])
    free = segments_free(scene, env[owner], np.concatenate([full[i][:-1] for i in idx]),
                         np.concatenate([full[i][1:] for i in idx]))
    ends = {i: free_ends(f) for i, f in zip(idx, np.split(free, np.cumsum([len(full[i]) - 1 for i in idx])[:-1]))}
    gap_a = np.stack([full[i][ends[i][0]] for i in idx])
    gap_b = np.stack([full[i][ends[i][1]] for i in idx])
    straight = segments_free(scene, env[idx], gap_a, gap_b)
    for i, ok in zip(idx, straight):
        if ok:
            a, b = ends[i]
            out[i], joined[i] = np.concatenate([full[i][: a + 1], full[i][b:]]), True
    seconds[idx] = (time.perf_counter() - t0) / len(idx)

    _seed_ompl(spec.seed)
    planners: dict[int, EnvPlanner] = {}
    params = OmplParams(planner="RRTConnect", simplify=False, time_limit=spec.time_limit_s)   # smoothed below
    for i, ga, gb in zip(idx[~straight], gap_a[~straight], gap_b[~straight]):
        t1 = time.perf_counter()
        e = int(env[i])
        if e not in planners:
            planners[e] = EnvPlanner(scene, e, params)
        gap, _, _ = planners[e].solve(ga, gb)
        by_rrt[i] = True
        if gap is not None:
            a, b = ends[i]
            out[i], joined[i] = np.concatenate([full[i][: a + 1], gap[1:-1], full[i][b:]]), True
        seconds[i] += time.perf_counter() - t1

    if smoothing is not None and smoothing.enabled and joined.any():
        done = np.flatnonzero(joined)
        # free by construction: tested prefix and suffix, a tested straight gap or RRT-Connect's checked motions
        budget = smoothing.model_copy(update={"time_budget_s": spec.smoothing_time_budget_s})
        smoothed = shortcut(scene, [out[i] for i in done], env[done], budget, valid=np.ones(len(done), bool))
        for i, p in zip(done, smoothed.paths):
            out[i] = p
        seconds[done] += smoothed.seconds / len(done)
    return Repaired(out, tried, joined, by_rrt, seconds)
