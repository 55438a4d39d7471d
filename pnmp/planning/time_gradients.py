"""grad T at both ends of a batch of queries, and the planner's step down it, numpy in and out, by the
backend the planner's settings name (``planner.backend``).

T(q_s, q_g) = |q_g - q_s| / tau, so with u = (q_g - q_s) / |q_g - q_s|:
grad_s T = -u / tau - |q_g - q_s| grad_s tau / tau^2 and grad_g T = u / tau - |q_g - q_s| grad_g tau / tau^2.
The step of each end is q <- q - beta grad T / |grad T|^2 (= q - beta S^2 grad T, S = 1 / |grad T|), kept
in the box [-0.5, 0.5]^d. tau and grad tau come from the torch module (its forward and autograd, on the
field's device) or from the compiled CPU pass built from it (``pnmp.model.compiled``): ``torch`` always the
module, ``compiled`` always the compiled pass (a network, device or dtype it does not compute is an error),
``auto`` the compiled pass for batches of at most ``small_batch`` queries where it computes the network,
else the module. With one compiled pass, a step is one compiled call (pass, gradients and step). The
lookahead planner's tau of candidates (forward only) comes the same way: compiled for at most
``small_candidates`` candidates (``auto``), else the field's own ``tau_rows``.
"""

from __future__ import annotations

import weakref

import numpy as np
import torch
from numba import njit

from pnmp.errors import PnmpError
from pnmp.model.compiled.cpu_pass import CpuPass, cpu_passes
from pnmp.model.compiled.folded_layers import UnsupportedNetwork
from pnmp.model.compiled.kernels import tau_and_gradient
from pnmp.model.reference import autograd_tau_gradient
from pnmp.scenes.rows import rows_by_environment

# sizes up to which the compiled passes are faster than the torch module with one thread (benchmarks/
# planning_latency.py, "crossover" and "candidate_crossover"); beyond, backend auto takes the module
SMALL_BATCH = 4096  # queries
SMALL_CANDIDATES = 8192  # the lookahead's candidates, forward only
BACKENDS = ("torch", "compiled", "auto")


@njit(cache=True, fastmath=True, error_model="numpy")
def _gradients(tau, grad, xs, xg):
    """grad_s T (N, d) and grad_g T (N, d) from tau (N,) and grad tau (N, 2d) (the module's formula)."""
    n, d = xs.shape
    g_s, g_g = np.empty_like(xs), np.empty_like(xs)
    for r in range(n):
        dist = 0.0
        for k in range(d):
            dist += (xg[r, k] - xs[r, k]) ** 2
        dist = max(np.sqrt(dist), 1e-9)
        scale = dist / (tau[r] * tau[r])
        for k in range(d):
            u = (xg[r, k] - xs[r, k]) / (dist * tau[r])
            g_s[r, k] = -u - scale * grad[r, k]
            g_g[r, k] = u - scale * grad[r, d + k]
    return g_s, g_g


@njit(cache=True, fastmath=True, error_model="numpy")
def _descend(q, g, beta):
    """q - beta g / |g|^2 per row, kept in [-0.5, 0.5]^d."""
    out = np.empty_like(q)
    for r in range(q.shape[0]):
        norm2 = 0.0
        for k in range(q.shape[1]):
            norm2 += g[r, k] * g[r, k]
        norm2 = max(norm2, 1e-12)
        for k in range(q.shape[1]):
            out[r, k] = min(max(q[r, k] - beta * g[r, k] / norm2, -0.5), 0.5)
    return out


@njit(inline="always")   # its three calls inside the descent; a single step is a descent of one iteration
def _compiled_step(xs, xg, env, fourier, w, wt, bias, dims, n_enc, n_gen, c, beta):
    """Both ends after one step: the compiled pass, grad T (:func:`_gradients`) and the step (:func:`_descend`)."""
    tau, grad = tau_and_gradient(xs, xg, env, fourier, w, wt, bias, dims, n_enc, n_gen, c)
    g_s, g_g = _gradients(tau, grad, xs, xg)
    return _descend(xs, g_s, beta), _descend(xg, g_g, beta)


