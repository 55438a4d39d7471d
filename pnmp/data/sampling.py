"""Seeded sampling of training pairs and of held-out planning queries.

Every sampler here draws candidates and keeps those that qualify, and gives up with a one-line error
(what it found, after how many candidates, and what to change) once :data:`MIN_CANDIDATES` candidates kept
less than :data:`MIN_ACCEPTANCE` of them: a band, a free space or a clearance that no point reaches ends in
an error, not a hang. A sampler of n points so draws at most max(MIN_CANDIDATES, n / MIN_ACCEPTANCE)
candidates (past that, fewer than n kept is a share below MIN_ACCEPTANCE).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from pnmp.errors import PnmpError
from pnmp.scenes import Scene

MIN_CANDIDATES = 1_000_000   # drawn before a sampler judges its acceptance rate
MIN_ACCEPTANCE = 1e-3        # the least share of candidates that must qualify


@dataclass
class Tally:
    """Candidates drawn and kept by one sampler of ``wanted`` points (``what``, for the error)."""

    wanted: int
    what: str
    drawn: int = 0
    kept: int = 0
    rounds: int = 0

    def add(self, drawn: int, kept: int, hint: Callable[[], str]) -> None:
        """Count a round; a one-line error ending in ``hint()`` when the sampler should give up."""
        self.drawn, self.kept, self.rounds = self.drawn + drawn, self.kept + kept, self.rounds + 1
        rare = self.drawn >= MIN_CANDIDATES and self.kept < MIN_ACCEPTANCE * self.drawn
        if self.kept < self.wanted and rare:
            raise PnmpError(f"{self.what}: found {self.kept} of {self.wanted} after {self.drawn:,} candidates "
                            f"in {self.rounds} rounds: {hint()}")


def _uniform(rng: np.random.Generator, n: int, dim: int) -> np.ndarray:
    return rng.uniform(-0.5, 0.5, size=(n, dim))


def _band_hint(d: np.ndarray, scene: Scene) -> str:
    """Where the last candidates fell against the band, and what to change."""
    shares = {"in collision": d <= 0, "closer than d_min": (d > 0) & (d <= scene.d_min), "farther than d_max": d >= scene.d_max}
    seen = ", ".join(f"{100 * np.mean(v):.0f}% {k}" for k, v in shares.items())
    if np.all(shares["farther than d_max"]):
        advice = ("no obstacle comes within d_max of the free space (none at all?): set data.band_fraction=0 to "
                  "draw starts anywhere, or raise the scene's d_max")
    elif np.all(shares["in collision"]):
        advice = "the obstacles fill the workspace: leave free space"
    else:
        advice = "widen the band (the scene's d_min and d_max) or lower data.band_fraction"
    return f"{seen}; {advice}"


def sample_starts(scene: Scene, env: int, n: int, rng: np.random.Generator,
                  band_fraction: float = 1.0, batch: int = 200_000) -> np.ndarray:
    """Starts uniform in the workspace, kept when d_min < d(q) < d_max (a ``1 - band_fraction`` share is
    kept anywhere, for scenes whose free space is far from every obstacle)."""
    n_band = int(round(n * band_fraction))
    tally = Tally(n_band, f"{scene.source}: environment {env}: starts in the band {scene.d_min:g} < d < {scene.d_max:g}")
    kept: list[np.ndarray] = []
    while tally.kept < n_band:
        cand = _uniform(rng, batch, scene.dim)
        d = scene.envs[env].signed_distance(cand)
        kept.append(cand[(d > scene.d_min) & (d < scene.d_max)])
        tally.add(batch, len(kept[-1]), lambda: _band_hint(d, scene))
    band = np.concatenate(kept)[:n_band] if kept else np.zeros((0, scene.dim))
    return np.concatenate([band, _uniform(rng, n - n_band, scene.dim)])


def sample_goals(starts: np.ndarray, rng: np.random.Generator,
                 accept: Callable[[np.ndarray], np.ndarray] | None = None, what: str = "goals") -> np.ndarray:
    """Goals along a random ray from each start, at a length uniform in (0, diagonal), kept inside the box
    (and where ``accept`` holds, when given); ``what`` names them in the error when too few qualify."""
    dim = starts.shape[1]
    goals = np.empty_like(starts)
    todo = np.arange(len(starts))
    max_len = np.sqrt(dim)
    tally = Tally(len(starts), what)
    while len(todo):
        u = rng.normal(size=(len(todo), dim))
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        cand = starts[todo] + u * rng.uniform(0, max_len, size=(len(todo), 1))
        ok = np.all(np.abs(cand) <= 0.5, axis=1)
        if accept is not None:
            ok[ok] = accept(cand[ok])
        goals[todo[ok]] = cand[ok]
        tally.add(len(todo), int(ok.sum()), lambda: "lower data.goal_min_distance: too few rays from the starts end "
                                                    "that far from every obstacle")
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
    what = f"{scene.source}: environment {env}: goals" + (
        f" with d > data.goal_min_distance = {goal_min_distance:g}" if goal_min_distance is not None else "")
    return {
        "starts": starts.astype(np.float32),
        "goals": sample_goals(starts, rng, accept, what).astype(np.float32),
        "env": np.full(n, env, dtype=np.int64),
    }


def free_points(scene: Scene, env: int, n: int, seed: int, clearance: float) -> np.ndarray:
    """The first ``n`` points of environment ``env``'s stream of query ends: uniform in the workspace, kept
    where d >= clearance by the fast distance and then by the exact one (for an arm, fcl's), in draw order.
    The stream depends on (seed, env) only, so a longer draw extends a shorter one."""
    rng = np.random.default_rng([seed, 1_000_003, env])
    pts: list[np.ndarray] = []
    tally = Tally(n, f"{scene.source}: environment {env}: query ends with clearance >= {clearance:g}")
    while tally.kept < n:
        cand = _uniform(rng, 10_000, scene.dim)
        cand = cand[scene.envs[env].signed_distance(cand) >= clearance]
        pts.append(cand[scene.clearance(env, cand) >= clearance])
        tally.add(10_000, len(pts[-1]), lambda: "lower evaluate.clearance (default: the scene's d_max) or leave more free space")
    return np.concatenate(pts)[:n]


def candidate_queries(scene: Scene, env: int, n: int, n_candidates: int, seed: int,
                      clearance: float) -> tuple[np.ndarray, np.ndarray]:
    """``n_candidates`` >= ``n`` held-out queries of environment ``env`` in draw order, (starts, goals): with
    p the env's :func:`free_points`, the first n are (p_i, p_{n+i}), those :func:`sample_queries` gives, and
    candidate n + j is (p_{2n+2j}, p_{2n+2j+1})."""
    p = free_points(scene, env, 2 * n_candidates, seed, clearance)
    return np.concatenate([p[:n], p[2 * n :: 2]]), np.concatenate([p[n : 2 * n], p[2 * n + 1 :: 2]])


def sample_queries(scene: Scene, n_per_env: int, seed: int, clearance: float) -> dict[str, np.ndarray]:
    """Held-out planning queries, ``n_per_env`` per environment: both ends from :func:`free_points`
    (clearance, nothing about connectivity; ``pnmp.planning.feasible`` keeps the connected ones)."""
    parts = [candidate_queries(scene, e, n_per_env, n_per_env, seed, clearance) for e in range(len(scene.envs))]
    return {"starts": np.concatenate([s for s, _ in parts]), "goals": np.concatenate([g for _, g in parts]),
            "env": np.repeat(np.arange(len(scene.envs), dtype=np.int64), n_per_env)}
