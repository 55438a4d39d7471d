"""The bidirectional planner of NTFields / P-NTFields, batched over queries, as a loop over small rules.

Each iteration the step rule (``pnmp.planner_steps``: ``gradient``, q <- q - beta S(q)^2
grad_q T(q_s, q_g) with S = 1/|grad T|; ``free_segment``, long steps where their segment is free; a
method's own, such as ``bellman``'s ``lookahead``) moves both ends of every active query; the join rule
(``pnmp.planning.joins``) stops a query whose ends are within d_g (or joined through a free segment, or by
line of sight); with ``restart``, stalled queries jump (``pnmp.planning.stall_restart``). A query's path is
the start's trace followed by the goal's trace reversed. The loop runs on numpy arrays; grad T comes from
``TimeGradients`` (by ``backend``: the compiled CPU pass, the torch module, or ``auto``: the compiled pass
for a few queries on the CPU, the module for many or on a GPU).
Where the rules are ``plain`` (gradient steps joined by d_g and line of sight only) the descent up to the
next line-of-sight iteration runs in one compiled call of many steps.
"""

from __future__ import annotations

from contextlib import nullcontext
from dataclasses import dataclass

import numpy as np
import torch

from pnmp.bars import Bar
from pnmp.model.compiled.blas_threads import one_blas_thread
from pnmp.model.network import TimeField
from pnmp.planning.joins import Joins
from pnmp.planning.planner_config import PlannerSpec
from pnmp.planning.stall_restart import StallRestarts
from pnmp.planner_steps import Planning, SegmentTest, SpeedArrays, StepRule, make_step
from pnmp.planning.time_gradients import TimeGradients


@dataclass
class PlanResult:
    paths: list[np.ndarray]   # one (n_i, d) array per query, from its start to its goal
    reached: np.ndarray       # (Q,) bool: the two ends met within max_iters
    iterations: np.ndarray    # (Q,) int: iterations used (0: answered by the straight segment or at once)
    restarts: np.ndarray      # (Q,) int: stall restarts


class _Traces:
    """Both ends of each query after every iteration it planned in (and, in an iteration that restarts it,
    also where its jump starts), recorded for the queries still active only: memory in proportion to the
    paths' own length, whatever the number of queries and iterations."""

    def __init__(self, qs: np.ndarray, qg: np.ndarray):
        self.rows, self.ends_s, self.ends_g = [np.arange(len(qs))], [qs.copy()], [qg.copy()]

    def add(self, rows: np.ndarray, ends_s: np.ndarray, ends_g: np.ndarray) -> None:
        self.rows.append(rows)
        self.ends_s.append(ends_s)
        self.ends_g.append(ends_g)

    def paths(self) -> tuple[list[np.ndarray], np.ndarray]:
        """Each query's path (the start's trace, then the goal's reversed) and its entries after the first, laid out
        in one array by index arithmetic (no per-query concatenation) and split into views; for one query,
        its entries in the order recorded."""
        if len(self.rows[0]) == 1:
            entries = sum(len(r) for r in self.rows)
            return [np.concatenate([*self.ends_s, *self.ends_g[::-1]])], np.array([entries - 1])
        rows = np.concatenate(self.rows)
        order = np.argsort(rows, kind="stable")   # by query, each in iteration order
        counts = np.bincount(rows, minlength=len(self.rows[0]))
        first = np.cumsum(counts) - counts        # each query's first entry in the sorted order
        owner = rows[order]
        pos = np.arange(len(rows))
        ends_s, ends_g = np.concatenate(self.ends_s)[order], np.concatenate(self.ends_g)[order]
        out = np.empty((2 * len(rows), ends_s.shape[1]), ends_s.dtype)
        out[pos + first[owner]] = ends_s                                        # query i's path starts at 2 first_i
        out[2 * first[owner] + 2 * counts[owner] - 1 - (pos - first[owner])] = ends_g   # its goal trace, reversed
        return np.split(out, np.cumsum(2 * counts)[:-1]), counts - 1


