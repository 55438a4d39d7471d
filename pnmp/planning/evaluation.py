"""Run the neural planner (and the straight line) on a query set and judge every path the same way."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from rich.progress import track

from pnmp.config import PlannerSpec
from pnmp.model import TimeField
from pnmp.planning.metrics import PathCheck, check_path, segments_free
from pnmp.planning.planner import PlanResult, plan
from pnmp.scenes import Scene
from pnmp.scenes.speed import SpeedOracle


@dataclass
class Evaluation:
    metrics: dict[str, float]
    paths: list[np.ndarray | None]
    checks: list[PathCheck]


def judge(scene: Scene, queries: dict[str, np.ndarray], paths: list[np.ndarray | None]) -> list[PathCheck]:
    return [check_path(scene, int(e), p, s, g) for p, s, g, e in
            zip(paths, queries["starts"], queries["goals"], queries["env"])]


def summarise(checks: list[PathCheck], env: np.ndarray, times: np.ndarray | None = None) -> dict[str, float]:
    """The metrics every method reports under the same names: success rate (overall and per environment),
    length and margin of the successful paths, and per-query time (mean, std, median) when given."""
    ok = np.array([c.success for c in checks])
    good = [c for c in checks if c.success]
    out = {
        "success_rate": float(ok.mean()),
        "n_queries": float(len(checks)),
        "length_mean": float(np.mean([c.length for c in good])) if good else float("nan"),
        "margin_mean": float(np.mean([c.margin for c in good])) if good else float("nan"),
    }
    if times is not None:
        out.update(time_s_mean=float(np.mean(times)), time_s_std=float(np.std(times)),
                   time_s_median=float(np.median(times)))
    for e in np.unique(env):
        out[f"success_rate_env{int(e)}"] = float(ok[env == e].mean())
    return out


def plan_queries(scene: Scene, field: TimeField, starts: np.ndarray, goals: np.ndarray, env: np.ndarray,
                 spec: PlannerSpec) -> PlanResult:
    """The gradient planner on ``scene``; its segments (the straight one first, joins, line of sight) are
    tested by the success check's own rule (``segments_free``), a lookahead one costs its steps by the
    scene's speed."""
    test = (lambda a, b, e: segments_free(scene, e, a, b)) if spec.tests_segments else None
    speed = SpeedOracle(scene) if spec.lookahead_directions else None
    return plan(field, starts, goals, env, spec, test, speed)


def evaluate_neural(scene: Scene, field: TimeField, queries: dict[str, np.ndarray], planner: PlannerSpec,
                    single_query_samples: int, progress: bool = False) -> Evaluation:
    """Batched planning of every query (time per query = wall time / Q), then ``single_query_samples``
    queries planned one at a time for the latency a single user sees."""
    starts, goals, env = queries["starts"], queries["goals"], queries["env"]
    t0 = time.perf_counter()
    result = plan_queries(scene, field, starts, goals, env, planner)
    batched = (time.perf_counter() - t0) / len(starts)
    single = []
    singles = range(min(single_query_samples, len(starts)))
    for i in track(singles, description="single-query timing", disable=not progress):
        t0 = time.perf_counter()
        plan_queries(scene, field, starts[i : i + 1], goals[i : i + 1], env[i : i + 1], planner)
        single.append(time.perf_counter() - t0)
    paths = [p if r else None for p, r in zip(result.paths, result.reached)]
    checks = judge(scene, queries, paths)
    if progress:
        print(f"planned {len(starts)} queries in one batch: {batched * 1e3:.2f} ms per query")
    metrics = summarise(checks, env, np.array(single) if single else np.array([batched]))
    metrics.update({
        "time_s_batched_per_query": batched,
        "reached_rate": float(result.reached.mean()),
        "iterations_mean": float(result.iterations.mean()),
        "restarts_mean": float(result.restarts.mean()),
    })
    straight = summarise(judge(scene, queries, [np.stack([s, g]) for s, g in zip(starts, goals)]), env)
    metrics["straight_line_success_rate"] = straight["success_rate"]
    return Evaluation(metrics, paths, checks)