@njit(cache=True, fastmath=True, error_model="numpy")
def _compiled_descent(xs, xg, env, fourier, w, wt, bias, dims, n_enc, n_gen, c, beta, d_g, max_iters):
    """Steps of every query until its ends are within d_g or max_iters: the ends after each iteration
    (iterations + 1, N, d) each, from the given ones, and the iteration at which each query met (-1: never).
    Element loops throughout: numba compiles array assignments' shape checks for seconds."""
    n, d = xs.shape
    trace_s, trace_g = np.empty((max_iters + 1, n, d), np.float32), np.empty((max_iters + 1, n, d), np.float32)
    for r in range(n):
        for k in range(d):
            trace_s[0, r, k], trace_g[0, r, k] = xs[r, k], xg[r, k]
    met_at = np.full(n, -1, np.int64)
    active = np.arange(n)
    done = 0
    for it in range(1, max_iters + 1):
        m = len(active)
        a_s, a_g, a_env = np.empty((m, d), np.float32), np.empty((m, d), np.float32), np.empty(m, np.int64)
        for j in range(m):
            a_env[j] = env[active[j]]
            for k in range(d):
                a_s[j, k], a_g[j, k] = trace_s[it - 1, active[j], k], trace_g[it - 1, active[j], k]
        a_s, a_g = _compiled_step(a_s, a_g, a_env, fourier, w, wt, bias, dims, n_enc, n_gen, c, beta)
        for r in range(n):
            for k in range(d):
                trace_s[it, r, k], trace_g[it, r, k] = trace_s[it - 1, r, k], trace_g[it - 1, r, k]
        left = 0
        for j in range(m):
            gap = np.float32(0)
            for k in range(d):
                trace_s[it, active[j], k], trace_g[it, active[j], k] = a_s[j, k], a_g[j, k]
                gap += (a_s[j, k] - a_g[j, k]) ** 2
            if np.sqrt(gap) < d_g:
                met_at[active[j]] = it
            else:
                active[left] = active[j]
                left += 1
        active = active[:left]
        done = it
        if left == 0:
            break
    return trace_s[: done + 1], trace_g[: done + 1], met_at


