"""Run the neural planner on a query set; its paths judged as every method's (:mod:`pnmp.planning.judging`)."""

from __future__ import annotations

import time

import numpy as np

from pnmp.bars import Bar, track
from pnmp.model.network import TimeField
from pnmp.planning.judging import Evaluation, judge, straight_solved, summarise
from pnmp.planning.metrics import PathCheck, remembering, segments_free
from pnmp.planning.planner import PlanResult, plan
from pnmp.planning.planner_config import PlannerSpec
from pnmp.planning.repair import repair
from pnmp.planning.smoothing import shortcut
from pnmp.scenes import Scene
from pnmp.scenes.speed import speeds


def plan_queries(scene: Scene, field: TimeField, starts: np.ndarray, goals: np.ndarray, env: np.ndarray,
                 spec: PlannerSpec, progress: Bar | None = None) -> PlanResult:
    """The gradient planner on ``scene``; its segments (the straight one first, joins, line of sight) are
    tested by the success check's own rule (``segments_free``); a step rule that needs the speed (the
    lookahead) reads the scene's."""
    test = (lambda a, b, e: segments_free(scene, e, a, b)) if spec.tests_segments else None
    speed = (lambda points, e: speeds(scene, points, e)) if spec.step.needs_speed else None  # noqa: E731
    return plan(field, starts, goals, env, spec, test, speed, progress=progress)


def plan_and_smooth(scene: Scene, field: TimeField, starts: np.ndarray, goals: np.ndarray, env: np.ndarray,
                    spec: PlannerSpec) -> tuple[PlanResult, list, list, float, float]:
    """The queries planned, then the paths that reached smoothed (``spec.smoothing``), as ``pnmp plan``
    answers a query: the segments the planner tested are remembered (``remembering``), so smoothing's first
    test does not repeat them. (the plan, its paths with None where it did not reach, the smoothed ones,
    seconds of planning, seconds of smoothing)."""
    with remembering(scene):
        t0 = time.perf_counter()
        result = plan_queries(scene, field, starts, goals, env, spec)
        t1 = time.perf_counter()
        raw = [p if ok else None for p, ok in zip(result.paths, result.reached)]
        smoothed = shortcut(scene, raw, env, spec.smoothing).paths if spec.smoothing.enabled else raw
        return result, raw, smoothed, t1 - t0, time.perf_counter() - t1


