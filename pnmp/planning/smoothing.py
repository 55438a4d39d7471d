"""Shortcut smoothing of planned paths, batched over queries, by the success check's own segment test.

Only a path all of whose segments are free by :func:`pnmp.planning.metrics.segments_free` is smoothed
(any other is returned as it is, so smoothing never makes a failed path successful), and every segment
that smoothing puts in is tested by the same function, so a smoothed successful path is still successful.
Start and goal are kept. Three passes, each batched over all queries (one ``segments_free`` call per
round tests one or more segments of every query still at work):

1. Greedy: from the start, jump to the farthest vertex visible by a free segment, and again from there to
   the goal. The farthest one is searched by a k-ary search over the vertices after the current one
   (``k`` candidates per round, the last vertex always among them; the farthest free candidate becomes the
   new lower bound, the next candidate after it the new upper bound), so a path of n vertices costs about
   log_k(n) rounds per jump, and a vertex seen past a blocked one is found when it is a candidate.
2. Random shortcuts: two random points of the path (uniform in arc length, anywhere on its segments, not
   only at vertices); where the straight segment between them is free and shorter than the sub-path it
   replaces, it replaces it. One try per query and round, for at most ``max_rounds`` rounds.
3. Greedy again over the (now few) vertices: it drops the vertices that the random shortcuts left on a
   straight line, and any other shortcut between vertices.

Every pass stops at the time budget: ``time_budget_s`` per smoothed query, so a batch of Q paths gets Q
times it; the path reached so far is kept (its remaining original segments are free). The budget is
checked once per round, so it can be overrun by one round's segment test. The first test of which paths
are free (about what the success check of the paths costs) is not in the budget; a caller that knows
which paths are free can pass ``valid`` instead.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from pnmp.config import SmoothingSpec
from pnmp.planning.metrics import segments_free
from pnmp.scenes import Scene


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


def _greedy(scene: Scene, paths: dict[int, np.ndarray], env: np.ndarray, deadline: float,
            k: int = 8) -> dict[int, np.ndarray]:
    """Pass 1 (and 3) on ``paths`` (query -> free path): each start jumps to its farthest visible vertex."""
    state = {q: [0, 1, len(p) - 1, [0]] for q, p in paths.items() if len(p) > 2}   # cur, best, hi, kept
    out = {q: p for q, p in paths.items() if q not in state}

    def advance(q: int) -> bool:
        """Jump while the search from the current vertex is over; True when the query reached its goal."""
        s = state[q]
        while s[1] == s[2]:
            s[0] = s[1]
            s[3].append(s[0])
            if s[0] == len(paths[q]) - 1:
                return True
            s[1], s[2] = s[0] + 1, len(paths[q]) - 1
        return False

    while state:
        if time.perf_counter() > deadline:
            break
        queries, cands = [], []
        for q, (cur, best, hi, _) in state.items():
            c = np.unique(np.round(np.linspace(best + 1, hi, min(k, hi - best))).astype(int))
            queries.append(np.full(len(c), q))
            cands.append(c)
        owner, cand = np.concatenate(queries), np.concatenate(cands)
        cur = np.array([state[q][0] for q in owner])
        a = np.stack([paths[q][c] for q, c in zip(owner, cur)])
        b = np.stack([paths[q][c] for q, c in zip(owner, cand)])
        free = segments_free(scene, env[owner], a, b)
        for q, c, f in zip(queries, cands, np.split(free, np.cumsum([len(c) for c in cands])[:-1])):
            s = state[q[0]]
            if f.any():
                last = int(np.flatnonzero(f)[-1])
                s[1] = int(c[last])
                if last + 1 < len(c):
                    s[2] = int(c[last + 1]) - 1
            else:
                s[2] = int(c[0]) - 1
            if advance(q[0]):
                out[q[0]] = paths[q[0]][state.pop(q[0])[3]]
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
        a = np.stack([t[2][0] for t in tries])
        b = np.stack([t[2][1] for t in tries])
        free = segments_free(scene, env[np.array([t[0] for t in tries])], a, b)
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
    and None, are returned as they are."""
    t0 = time.perf_counter()
    env = np.asarray(env)
    valid = free_paths(scene, paths, env) if valid is None else np.asarray(valid, bool)
    todo = {i: np.asarray(paths[i], np.float64) for i in np.flatnonzero(valid)}
    deadline = t0 + spec.time_budget_s * max(1, len(todo))
    rng = np.random.default_rng(spec.seed)
    todo = _greedy(scene, todo, env, deadline)
    todo = _random_shortcuts(scene, todo, env, deadline, spec.max_rounds, rng)
    todo = _greedy(scene, todo, env, deadline)
    out = [todo.get(i, p) for i, p in enumerate(paths)]
    return Smoothed(out, valid, time.perf_counter() - t0)
