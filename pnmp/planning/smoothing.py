"""Shortcut smoothing of planned paths, batched over queries, by the success check's own segment test.

Only a path all of whose segments are free by :func:`pnmp.planning.metrics.segments_free` is smoothed
(any other is returned as it is, so smoothing never makes a failed path successful), and every segment
that smoothing puts in is tested by the same function, so a smoothed successful path is still successful.
Start and goal are kept. Three passes, each batched over all queries (one ``segments_free`` call per
round tests one or more segments of every query still at work):

1. Greedy: from the start, jump to the farthest vertex visible by a free segment, and again from there to
   the goal. The farthest one is searched by galloping, then bisecting: a round tests ``k`` candidates,
   the vertices 2, 4, ... 2^k times as far along the path (in vertices) as the farthest one known visible
   (or, once a blocked one is known after that, ``k`` spread between the two). The candidates are tested
   at 16 times the check's step first and only the farthest one free there at the check's step: free, it
   becomes the farthest visible and the candidate after it the nearest blocked; else it is the nearest
   blocked. Lines of sight in a cluttered scene are short, so the tests stay near the current vertex (a
   test costs the segment's length), and a vertex visible past a blocked one is found when it is a
   candidate.
2. Random shortcuts: two random points of the path (uniform in arc length, anywhere on its segments, not
   only at vertices); where the straight segment between them is free and shorter than the sub-path it
   replaces, it replaces it. The two pieces of the segments it leaves from and joins become segments of
   their own, so they are tested too. One try per query and round, for at most ``max_rounds`` rounds.
3. Greedy again over the (now few) vertices: it drops the vertices that the random shortcuts left on a
   straight line, and any other shortcut between vertices.

Every pass stops at the time budget: ``time_budget_s`` per smoothed query, so a batch of Q paths gets Q
times it; the path reached so far is kept (its remaining original segments are free). The budget is
checked once per round, so it can be overrun by one round's segment test. The first test of which paths
are free (about what the success check of the paths costs) is not in the budget but is in the time
reported; a caller that has just judged the paths passes their success as ``valid`` instead (the check
tests the same points by the same exact clearance).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from pydantic import Field

from pnmp.schema import Seed, Strict
from pnmp.planning.metrics import segments_free
from pnmp.scenes import Scene


class SmoothingSpec(Strict):
    """Shortcut smoothing of a learned planner's successful paths (``pnmp.planning.smoothing``): a greedy
    pass to the farthest visible vertex, then random shortcuts between points on the path, each one a
    straight segment that passes the success check's own segment test. A failed path is left as it is."""

    enabled: bool = True
    time_budget_s: float = Field(0.05, gt=0)   # seconds per query (a batch of Q queries gets Q times this)
    max_rounds: int = Field(100, ge=0)         # random-shortcut rounds at most (one try per query and round)
    seed: Seed = 0                             # of the random shortcuts


@dataclass
class Smoothed:
    paths: list[np.ndarray | None]   # the smoothed paths; a path that was not smoothed is the one given
    smoothed: np.ndarray             # (Q,) bool: whether the path was smoothed (all its segments free)
    seconds: float                   # wall time of the whole batch


def free_paths(scene: Scene, paths: list[np.ndarray | None], env: np.ndarray) -> np.ndarray:
    """Whether every segment of each path is free by ``segments_free`` (False for None or a single
    point that is not free), tested in one batch."""
    ok = np.zeros(len(paths), bool)
    idx = [i for i, p in enumerate(paths) if p is not None and len(p)]
    if not idx:
        return ok
    a = np.concatenate([paths[i][:-1] if len(paths[i]) > 1 else paths[i] for i in idx])
    b = np.concatenate([paths[i][1:] if len(paths[i]) > 1 else paths[i] for i in idx])
    owner = np.repeat(np.arange(len(idx)), [max(1, len(paths[i]) - 1) for i in idx])
    free = segments_free(scene, env[np.asarray(idx)][owner], a, b)
    ok[idx] = np.bincount(owner, weights=~free, minlength=len(idx)) == 0
    return ok


