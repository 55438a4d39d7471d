"""Judge planned paths by the success check and summarise them under the metric names every method reports
(success rate with its interval, per environment, length, margin, times, the hard subset)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from pnmp.planning.metrics import PathCheck, check_path
from pnmp.planning.significance import wilson_interval
from pnmp.scenes import Scene

if TYPE_CHECKING:
    from pnmp.planning.planner import PlanResult


@dataclass
class Evaluation:
    metrics: dict[str, float]
    paths: list[np.ndarray | None]
    checks: list[PathCheck]
    planned: PlanResult | None = None        # the planner's own output (the traces of unfinished queries too)
    single_times: np.ndarray | None = None   # (Q,) seconds of each query planned alone, NaN where not timed
    first: int | None = None                 # the time metrics' sample: the first queries (None: every timed one)
    hard: np.ndarray | None = None           # (Q,) bool: the queries the straight segment does not solve
    smoothing_times: np.ndarray | None = None   # (Q,) seconds smoothing each path planned alone, NaN: not timed


def judge(scene: Scene, queries: dict[str, np.ndarray], paths: list[np.ndarray | None]) -> list[PathCheck]:
    return [check_path(scene, int(e), p, s, g) for p, s, g, e in
            zip(paths, queries["starts"], queries["goals"], queries["env"])]


def summarise(checks: list[PathCheck], env: np.ndarray, times: np.ndarray | None = None,
              hard: np.ndarray | None = None, first: int | None = None) -> dict[str, float]:
    """The metrics every method reports under the same names: success rate (overall and per environment)
    with its 95 % Wilson interval (``success_rate_ci_low``, ``_high``) and, with several environments, the
    standard deviation of the environments' rates (``success_rate_env_std``); length and margin of the
    successful paths; and per-query time (mean, std, median) when given: ``times`` (Q,) seconds, NaN
    where a query was not timed, the time metrics over the first ``first`` queries' (default all).
    With ``hard`` (Q,) bool (the queries the straight segment does not solve), the same metrics of those
    queries alone as ``hard_*`` (their times: every timed hard query's)."""
    ok = np.array([c.success for c in checks], bool)
    good = [c for c in checks if c.success]
    low, high = wilson_interval(int(ok.sum()), len(ok))
    out = {
        "success_rate": float(ok.mean()) if len(ok) else float("nan"),
        "success_rate_ci_low": low,
        "success_rate_ci_high": high,
        "n_queries": float(len(checks)),
        "length_mean": float(np.mean([c.length for c in good])) if good else float("nan"),
        "margin_mean": float(np.mean([c.margin for c in good])) if good else float("nan"),
    }
    sample = times[:first] if times is not None else None
    if sample is not None and np.isfinite(sample).any():
        sample = sample[np.isfinite(sample)]
        out.update(time_s_mean=float(np.mean(sample)), time_s_std=float(np.std(sample)),
                   time_s_median=float(np.median(sample)))
    envs = np.unique(env)
    for e in envs:
        out[f"success_rate_env{int(e)}"] = float(ok[env == e].mean())
    if len(envs) > 1:
        out["success_rate_env_std"] = float(np.std([ok[env == e].mean() for e in envs]))
    if hard is not None:
        rows = np.flatnonzero(hard)
        part = summarise([checks[i] for i in rows], env[rows], times[rows] if times is not None else None)
        out.update({f"hard_{k}": v for k, v in part.items() if not k.startswith("success_rate_env")})
    return out


def straight_solved(scene: Scene, queries: dict[str, np.ndarray]) -> np.ndarray:
    """(Q,) bool: which queries the straight segment from start to goal solves (the others are the hard
    subset, the ones that need planning)."""
    segments = [np.stack([s, g]) for s, g in zip(queries["starts"], queries["goals"])]
    return np.array([c.success for c in judge(scene, queries, segments)], bool)
