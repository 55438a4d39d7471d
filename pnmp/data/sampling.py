"""Seeded sampling of training pairs and of held-out planning queries."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from pnmp.scenes import Scene


def _uniform(rng: np.random.Generator, n: int, dim: int) -> np.ndarray:
    return rng.uniform(-0.5, 0.5, size=(n, dim))


def sample_starts(scene: Scene, env: int, n: int, rng: np.random.Generator,
                  band_fraction: float = 1.0, batch: int = 200_000) -> np.ndarray:
    """Starts uniform in the workspace, kept when d_min < d(q) < d_max (a ``1 - band_fraction`` share is
    kept anywhere, for scenes whose free space is far from every obstacle)."""
    n_band = int(round(n * band_fraction))
    kept: list[np.ndarray] = []
    total = 0
    while total < n_band:
        cand = _uniform(rng, batch, scene.dim)
        d = scene.envs[env].signed_distance(cand)
        sel = cand[(d > scene.d_min) & (d < scene.d_max)]
        kept.append(sel)
        total += len(sel)
    band = np.concatenate(kept)[:n_band] if kept else np.zeros((0, scene.dim))
    return np.concatenate([band, _uniform(rng, n - n_band, scene.dim)])


def sample_goals(starts: np.ndarray, rng: np.random.Generator,
                 accept: Callable[[np.ndarray], np.ndarray] | None = None) -> np.ndarray:
    """Goals along a random ray from each start, at a length uniform in (0, diagonal), kept inside the box
    (and where ``accept`` holds, when given)."""
    dim = starts.shape[1]
    goals = np.empty_like(starts)
    todo = np.arange(len(starts))
    max_len = np.sqrt(dim)
    while len(todo):
        u = rng.normal(size=(len(todo), dim))
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        cand = starts[todo] + u * rng.uniform(0, max_len, size=(len(todo), 1))
        ok = np.all(np.abs(cand) <= 0.5, axis=1)
        if accept is not None:
            ok[ok] = accept(cand[ok])
        goals[todo[ok]] = cand[ok]
        todo = todo[~ok]
    return goals


def sample_pairs_env(scene: Scene, env: int, n: int, seed: int, band_fraction: float = 1.0,
                     batch: int = 200_000, goal_min_distance: float | None = None) -> dict[str, np.ndarray]:
    """Pairs for environment ``env``, drawn from the seed sequence (seed, env); with ``goal_min_distance``,
    only goals with d(goal) > goal_min_distance are kept (a building's solid surroundings are skipped)."""
    rng = np.random.default_rng([seed, env])
    starts = sample_starts(scene, env, n, rng, band_fraction, batch)
    accept = None
    if goal_min_distance is not None:
        def accept(q: np.ndarray) -> np.ndarray:
            return scene.envs[env].signed_distance(q) > goal_min_distance
    return {
        "starts": starts.astype(np.float32),
        "goals": sample_goals(starts, rng, accept).astype(np.float32),
        "env": np.full(n, env, dtype=np.int64),
    }


def sample_queries(scene: Scene, n_per_env: int, seed: int, clearance: float) -> dict[str, np.ndarray]:
    """Held-out planning queries: start and goal uniform in free space with d >= clearance, by the fast
    distance and then by the exact one (for an arm, fcl's)."""
    starts, goals, envs = [], [], []
    for e in range(len(scene.envs)):
        rng = np.random.default_rng([seed, 1_000_003, e])
        pts: list[np.ndarray] = []
        while sum(len(p) for p in pts) < 2 * n_per_env:
            cand = _uniform(rng, 10_000, scene.dim)
            cand = cand[scene.envs[e].signed_distance(cand) >= clearance]
            pts.append(cand[scene.clearance(e, cand) >= clearance])
        p = np.concatenate(pts)[: 2 * n_per_env]
        starts.append(p[:n_per_env])
        goals.append(p[n_per_env:])
        envs.append(np.full(n_per_env, e, dtype=np.int64))
    return {"starts": np.concatenate(starts), "goals": np.concatenate(goals), "env": np.concatenate(envs)}
