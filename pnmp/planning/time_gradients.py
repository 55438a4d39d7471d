"""grad T at both ends of a batch of queries, numpy in and out, by the fastest pass for the batch size.

T(q_s, q_g) = |q_g - q_s| / tau, so with u = (q_g - q_s) / |q_g - q_s|:
grad_s T = -u / tau - |q_g - q_s| grad_s tau / tau^2 and grad_g T = u / tau - |q_g - q_s| grad_g tau / tau^2.
tau and grad tau come from the compiled CPU pass (``pnmp.model.cpu_pass``) for batches of at most
``small_batch`` queries on the CPU, else from the torch pass on the field's device (``pnmp.model.gradient``).
The lookahead planner's tau of candidates (forward only) comes the same way: compiled for at most
``small_candidates`` candidates, else the field's own ``tau_candidates``.
"""

from __future__ import annotations

import weakref

import numpy as np
import torch

from pnmp.model.cpu_pass import cpu_passes
from pnmp.model.gradient import planning_pass

SMALL_BATCH = 12  # queries up to which the compiled pass is faster (benchmarks/planning_latency.py, "crossover")
SMALL_CANDIDATES = 36  # candidates up to which the compiled forward pass is faster ("candidate_crossover")


class TimeGradients:
    """Build with :meth:`of`, which reuses the passes of a field whose weights have not changed."""

    _built: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()

    @classmethod
    def of(cls, field: torch.nn.Module) -> TimeGradients:
        """The passes of ``field``, rebuilt only after its weights change (in-place updates bump each
        tensor's version counter)."""
        cached = cls._built.get(field)
        if cached is None or tuple(p._version for p in cached.params) != cached.versions:
            cached = cls._built[field] = cls(field)
        return cached

    def __init__(self, field: torch.nn.Module, small_batch: int = SMALL_BATCH,
                 small_candidates: int = SMALL_CANDIDATES):
        self.field = weakref.ref(field)   # the cache's key: a strong reference would keep it alive
        self.params = list(field.parameters())
        self.versions = tuple(p._version for p in self.params)
        self.device, self.dtype = self.params[0].device, self.params[0].dtype
        self.torch_pass = planning_pass(field)
        on_cpu = self.device.type == "cpu" and self.dtype == torch.float32
        self.compiled = cpu_passes(self.torch_pass) if on_cpu else None
        self.small_batch, self.small_candidates = small_batch, small_candidates

    def _members(self, env: np.ndarray):
        """(compiled pass, rows, their environment indices for it) per environment in ``env``: the one pass
        of a TimeField for all rows, or member e with index 0 for a PerEnvironmentField's rows of e."""
        if len(self.compiled) == 1:
            yield self.compiled[0], slice(None), env
            return
        for e in np.unique(env):
            sel = env == e
            yield self.compiled[int(e)], sel, np.zeros(int(sel.sum()), np.int64)

    def tau(self, xs: np.ndarray, xg: np.ndarray, env: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """tau (N,) and grad tau (N, 2d) in (start, goal) order."""
        if self.compiled is not None and len(xs) <= self.small_batch:
            tau, grad = np.empty(len(xs), np.float32), np.empty((len(xs), 2 * xs.shape[1]), np.float32)
            for compiled, sel, e in self._members(env):
                tau[sel], grad[sel] = compiled(xs[sel], xg[sel], e)
            return tau, grad
        as_t = lambda a, dt: torch.as_tensor(a, dtype=dt, device=self.device)  # noqa: E731
        with torch.no_grad():
            jet = self.torch_pass(as_t(xs, self.dtype), as_t(xg, self.dtype), as_t(env, torch.long))
        return jet.v[:, 0].cpu().numpy(), jet.g[:, :, 0].cpu().numpy()

    def tau_candidates(self, cand: np.ndarray, other: np.ndarray, env: np.ndarray) -> np.ndarray:
        """tau(q'_k, other) (N, K) for candidates (N, K, d), other (N, d), env (N,)."""
        if self.compiled is not None and cand.shape[0] * cand.shape[1] <= self.small_candidates:
            tau = np.empty(cand.shape[:2], np.float32)
            for compiled, sel, e in self._members(env):
                tau[sel] = compiled.tau_candidates(cand[sel], other[sel], e)
            return tau
        as_t = lambda a, dt: torch.as_tensor(a, dtype=dt, device=self.device)  # noqa: E731
        with torch.no_grad():
            tau = self.field().tau_candidates(as_t(cand, self.dtype), as_t(other, self.dtype), as_t(env, torch.long))
        return tau.cpu().numpy()

    def __call__(self, xs: np.ndarray, xg: np.ndarray, env: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """grad_s T (N, d) and grad_g T (N, d)."""
        tau, grad = self.tau(xs, xg, env)
        d = xs.shape[1]
        diff = xg - xs
        dist = np.maximum(np.sqrt((diff * diff).sum(1)), 1e-9)[:, None]
        tau = tau[:, None]
        u = diff / (dist * tau)
        scale = dist / (tau * tau)
        return -u - scale * grad[:, :d], u - scale * grad[:, d:]
