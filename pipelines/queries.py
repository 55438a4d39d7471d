"""Stage ``queries``: the held-out query set that every method is evaluated on, ``data/<scene>/queries.npz``.

Each environment's candidates are drawn by ``pnmp.data.sampling.candidate_queries`` (both ends with
clearance, in draw order; its first ``queries_per_env`` are the unfiltered set that earlier versions
evaluated on). With ``evaluate.feasible`` enabled, an environment keeps its first ``queries_per_env``
candidates that the witness planner connects (``pnmp.planning.feasible``); disabled, its first
``queries_per_env``. The file holds every decided candidate in draw order with ``kept``, ``unfiltered``
(one of the first ``queries_per_env``) and ``witness_length`` (NaN where there is no witness), and its
meta records the settings that made it, so a stage run with other settings gets a one-line error.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from pnmp.atomic import write_json
from pnmp.baselines import make_baseline
from pnmp.ompl_planning import OmplParams
from pnmp.data.sampling import candidate_queries
from pnmp.errors import PnmpError
from pnmp.planning.judging import straight_solved
from pnmp.planning.feasible import EnvQueries, feasible_queries
from pnmp.planning.significance import wilson_interval
from pnmp_app.baseline_conf import load_baseline_config
from pnmp_app.conf import names
from pnmp_app.context import StageContext
from pnmp_app.data_files import command, read_data, write_data
from pnmp_app.tracking import log_metrics, stage_run

MAX_HARD_DRAWS = 1024   # evaluate.hard_only: candidates drawn per wanted one at most


@dataclass(frozen=True)
class QuerySet:
    """What a stage plans: ``queries`` (kept, for ``success_rate``) and ``dropped``, the unfiltered
    candidates that were not kept (planned too, for ``success_rate_unfiltered``); ``unfiltered`` marks
    the kept queries that are unfiltered ones. Empty ``counts`` and no ``dropped`` for a user's file, whose
    ``invalid`` queries (MoveIt requests with an end in collision or outside the limits) are not planned."""

    queries: dict[str, np.ndarray]
    dropped: dict[str, np.ndarray] | None = None
    unfiltered: np.ndarray | None = None
    counts: dict[str, float] = field(default_factory=dict)
    invalid: tuple[str, ...] = ()


def witness_params(ctx: StageContext) -> OmplParams:
    """The witness planner's params: its baseline config (with the preset's changes), then
    ``evaluate.feasible``'s time limit, in CPU seconds of the planning process, and workers."""
    cfg = ctx.run.evaluate.feasible
    if cfg.planner not in names("baselines"):
        raise PnmpError(f"evaluate.feasible.planner: unknown baseline {cfg.planner!r} "
                        f"(known: {', '.join(names('baselines'))})")
    base, source = load_baseline_config(cfg.planner, ctx.run)
    if base.type != "ompl":
        raise PnmpError(f"evaluate.feasible.planner: {cfg.planner!r} is a baseline of type {base.type!r}; the witness "
                        f"is an OMPL planner (type 'ompl', e.g. rrt_connect)")
    witness = {**base.params, "time_limit": cfg.time_limit, "clock": "cpu", "workers": cfg.workers}
    _, params = make_baseline(base.type, witness, source)
    return params


def clearance(ctx: StageContext) -> float:
    """Both ends' least clearance: ``evaluate.clearance``, default the scene's d_max."""
    cfg = ctx.run.evaluate
    return cfg.clearance if cfg.clearance is not None else ctx.scene.d_max


def settings(ctx: StageContext) -> dict[str, Any]:
    """What the query set depends on besides the scene and preset, as its file's meta records it."""
    cfg = ctx.run.evaluate
    out: dict[str, Any] = {"queries_per_env": cfg.queries_per_env, "seed": cfg.seed, "clearance": clearance(ctx),
                           "feasible": cfg.feasible.enabled}
    if cfg.hard_only:   # recorded only when set: a set made without it stays valid
        out["hard_only"] = True
    if cfg.feasible.enabled:
        out.update(witness=cfg.feasible.planner, candidates_per_query=cfg.feasible.candidates_per_query,
                   witness_params=witness_params(ctx).model_dump(exclude={"workers", "chunk"}))
    return out


def candidates(ctx: StageContext, env: int, n: int, wanted: int) -> tuple[np.ndarray, np.ndarray, int]:
    """``wanted`` candidates of environment ``env`` in draw order (``candidate_queries``), and how many were
    drawn: with ``evaluate.hard_only``, only those whose straight segment fails the success check, from
    draws of 2, 4, 8 ... times ``wanted`` candidates until enough are hard (at most MAX_HARD_DRAWS times)."""
    cfg = ctx.run.evaluate
    if not cfg.hard_only:
        return *candidate_queries(ctx.scene, env, n, wanted, cfg.seed, clearance(ctx)), wanted
    drawn = wanted
    while True:
        drawn *= 2
        starts, goals = candidate_queries(ctx.scene, env, drawn, drawn, cfg.seed, clearance(ctx))
        hard = ~straight_solved(ctx.scene, {"starts": starts, "goals": goals, "env": np.full(drawn, env)})
        if hard.sum() >= wanted:
            return starts[hard][:wanted], goals[hard][:wanted], drawn
        if drawn >= MAX_HARD_DRAWS * wanted:
            raise PnmpError(f"evaluate.hard_only: environment {env} has {int(hard.sum())} queries that need planning "
                            f"among {drawn} candidates, fewer than {wanted} (ask for fewer: evaluate.queries_per_env)")


