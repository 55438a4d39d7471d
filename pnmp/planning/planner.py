"""The bidirectional gradient planner of NTFields / P-NTFields, batched over queries.

Both ends move down the travel-time field, q <- q - beta S(q)^2 grad_q T(q_s, q_g), with S = 1/|grad T|,
so each step has length beta S: long in open space, short near obstacles. A query stops when
|q_s - q_g| < d_g; its path is the start's trace followed by the goal's trace reversed. The loop runs on
numpy arrays; grad T comes from ``TimeGradients`` (by ``backend``: the compiled CPU pass, the torch module, or
``auto``: the compiled pass for a few queries on the CPU, the module for many or on a GPU).

Given the scene's segment test (``segment_free``), additions of this project: with ``straight_first`` a
query whose straight segment is free is answered by it before any step; ``checked`` joins the ends only
when the segment between them is free; every ``connect_every`` iterations they are joined as soon as it is
(line of sight, at any distance). With ``stall_window``, an end pair whose distance has not shrunk by
``beta`` over that many iterations is stalled, and both ends are restarted by a random jump of
``stall_jump`` planner steps (a checked planner keeps an end whose jump is not free). With
``lookahead_directions`` = K > 0 and the scene's speed (``speed(points, env)`` on numpy arrays, for the
Bellman term's segment cost), each end instead takes the best of K spread steps of length beta and the one
towards the other end by the Bellman rule: q <- argmin_q' c(q, q') + T(q', other end)
(``pnmp.planning.lookahead``: both ends of every active query in one call). With ``free_beta``, a step is
first tried as a gradient step of free_beta S; where the scene's test does not pass its segment, the end
takes the planner's own step instead (the lookahead's, or a gradient step of beta S along the same line):
long steps in open space at the cost of one segment test per end and iteration.
"""

from __future__ import annotations

from contextlib import nullcontext
from dataclasses import dataclass

import numpy as np
import torch

from pnmp.config import PlannerSpec
from pnmp.model.network import TimeField
from pnmp.model.bellman_targets import pieces_for
from pnmp.model.compiled.blas_threads import one_blas_thread
from pnmp.planning.lookahead import SegmentTest, SpeedArrays, SpreadDirections, lookahead_step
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


def _restart(qs: np.ndarray, qg: np.ndarray, stalled: np.ndarray, env: np.ndarray, spec: PlannerSpec,
             segment_free: SegmentTest | None, rng: np.random.Generator) -> None:
    """Move both ends of the ``stalled`` queries by ``stall_jump`` steps in random directions, in place; a
    checked planner keeps an end whose jump is not along a free segment."""
    length = spec.stall_jump * spec.beta
    for q in (qs, qg):
        u = rng.standard_normal((len(stalled), q.shape[1])).astype(q.dtype)
        moved = np.clip(q[stalled] + length * u / np.maximum(np.linalg.norm(u, axis=1, keepdims=True), 1e-12),
                        -0.5, 0.5)
        if segment_free is not None and spec.checked:
            blocked = ~segment_free(q[stalled], moved, env[stalled])
            moved[blocked] = q[stalled][blocked]
        q[stalled] = moved


def plan(field: TimeField, starts: np.ndarray, goals: np.ndarray, env: np.ndarray, spec: PlannerSpec,
         segment_free: SegmentTest | None = None, speed: SpeedArrays | None = None,
         seed: int = 0) -> PlanResult:
    """The paths of a batch of queries by the module's planner. Where it steps from Python (it decides
    between steps, or the field has no single compiled pass for the batch), the pauses between the compiled
    passes' BLAS products let OpenBLAS's threads fall asleep, to be woken again at a cost: it plans with one
    BLAS thread (``one_blas_thread``). A descent in compiled calls keeps OpenBLAS busy, and its threads."""
    gradients = TimeGradients.of(field, spec.backend)
    decides = _decides_between_steps(spec, segment_free)
    stepwise = decides or gradients.compiled_one(len(starts)) is None
    with one_blas_thread(len(starts)) if stepwise else nullcontext():
        return _plan(gradients, starts, goals, env, spec, segment_free, speed, seed, plain=not decides)


def _long_steps(spec: PlannerSpec, segment_free: SegmentTest | None) -> bool:
    """Whether each step is first tried free_beta long (which needs the segment test)."""
    return spec.free_beta is not None and segment_free is not None


def _decides_between_steps(spec: PlannerSpec, segment_free: SegmentTest | None) -> bool:
    """Whether anything but d_g and line of sight decides between steps (lookahead, stall restarts, long
    steps, checked joins): else the descent runs in compiled calls of many steps."""
    return bool(spec.lookahead_directions or spec.stall_window or _long_steps(spec, segment_free)
                or (spec.checked and segment_free))