class TimeGradients:
    """Build with :meth:`of`, which reuses the passes of a field whose weights have not changed."""

    _built: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()

    @classmethod
    def of(cls, field: torch.nn.Module, backend: str = "auto") -> TimeGradients:
        """The passes of ``field`` by ``backend`` (one of BACKENDS), rebuilt only after its weights change
        (in-place updates bump each tensor's version counter) or another backend is asked for."""
        cached = cls._built.get(field)
        if (cached is None or cached.backend != backend
                or tuple(p._version for p in cached.params) != cached.versions):
            cached = cls._built[field] = cls(field, backend=backend)
        return cached

    def __init__(self, field: torch.nn.Module, small_batch: int = SMALL_BATCH,
                 small_candidates: int = SMALL_CANDIDATES, backend: str = "auto"):
        self.field = weakref.ref(field)   # the cache's key: a strong reference would keep it alive
        self.params = list(field.parameters())
        self.versions = tuple(p._version for p in self.params)
        self.device, self.dtype = self.params[0].device, self.params[0].dtype
        self.backend = backend
        self.compiled = None
        if backend == "compiled":
            try:
                self.compiled = cpu_passes(field)
            except UnsupportedNetwork as exc:
                raise PnmpError(f"planner.backend: compiled: {exc}") from None
            small_batch = small_candidates = np.iinfo(np.int64).max
        elif backend == "auto":
            try:
                self.compiled = cpu_passes(field)
            except UnsupportedNetwork:
                pass
        elif backend != "torch":
            raise PnmpError(f"planner.backend: {backend!r}: expected one of {', '.join(BACKENDS)}")
        self.small_batch, self.small_candidates = small_batch, small_candidates

    def _tensors(self, a: np.ndarray, b: np.ndarray, env: np.ndarray) -> tuple[torch.Tensor, ...]:
        """Points a and b in the field's dtype and environments as long, on the field's device."""
        return (torch.as_tensor(a, dtype=self.dtype, device=self.device),
                torch.as_tensor(b, dtype=self.dtype, device=self.device),
                torch.as_tensor(env, dtype=torch.long, device=self.device))

    def _members(self, env: np.ndarray):
        """(compiled pass, rows, their environment indices for it) per environment in ``env``: the one pass
        of a TimeField for all rows, or member e with index 0 for a PerEnvironmentField's rows of e
        (``rows_by_environment``: a slice where they all lie in one)."""
        if len(self.compiled) == 1:
            yield self.compiled[0], slice(None), env
            return
        for e, sel in rows_by_environment(env):
            yield self.compiled[e], sel, np.zeros_like(env[sel])

    def tau(self, xs: np.ndarray, xg: np.ndarray, env: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """tau (N,) and grad tau (N, 2d) in (start, goal) order."""
        if self.compiled is not None and len(xs) <= self.small_batch:
            tau, grad = np.empty(len(xs), np.float32), np.empty((len(xs), 2 * xs.shape[1]), np.float32)
            for compiled, sel, e in self._members(env):
                tau[sel], grad[sel] = compiled(xs[sel], xg[sel], e)
            return tau, grad
        tau, grad = autograd_tau_gradient(self.field(), *self._tensors(xs, xg, env))
        return tau.cpu().numpy(), grad.cpu().numpy()

    def tau_rows(self, points: np.ndarray, rows: np.ndarray, other: np.ndarray, env: np.ndarray) -> np.ndarray:
        """tau(points_m, other_{rows_m}) (M,) for points (M, d), rows (M,), other (N, d), env (N,)."""
        if self.compiled is not None and len(points) <= self.small_candidates:
            tau = np.empty(len(points), np.float32)
            for compiled, sel, e in self._members(env):
                if isinstance(sel, slice):
                    tau[:] = compiled.tau_rows(points, rows, other, e)
                    continue
                mine = sel[rows]
                local = np.cumsum(sel) - 1   # each row's index among the member's rows
                tau[mine] = compiled.tau_rows(points[mine], local[rows[mine]], other[sel], e)
            return tau
        points_t, other_t, env_t = self._tensors(points, other, env)
        with torch.inference_mode():
            tau = self.field().tau_rows(points_t, torch.as_tensor(rows, dtype=torch.long, device=self.device),
                                        other_t, env_t)
        return tau.cpu().numpy()

    def __call__(self, xs: np.ndarray, xg: np.ndarray, env: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """grad_s T (N, d) and grad_g T (N, d)."""
        tau, grad = self.tau(xs, xg, env)
        return _gradients(tau, grad, xs.astype(grad.dtype), xg.astype(grad.dtype))

    def compiled_one(self, n: int) -> CpuPass | None:
        """The one compiled pass that answers a batch of n queries, if there is one."""
        small = self.compiled is not None and len(self.compiled) == 1 and n <= self.small_batch
        return self.compiled[0] if small else None

    def descent(self, xs: np.ndarray, xg: np.ndarray, env: np.ndarray, beta: float, d_g: float,
                max_iters: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`step` until each query's ends are within d_g, at most max_iters times, in one compiled
        call (for a batch that :meth:`compiled_one` answers): the ends after each iteration, (iterations +
        1, N, d) each, and the iteration at which each query met (-1: never)."""
        one = self.compiled_one(len(xs))
        return _compiled_descent(*one.inputs(xs, xg, env), *one.weights, np.float32(beta), float(d_g), max_iters)

    def step(self, xs: np.ndarray, xg: np.ndarray, env: np.ndarray, beta: float) -> tuple[np.ndarray, np.ndarray]:
        """Both ends after one planner step of length beta S (the module's formula), in the dtype of xs."""
        one = self.compiled_one(len(xs))
        if one is not None:
            trace_s, trace_g, _ = _compiled_descent(*one.inputs(xs, xg, env), *one.weights, np.float32(beta), 0.0, 1)
            qs, qg = trace_s[1], trace_g[1]
        else:
            g_s, g_g = self(xs, xg, env)
            qs, qg = _descend(xs.astype(g_s.dtype), g_s, beta), _descend(xg.astype(g_g.dtype), g_g, beta)
        return qs.astype(xs.dtype, copy=False), qg.astype(xs.dtype, copy=False)