def _decide(ctx: StageContext, starts: list[np.ndarray], goals: list[np.ndarray]) -> list[EnvQueries]:
    """Each environment's decided candidates: by the witness, or (filtering disabled) its first n, kept
    without one."""
    n = ctx.run.evaluate.queries_per_env
    if ctx.run.evaluate.feasible.enabled:
        return feasible_queries(ctx.scene, starts, goals, n, witness_params(ctx), progress=True)
    return [EnvQueries(np.ones(n, bool), np.full(n, np.nan), np.zeros(n)) for _ in starts]


def run(ctx: StageContext) -> dict[str, float]:
    cfg = ctx.run.evaluate
    n, envs = cfg.queries_per_env, range(len(ctx.scene.envs))
    record = settings(ctx)   # a bad witness config fails before anything is drawn
    t0 = time.perf_counter()   # decided before the MLflow run starts: too few feasible queries leave no run behind
    drawn = n * cfg.feasible.candidates_per_query if cfg.feasible.enabled else n
    drawn_sets = [candidates(ctx, e, n, drawn) for e in envs]
    decided = _decide(ctx, [s for s, _, _ in drawn_sets], [g for _, g, _ in drawn_sets])
    seconds = time.perf_counter() - t0
    k = [len(d.connected) for d in decided]
    arrays = {"starts": np.concatenate([s[:m] for (s, _, _), m in zip(drawn_sets, k)]),
              "goals": np.concatenate([g[:m] for (_, g, _), m in zip(drawn_sets, k)]),
              "env": np.repeat(np.arange(len(k), dtype=np.int64), k),
              "kept": np.concatenate([d.connected for d in decided]),
              "unfiltered": np.concatenate([np.arange(m) < n for m in k]),
              "witness_length": np.concatenate([d.length for d in decided])}
    metrics = {**counts(arrays), "queries_time_s": seconds, "candidates_drawn": float(sum(d for _, _, d in drawn_sets)),
               **{f"queries_dropped_env{e}": float(m - n) for e, m in enumerate(k)}}
    if cfg.feasible.enabled:
        metrics.update(witness_length_mean=float(np.nanmean(arrays["witness_length"])),
                       witness_time_s_mean=float(np.mean(np.concatenate([d.seconds for d in decided]))))
    with stage_run(ctx, "queries", method="data") as (client, run_id):
        write_data(ctx, "queries", arrays, record)
        log_metrics(client, run_id, metrics)
        write_json(ctx.stats_file("queries"),
                   {"scene": ctx.scene.name, "kind": "data", "settings": record, **metrics})
    print(f"wrote {ctx.queries_file}: {int(metrics['n_queries'])} queries, {int(metrics['queries_dropped'])} of "
          f"{int(metrics['queries_candidates'])} candidates dropped, in {seconds:.1f} s")
    return metrics


def counts(arrays: dict[str, np.ndarray]) -> dict[str, float]:
    """Kept queries, candidates decided, candidates dropped, and dropped among the unfiltered ones."""
    kept, unfiltered = arrays["kept"], arrays["unfiltered"]
    return {"n_queries": float(kept.sum()), "queries_candidates": float(len(kept)),
            "queries_dropped": float((~kept).sum()), "queries_dropped_unfiltered": float((unfiltered & ~kept).sum())}


def load(ctx: StageContext) -> QuerySet:
    """The cached query set of this scene, preset and settings; a one-line error naming the command that
    writes it when it is missing, stale or altered."""
    arrays = read_data(ctx, "queries", settings(ctx))
    n, kept, unfiltered = ctx.run.evaluate.queries_per_env, arrays["kept"], arrays["unfiltered"]
    for e in range(len(ctx.scene.envs)):
        mine = arrays["env"] == e
        if kept[mine].sum() != n or unfiltered[mine].sum() != n:
            raise PnmpError(f"{ctx.queries_file}: environment {e}: {int(kept[mine].sum())} kept and "
                            f"{int(unfiltered[mine].sum())} unfiltered queries, not {n} (write it again: "
                            f"`{command(ctx, 'queries')}`)")
    def rows(mask: np.ndarray) -> dict[str, np.ndarray]:
        return {key: arrays[key][mask] for key in ("starts", "goals", "env")}

    return QuerySet(rows(kept), rows(unfiltered & ~kept), unfiltered[kept], counts(arrays))


def unfiltered_metrics(qs: QuerySet, kept_success: np.ndarray, dropped_success: np.ndarray) -> dict[str, float]:
    """``success_rate_unfiltered``, the success rate on the unfiltered candidates (the kept ones among them
    and the dropped ones), and the set's counts; nothing for a user's query file."""
    if qs.dropped is None:
        return {}
    solved = int(kept_success[qs.unfiltered].sum() + dropped_success.sum())
    total = int(qs.unfiltered.sum() + len(dropped_success))
    low, high = wilson_interval(solved, total)
    return {"success_rate_unfiltered": solved / total, "success_rate_unfiltered_ci_low": low,
            "success_rate_unfiltered_ci_high": high, "n_queries_unfiltered": float(total),
            **{k: v for k, v in qs.counts.items() if k != "n_queries"}}


def unfiltered_note(metrics: dict[str, float]) -> str:
    """``"; 0.712 on all 200 unfiltered"`` for a stage's summary line, or nothing for a user's file."""
    if "success_rate_unfiltered" not in metrics:
        return ""
    return f"; {metrics['success_rate_unfiltered']:.3f} on all {int(metrics['n_queries_unfiltered'])} unfiltered"