def _coarse_free(scene: Scene, env: np.ndarray, a: np.ndarray, b: np.ndarray, coarse: int = 16) -> np.ndarray:
    """Whether each segment is free at ``coarse`` times the check's step: blocked here is blocked by
    ``segments_free`` (whose first pass this is), free here is only a candidate."""
    seg = b - a
    n = np.maximum(1, np.ceil(np.linalg.norm(seg, ord=scene.path_norm, axis=1) / (coarse * scene.path_resolution))).astype(int) + 1
    owner = np.repeat(np.arange(len(a)), n)
    t = (np.arange(len(owner)) - (np.cumsum(n) - n)[owner]) / (n[owner] - 1)
    pts = a[owner] + t[:, None] * seg[owner]
    ok = np.empty(len(pts), bool)
    for e in np.unique(env):
        sel = env[owner] == e
        ok[sel] = scene.is_free(int(e), pts[sel])
    return np.bincount(owner, weights=~ok, minlength=len(a)) == 0


def _greedy(scene: Scene, paths: dict[int, np.ndarray], env: np.ndarray, deadline: float,
            k: int = 7) -> dict[int, np.ndarray]:
    """Pass 1 (and 3) on ``paths`` (query -> free path): each start jumps to its farthest visible vertex."""
    state = {q: [0, 1, None, [0]] for q, p in paths.items() if len(p) > 2}   # cur, lo (free), hi (blocked), kept
    out = {q: p for q, p in paths.items() if q not in state}
    factors = 2 ** np.arange(1, k + 1)

    def advance(q: int) -> bool:
        """Jump while the search from the current vertex is over; True when the query reached its goal."""
        s, last = state[q], len(paths[q]) - 1
        while s[1] == last or s[2] == s[1] + 1:
            s[0] = s[1]
            s[3].append(s[0])
            if s[0] == last:
                return True
            s[1], s[2] = s[0] + 1, None
        return False

    while state:
        if time.perf_counter() > deadline:
            break
        queries, cands = [], []
        for q, (cur, lo, hi, _) in state.items():
            if hi is None:   # galloping: 2, 4, 8, ... times as far (in vertices) as the farthest visible one
                c = np.unique(np.minimum(cur + (lo - cur) * factors, len(paths[q]) - 1))
            else:            # between the farthest visible and the nearest blocked one after it
                c = np.unique(np.round(np.linspace(lo + 1, hi - 1, min(k, hi - lo - 1))).astype(int))
            queries.append(q)
            cands.append(c)
        owner = np.repeat(queries, [len(c) for c in cands])
        cand = np.concatenate(cands)
        a = np.stack([paths[q][state[q][0]] for q in owner])
        b = np.stack([paths[q][c] for q, c in zip(owner, cand)])
        coarse = np.split(_coarse_free(scene, env[owner], a, b), np.cumsum([len(c) for c in cands])[:-1])
        far = [int(np.flatnonzero(f)[-1]) if f.any() else -1 for f in coarse]   # farthest coarse-free candidate
        tried = [i for i, j in enumerate(far) if j >= 0]
        fine = np.zeros(len(queries), bool)
        if tried:   # only the farthest coarse-free candidate of each query is tested at the check's step
            ends = [paths[queries[i]][cands[i][far[i]]] for i in tried]
            starts = [paths[queries[i]][state[queries[i]][0]] for i in tried]
            fine[tried] = segments_free(scene, env[np.array(queries)[tried]], np.stack(starts), np.stack(ends))
        for q, c, f, j, ok in zip(queries, cands, coarse, far, fine):
            s = state[q]
            if ok:         # visible; the candidates after it are coarse-blocked
                s[1] = int(c[j])
                if j + 1 < len(c):
                    s[2] = int(c[j + 1])
            else:          # the nearest candidate known blocked bounds the search
                s[2] = int(c[j]) if j >= 0 and f[: j].all() else int(c[np.flatnonzero(~f)[0]])
            if advance(q):
                out[q] = paths[q][state.pop(q)[3]]
    for q, (cur, _, _, kept) in state.items():   # out of time: the rest of the path as it was
        out[q] = np.concatenate([paths[q][kept], paths[q][cur + 1 :]])
    return out


