"""The bidirectional gradient planner of NTFields / P-NTFields, batched over queries.

Both ends move down the travel-time field, q <- q - beta S(q)^2 grad_q T(q_s, q_g), with S = 1/|grad T|,
so each step has length beta S: long in open space, short near obstacles. A query stops when
|q_s - q_g| < d_g; its path is the start's trace followed by the goal's trace reversed.

Given the scene's segment test (``segment_free``), two additions of this project: the ends are joined
only when the straight segment between them is free, and every ``connect_every`` iterations they are
joined as soon as it is (line of sight, at any distance). With ``stall_window``, an end pair whose
distance has not shrunk by ``beta`` over that many iterations is stalled, and both ends are restarted by
a random jump of ``stall_jump`` planner steps (a checked planner keeps an end whose jump is not free).
With ``lookahead_directions`` = K > 0 and the scene's speed (``speed(points, env)``, for the Bellman
term's segment cost), each end instead takes the best of K spread steps of length beta and the one
towards the other end by the Bellman rule: q <- argmin_q' c(q, q') + T(q', other end).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import torch

from pnmp.config import PlannerSpec
from pnmp.model import TimeField
from pnmp.model.bellman import Speed, best_step
from pnmp.model.eikonal import travel_time_gradients

SegmentTest = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]   # (a, b, env) -> (Q,) bool


@dataclass
class PlanResult:
    paths: list[np.ndarray]   # one (n_i, d) array per query, from its start to its goal
    reached: np.ndarray       # (Q,) bool: the two ends met within max_iters
    iterations: np.ndarray    # (Q,) int: iterations used
    restarts: np.ndarray      # (Q,) int: stall restarts


def _step(q: torch.Tensor, grad: torch.Tensor, beta: float) -> torch.Tensor:
    """q - beta grad / |grad|^2 (= q - beta S^2 grad T), kept in the box."""
    return (q - beta * grad / (grad * grad).sum(1, keepdim=True).clamp_min(1e-12)).clamp(-0.5, 0.5)


def _lookahead(field: TimeField, q: torch.Tensor, other: torch.Tensor, env: torch.Tensor, spec: PlannerSpec,
               speed: Speed, gen: torch.Generator) -> torch.Tensor:
    """The best step of length beta (in ``lookahead_pieces`` pieces), towards the other end or along one of
    ``lookahead_directions`` spread directions: argmin_q' c(q, q') + T(q', other) (``best_step``)."""
    return best_step(field.travel_time_candidates, q, other, env, speed, [spec.beta],
                     spec.lookahead_directions, spec.beta / spec.lookahead_pieces, gen)[2]


def _restart(qs: torch.Tensor, qg: torch.Tensor, stalled: torch.Tensor, env: np.ndarray, spec: PlannerSpec,
             segment_free: SegmentTest | None, gen: torch.Generator) -> None:
    """Move both ends of the ``stalled`` queries by ``stall_jump`` steps in random directions, in place; a
    checked planner keeps an end whose jump is not along a free segment."""
    length = spec.stall_jump * spec.beta
    for q in (qs, qg):
        u = torch.randn(len(stalled), q.shape[1], generator=gen, dtype=q.dtype).to(q.device)
        moved = (q[stalled] + length * u / u.norm(dim=1, keepdim=True).clamp_min(1e-12)).clamp(-0.5, 0.5)
        if segment_free is not None:
            ok = segment_free(q[stalled].cpu().numpy(), moved.cpu().numpy(), env[stalled.cpu().numpy()])
            blocked = ~torch.as_tensor(ok, device=q.device)
            moved[blocked] = q[stalled][blocked]
        q[stalled] = moved


@torch.no_grad()
def plan(field: TimeField, starts: np.ndarray, goals: np.ndarray, env: np.ndarray, spec: PlannerSpec,
         segment_free: SegmentTest | None = None, speed: Speed | None = None,
         seed: int = 0) -> PlanResult:
    device = next(field.parameters()).device
    dtype = next(field.parameters()).dtype
    qs = torch.as_tensor(starts, dtype=dtype, device=device).clone()
    qg = torch.as_tensor(goals, dtype=dtype, device=device).clone()
    e = torch.as_tensor(env, dtype=torch.long, device=device)
    n = len(qs)
    gen = torch.Generator().manual_seed(seed)
    trace_s, trace_g = [qs.cpu().numpy().copy()], [qg.cpu().numpy().copy()]
    done_at = np.full(n, -1)
    restarts = np.zeros(n, int)
    window = spec.stall_window
    history = [(qs - qg).norm(dim=1)]

    def joinable(idx: torch.Tensor, close: torch.Tensor, any_distance: bool) -> torch.Tensor:
        """Which of the active queries ``idx`` are joined now: those with ends within d_g (``close``), or
        any on a line-of-sight iteration; with a segment test, only where the segment between them is free."""
        if segment_free is None:
            return close
        cand = torch.ones_like(close) if any_distance else close
        ok = torch.zeros_like(close)
        if cand.any():
            sel = idx[cand].cpu().numpy()
            free = segment_free(qs[sel].cpu().numpy(), qg[sel].cpu().numpy(), env[sel])
            ok[cand] = torch.as_tensor(free, device=device)
        return ok

    active = torch.arange(n, device=device)
    met = joinable(active, (qs - qg).norm(dim=1) < spec.d_g, spec.connect_every > 0)
    done_at[active[met].cpu().numpy()] = 0
    active = active[~met]
    for it in range(1, spec.max_iters + 1):
        if len(active) == 0:
            break
        a_s, a_g = qs[active], qg[active]
        if spec.lookahead_directions:
            qs[active] = _lookahead(field, a_s, a_g, e[active], spec, speed, gen)
            qg[active] = _lookahead(field, a_g, a_s, e[active], spec, speed, gen)
        else:
            _, g_s, g_g = travel_time_gradients(field.tau_jet(a_s, a_g, e[active], order=1), a_s, a_g)
            qs[active], qg[active] = _step(a_s, g_s, spec.beta), _step(a_g, g_g, spec.beta)
        gap = (qs - qg).norm(dim=1)
        if window:
            history.append(gap.clone())
            if len(history) > window:
                stalled = active[history[-window - 1][active] - gap[active] < spec.beta]
                if len(stalled):
                    _restart(qs, qg, stalled, env, spec, segment_free, gen)
                    restarts[stalled.cpu().numpy()] += 1
                    history[-1][stalled] = (qs[stalled] - qg[stalled]).norm(dim=1)
                    for h in history[-window - 1 : -1]:
                        h[stalled] = float("inf")
        trace_s.append(qs.cpu().numpy().copy())
        trace_g.append(qg.cpu().numpy().copy())
        met = joinable(active, gap[active] < spec.d_g, spec.connect_every > 0 and it % spec.connect_every == 0)
        done_at[active[met].cpu().numpy()] = it
        active = active[~met]
    ts, tg = np.stack(trace_s, 1), np.stack(trace_g, 1)
    reached = done_at >= 0
    last = np.where(reached, done_at, len(trace_s) - 1)
    paths = [np.concatenate([ts[i, : last[i] + 1], tg[i, : last[i] + 1][::-1]]) for i in range(n)]
    return PlanResult(paths=paths, reached=reached, iterations=last, restarts=restarts)
