"""The bidirectional gradient planner of NTFields / P-NTFields, batched over queries.

Both ends move down the travel-time field, q <- q - beta S(q)^2 grad_q T(q_s, q_g), with S = 1/|grad T|,
so each step has length beta S: long in open space, short near obstacles. A query stops when
|q_s - q_g| < d_g; its path is the start's trace followed by the goal's trace reversed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from pnmp.model import TimeField
from pnmp.model.eikonal import travel_time_gradients


@dataclass
class PlanResult:
    paths: list[np.ndarray]   # one (n_i, d) array per query, from its start to its goal
    reached: np.ndarray       # (Q,) bool: the two ends met within max_iters
    iterations: np.ndarray    # (Q,) int: iterations used


@torch.no_grad()
def plan(field: TimeField, starts: np.ndarray, goals: np.ndarray, env: np.ndarray,
         beta: float, d_g: float, max_iters: int) -> PlanResult:
    device = next(field.parameters()).device
    dtype = next(field.parameters()).dtype
    qs = torch.as_tensor(starts, dtype=dtype, device=device).clone()
    qg = torch.as_tensor(goals, dtype=dtype, device=device).clone()
    e = torch.as_tensor(env, dtype=torch.long, device=device)
    n = len(qs)
    trace_s, trace_g = [qs.cpu().numpy().copy()], [qg.cpu().numpy().copy()]
    done_at = np.full(n, -1)
    active = torch.arange(n, device=device)
    active = active[(qs - qg).norm(dim=1) >= d_g]
    done_at[np.setdiff1d(np.arange(n), active.cpu().numpy())] = 0
    for it in range(1, max_iters + 1):
        if len(active) == 0:
            break
        a_s, a_g = qs[active], qg[active]
        _, g_s, g_g = travel_time_gradients(field.tau_jet(a_s, a_g, e[active], order=1), a_s, a_g)
        a_s = (a_s - beta * g_s / (g_s * g_s).sum(1, keepdim=True).clamp_min(1e-12)).clamp(-0.5, 0.5)
        a_g = (a_g - beta * g_g / (g_g * g_g).sum(1, keepdim=True).clamp_min(1e-12)).clamp(-0.5, 0.5)
        qs[active], qg[active] = a_s, a_g
        trace_s.append(qs.cpu().numpy().copy())
        trace_g.append(qg.cpu().numpy().copy())
        met = (a_s - a_g).norm(dim=1) < d_g
        done_at[active[met].cpu().numpy()] = it
        active = active[~met]
    ts, tg = np.stack(trace_s, 1), np.stack(trace_g, 1)
    reached = done_at >= 0
    last = np.where(reached, done_at, len(trace_s) - 1)
    paths = [np.concatenate([ts[i, : last[i] + 1], tg[i, : last[i] + 1][::-1]]) for i in range(n)]
    return PlanResult(paths=paths, reached=reached, iterations=last)