def _random_shortcuts(scene: Scene, paths: dict[int, np.ndarray], env: np.ndarray, deadline: float,
                      rounds: int, rng: np.random.Generator) -> dict[int, np.ndarray]:
    """Pass 2: per round and query, one straight segment between two random points of the path."""
    paths = dict(paths)
    cum = {q: np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(p, axis=0), axis=1))]) for q, p in paths.items()}
    for _ in range(rounds):
        if time.perf_counter() > deadline:
            break
        tries, open_ = [], [q for q, p in paths.items() if len(p) > 2 and cum[q][-1] > 0]
        if not open_:
            break
        for q in open_:
            p = paths[q]
            s = np.sort(rng.uniform(0, cum[q][-1], 2))
            k = np.clip(np.searchsorted(cum[q], s, side="right") - 1, 0, len(p) - 2)
            if k[0] == k[1]:
                continue
            t = (s - cum[q][k]) / np.maximum(cum[q][k + 1] - cum[q][k], 1e-300)
            ends = p[k] + t[:, None] * (p[k + 1] - p[k])
            tries.append((q, k, ends, s))
        if not tries:   # every try fell on a single segment
            continue
        # the shortcut and the two pieces of the segments it leaves from and joins: a piece of a free segment
        # is not free by the discrete test as such (its tested points are others)
        a = np.stack([x for q, k, ends, _ in tries for x in (ends[0], paths[q][k[0]], ends[1])])
        b = np.stack([x for q, k, ends, _ in tries for x in (ends[1], ends[0], paths[q][k[1] + 1])])
        free = segments_free(scene, np.repeat(env[np.array([t[0] for t in tries])], 3), a, b).reshape(-1, 3).all(1)
        for (q, k, ends, s), f in zip(tries, free):
            if not f or np.linalg.norm(ends[1] - ends[0]) >= (s[1] - s[0]) * (1 - 1e-9):
                continue
            p = paths[q]
            mid = [x for x, v in ((ends[0], p[k[0]]), (ends[1], p[k[1] + 1])) if np.linalg.norm(x - v) > 1e-12]
            paths[q] = np.concatenate([p[: k[0] + 1], *([np.stack(mid)] if mid else []), p[k[1] + 1 :]])
            cum[q] = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(paths[q], axis=0), axis=1))])
    return paths


def shortcut(scene: Scene, paths: list[np.ndarray | None], env: np.ndarray, spec: SmoothingSpec,
             valid: np.ndarray | None = None) -> Smoothed:
    """Smooth every path whose segments are all free (``valid``, tested here when not given) within
    ``spec.time_budget_s`` per smoothed query and ``spec.max_rounds`` random-shortcut rounds; the others,
    and None, are returned as they are. ``seconds`` includes the test of ``valid``."""
    t0 = time.perf_counter()
    env = np.asarray(env)
    valid = free_paths(scene, paths, env) if valid is None else np.asarray(valid, bool)
    todo = {i: np.asarray(paths[i], np.float64) for i in np.flatnonzero(valid)}
    deadline = time.perf_counter() + spec.time_budget_s * max(1, len(todo))
    rng = np.random.default_rng(spec.seed)
    todo = _greedy(scene, todo, env, deadline)
    todo = _random_shortcuts(scene, todo, env, deadline, spec.max_rounds, rng)
    todo = _greedy(scene, todo, env, deadline)
    out = [todo.get(i, p) for i, p in enumerate(paths)]
    return Smoothed(out, valid, time.perf_counter() - t0)