def _plan(gradients: TimeGradients, starts: np.ndarray, goals: np.ndarray, env: np.ndarray, spec: PlannerSpec,
          segment_free: SegmentTest | None, speed: SpeedArrays | None, seed: int, plain: bool) -> PlanResult:
    """:func:`plan` with the field's passes; ``plain``: nothing but d_g and line of sight decides between
    steps."""
    dtype = np.float32 if gradients.dtype == torch.float32 else np.float64
    qs, qg = np.array(starts, dtype), np.array(goals, dtype)
    env = np.asarray(env, np.int64)
    n = len(qs)
    spread = SpreadDirections(spec.lookahead_directions, qs.shape[1], seed)
    pieces = pieces_for(spec.beta, spec.beta / spec.lookahead_pieces)
    rng = None   # the restarts' generator, made at the first restart (a query answered at once needs none)
    traces = _Traces(qs, qg)
    done_at = np.full(n, -1)
    restarts = np.zeros(n, int)
    window = spec.stall_window
    history = [np.linalg.norm(qs - qg, axis=1)]

    def joinable(idx: np.ndarray, close: np.ndarray, any_distance: bool) -> np.ndarray:
        """Which of the active queries ``idx`` are joined now: those with ends within d_g (``close``; when
        ``checked``, only by a free segment) and, on a line-of-sight iteration, any whose segment is free."""
        if segment_free is None:
            return close
        joined = np.zeros_like(close) if spec.checked else close.copy()
        cand = (np.ones_like(close) if any_distance else close) & ~joined
        if cand.any():
            sel = idx[cand]
            joined[cand] = segment_free(qs[sel], qg[sel], env[sel])
        return joined

    active = np.arange(n)
    met = joinable(active, history[0] < spec.d_g, spec.straight_first or spec.connect_every > 0)
    done_at[met] = 0
    active = active[~met]
    every = spec.connect_every if segment_free is not None else 0
    long_steps = _long_steps(spec, segment_free)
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
                met = joinable(active, np.zeros(len(active), bool), True)
                done_at[active[met]] = it - 1
                active = active[~met]
            continue
        a_s, a_g, a_e = qs[active], qg[active], env[active]
        if spec.lookahead_directions or long_steps:   # both ends in one call: the starts' rows, then the goals'
            here, ends_env = np.concatenate([a_s, a_g]), np.concatenate([a_e, a_e])
            if long_steps:   # a step of free_beta where its segment is free
                moved = np.concatenate(gradients.step(a_s, a_g, a_e, spec.free_beta))
                blocked = ~segment_free(here, moved, ends_env)
            else:
                moved, blocked = here.copy(), np.ones(len(here), bool)
            if blocked.any() and spec.lookahead_directions:   # elsewhere the lookahead's step
                moved[blocked] = lookahead_step(gradients, here[blocked], np.concatenate([a_g, a_s])[blocked],
                                                ends_env[blocked], spread.take(int(blocked.sum())), speed,
                                                spec.beta, pieces, segment_free if spec.free_steps else None)
            elif blocked.any():   # or one of beta along the same line
                moved[blocked] = here[blocked] + (spec.beta / spec.free_beta) * (moved[blocked] - here[blocked])
            qs[active], qg[active] = moved[: len(active)], moved[len(active) :]
        else:
            qs[active], qg[active] = gradients.step(a_s, a_g, a_e, spec.beta)
        gap = np.linalg.norm(qs - qg, axis=1)
        if window:
            history.append(gap.copy())
            if len(history) > window:
                stalled = active[history[-window - 1][active] - gap[active] < spec.beta]
                if len(stalled):
                    traces.add(stalled, qs[stalled], qg[stalled])   # the step's end, where the jump starts
                    rng = rng or np.random.default_rng(seed)
                    _restart(qs, qg, stalled, env, spec, segment_free, rng)
                    restarts[stalled] += 1
                    history[-1][stalled] = np.linalg.norm(qs[stalled] - qg[stalled], axis=1)
                    for h in history[-window - 1 : -1]:
                        h[stalled] = np.inf
        traces.add(active, qs[active], qg[active])
        met = joinable(active, gap[active] < spec.d_g, every > 0 and it % every == 0)
        done_at[active[met]] = it
        active = active[~met]
        it += 1
    paths, entries = traces.paths()
    last = entries - restarts   # a restart's iteration records two points: the step's end and the jump's
    reached = done_at >= 0
    return PlanResult(paths=paths, reached=reached, iterations=last, restarts=restarts)