def plan(field: TimeField, starts: np.ndarray, goals: np.ndarray, env: np.ndarray, spec: PlannerSpec,
         segment_free: SegmentTest | None = None, speed: SpeedArrays | None = None,
         seed: int = 0, progress: Bar | None = None) -> PlanResult:
    """The paths of a batch of queries by the module's planner. Where it steps from Python (it decides
    between steps, or the field has no single compiled pass for the batch), the pauses between the compiled
    passes' BLAS products let OpenBLAS's threads fall asleep, to be woken again at a cost: it plans with one
    BLAS thread (``one_blas_thread``). A descent in compiled calls keeps OpenBLAS busy, and its threads.
    ``progress``, a bar over the queries, is told after each iteration how many have ended and at which
    iteration the batch is."""
    gradients = TimeGradients.of(field, spec.backend)
    planning = Planning(gradients, np.shape(starts)[1], spec.beta, seed, segment_free, speed)
    step, joins = make_step(spec.step, planning), Joins(spec.join, spec.d_g, segment_free)
    plain = step.plain and joins.plain and spec.restart is None
    stepwise = not plain or gradients.compiled_one(len(starts)) is None
    with one_blas_thread(len(starts)) if stepwise else nullcontext():
        return _plan(gradients, starts, goals, env, spec, step, joins, seed, plain, progress)


def _plan(gradients: TimeGradients, starts: np.ndarray, goals: np.ndarray, env: np.ndarray, spec: PlannerSpec,
          step: StepRule, joins: Joins, seed: int, plain: bool, progress: Bar | None = None) -> PlanResult:
    """:func:`plan` with the field's passes and the call's rules; ``plain``: nothing but d_g and line of
    sight decides between gradient steps."""
    dtype = np.float32 if gradients.dtype == torch.float32 else np.float64
    qs, qg = np.array(starts, dtype), np.array(goals, dtype)
    env = np.asarray(env, np.int64)
    n = len(qs)
    traces = _Traces(qs, qg)
    done_at = np.full(n, -1)
    restarts = None if spec.restart is None else StallRestarts(
        spec.restart, spec.beta, np.linalg.norm(qs - qg, axis=1), seed, joins.segment_free if joins.free_edges else None)
    met = joins.first(qs, qg, env)
    done_at[met] = 0
    active = np.arange(n)[~met]
    every = joins.every
    it = 1
    while it <= spec.max_iters and len(active):
        if plain and gradients.compiled_one(len(active)) is not None:
            # nothing to decide between steps but d_g: the descent up to the next line-of-sight iteration
            # (or to the end) in one compiled call
            chunk = min(every - (it - 1) % every if every else spec.max_iters, spec.max_iters - it + 1)
            steps_s, steps_g, met_at = gradients.descent(qs[active], qg[active], env[active], spec.beta, spec.d_g,
                                                         chunk)
            for j, (a_s, a_g) in enumerate(zip(steps_s[1:], steps_g[1:]), 1):
                planning = (met_at < 0) | (met_at >= j)   # the queries that had not met before iteration j
                traces.add(active[planning], a_s[planning], a_g[planning])
            qs[active], qg[active] = steps_s[-1], steps_g[-1]
            done_at[active[met_at > 0]] = met_at[met_at > 0] + it - 1
            active = active[met_at <= 0]
            it += chunk
            if every and (it - 1) % every == 0 and len(active):
                met = joins.joined(qs, qg, env, active, np.zeros(len(active), bool), True)
                done_at[active[met]] = it - 1
                active = active[~met]
            _report(progress, n - len(active), it - 1, spec.max_iters)
            continue
        qs[active], qg[active] = step.step(qs[active], qg[active], env[active])
        gap = np.linalg.norm(qs - qg, axis=1)
        if restarts is not None:
            stalled = restarts.stalled(active, gap)
            if len(stalled):
                traces.add(stalled, qs[stalled], qg[stalled])   # the step's end, where the jump starts
                restarts.restart(qs, qg, env, stalled)
        traces.add(active, qs[active], qg[active])
        met = joins.joined(qs, qg, env, active, gap[active] < spec.d_g, every > 0 and it % every == 0)
        done_at[active[met]] = it
        active = active[~met]
        _report(progress, n - len(active), it, spec.max_iters)
        it += 1
    paths, entries = traces.paths()
    count = np.zeros(n, int) if restarts is None else restarts.restarts
    last = entries - count   # a restart's iteration records two points: the step's end and the jump's
    reached = done_at >= 0
    return PlanResult(paths=paths, reached=reached, iterations=last, restarts=count)


def _report(progress: Bar | None, ended: int, it: int, max_iters: int) -> None:
    if progress is not None:
        progress.update(completed=ended, description=f"planning (iteration {it} of at most {max_iters})")