def single_query_times(scene: Scene, field: TimeField, queries: dict[str, np.ndarray], planner: PlannerSpec,
                       rows: np.ndarray, progress: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """(Q,) seconds of planning each query of ``rows`` alone and (Q,) seconds of then smoothing its path
    (``planner.smoothing``; next to none when off), NaN elsewhere: the latency a single user of ``pnmp plan`` sees,
    each query planned and smoothed as :func:`plan_and_smooth` answers it."""
    starts, goals, env = queries["starts"], queries["goals"], queries["env"]
    planning, smoothing = np.full(len(env), np.nan), np.full(len(env), np.nan)
    for i in track(rows, description="single-query timing", disable=not progress):
        *_, planning[i], smoothing[i] = plan_and_smooth(scene, field, starts[i : i + 1], goals[i : i + 1],
                                                        env[i : i + 1], planner)
    return planning, smoothing


def evaluate_neural(scene: Scene, field: TimeField, queries: dict[str, np.ndarray], planner: PlannerSpec,
                    single_query_samples: int, progress: bool = False) -> Evaluation:
    """Batched planning of every query (time per query = wall time / Q), then the first
    ``single_query_samples`` queries, and as many of the hard ones (those the straight segment does not
    solve), planned (and smoothed) one at a time: the time metrics are the first queries', ``hard_time_*``
    the hard ones'."""
    starts, goals, env = queries["starts"], queries["goals"], queries["env"]
    with Bar("planning", len(starts), disable=not progress) as bar:
        t0 = time.perf_counter()
        result = plan_queries(scene, field, starts, goals, env, planner, bar)
        batched = (time.perf_counter() - t0) / len(starts)
    hard = ~straight_solved(scene, queries)
    first = min(single_query_samples, len(starts))
    timed = np.union1d(np.arange(first), np.flatnonzero(hard)[:single_query_samples])
    single, smoothing = (single_query_times(scene, field, queries, planner, timed, progress) if len(timed)
                         else (None, None))
    if single is None:   # no query planned alone: the batched time per query stands for each
        first = None
    paths = [p if r else None for p, r in zip(result.paths, result.reached)]
    checks = judge(scene, queries, paths)
    if progress:
        print(f"planned {len(starts)} queries in one batch: {batched * 1e3:.2f} ms per query")
    metrics = summarise(checks, env, single if single is not None else np.full(len(env), batched), hard, first)
    metrics.update({
        "time_s_batched_per_query": batched,
        "reached_rate": float(result.reached.mean()),
        "iterations_mean": float(result.iterations.mean()),
        "restarts_mean": float(result.restarts.mean()),
        "straight_line_success_rate": float(np.mean(~hard)),
    })
    return postprocess(scene, queries, Evaluation(metrics, paths, checks, result, single, first, hard, smoothing),
                       planner)


def postprocess(scene: Scene, queries: dict[str, np.ndarray], ev: Evaluation, spec: PlannerSpec) -> Evaluation:
    """``ev`` with its successful paths smoothed (``spec.smoothing``) and, with ``spec.repair``, its failed
    ones repaired as the separate ``repair_*`` metrics.

    Smoothed, the metrics are the smoothed paths': ``length_mean`` and ``margin_mean`` (the planner's own
    paths' as ``length_mean_raw``, ``margin_mean_raw``); ``time_s_*`` is each single-query plan's time
    plus the smoothing of its path right after it (``ev.smoothing_times``, as ``pnmp plan`` answers a
    query: the test of which segments are free included, those its planner tested remembered; without it:
    ``time_s_mean_raw``), ``smoothing_time_s_mean`` the latter's mean; ``time_s_batched_per_query``
    includes the batch's smoothing (which reuses the success check's verdicts). The success rate is
    unchanged: smoothing changes successful paths only, by free segments (a path the check would fail
    after all keeps its unsmoothed form, counted in ``smoothing_reverted``).
    Repaired: ``repair_`` + every metric of :func:`summarise` for the paths with the failed ones repaired,
    times including the repair of the same query; ``repair_needed_rate`` (share of queries that failed),
    ``repair_fixed_rate`` (share of those the repair made successful), ``repair_rrt_rate`` (share of
    queries whose gap needed RRT-Connect), ``repair_time_s_per_query`` (repair seconds over all queries)
    and ``repair_time_share`` (its share of the repaired row's batched time)."""
    env, q = queries["env"], len(queries["env"])
    metrics, paths, checks = dict(ev.metrics), list(ev.paths), list(ev.checks)
    times = ev.single_times   # None: no query planned alone, the batched time per query stands for each

    def summary(judged: list[PathCheck], seconds: np.ndarray | None, batched: float) -> dict[str, float]:
        return summarise(judged, env, seconds if seconds is not None else np.full(q, batched), ev.hard, ev.first)

    if spec.smoothing.enabled:
        ok = [c.success for c in checks]
        smoothed = shortcut(scene, paths, env, spec.smoothing, valid=np.array(ok, bool))   # the check's test just made
        new = judge(scene, queries, smoothed.paths)
        reverted = {i for i, (s, c) in enumerate(zip(ok, new)) if s and not c.success}
        for i in range(q):
            if ok[i] and i not in reverted:
                paths[i], checks[i] = smoothed.paths[i], new[i]
        alone = ev.smoothing_times
        if times is not None and alone is None:
            raise ValueError("postprocess: queries timed alone without their smoothing's times")
        times = times + alone if times is not None else None
        batched = metrics["time_s_batched_per_query"] + smoothed.seconds / q
        raw = summarise(ev.checks, env)
        metrics.update(length_mean_raw=raw["length_mean"], margin_mean_raw=raw["margin_mean"],
                       time_s_mean_raw=metrics["time_s_mean"], time_s_median_raw=metrics["time_s_median"],
                       **({"hard_time_s_median_raw": metrics["hard_time_s_median"]}
                          if "hard_time_s_median" in metrics else {}),
                       time_s_batched_per_query=batched,
                       smoothing_time_s_mean=(float(np.nanmean(alone[: ev.first])) if times is not None
                                              else smoothed.seconds / q),
                       smoothing_time_s_batched_per_query=smoothed.seconds / q,
                       smoothing_reverted=float(len(reverted)))
        metrics.update(summary(checks, times, batched))
    if spec.repair.enabled:
        planned = ev.planned.paths if ev.planned is not None else paths
        needed = np.array([not c.success for c in checks])
        fixed = repair(scene, planned, queries["starts"], queries["goals"], env, needed, spec.repair,
                       spec.smoothing)
        judged = judge(scene, queries, [p if t else None for p, t in zip(fixed.paths, fixed.tried)])
        repaired = [j if t else c for j, t, c in zip(judged, fixed.tried, checks)]
        batched = metrics["time_s_batched_per_query"] + fixed.seconds.mean()
        rows = summary(repaired, times + fixed.seconds if times is not None else None, batched)
        good = np.array([c.success for c in repaired])
        metrics.update({f"repair_{k}": v for k, v in rows.items()})
        metrics.update(repair_needed_rate=float(needed.mean()),
                       repair_fixed_rate=float(good[needed].mean()) if needed.any() else float("nan"),
                       repair_rrt_rate=float(fixed.by_rrt.mean()),
                       repair_time_s_per_query=float(fixed.seconds.mean()),
                       repair_time_s_batched_per_query=batched,
                       repair_time_share=float(fixed.seconds.mean() / batched))
    return Evaluation(metrics, paths, checks, ev.planned, ev.single_times, ev.first, ev.hard, ev.smoothing_times)
