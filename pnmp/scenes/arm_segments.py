"""The success check's segment test for an arm, by conservative advancement in its joint space.

A segment a -> b passes the check when each of its points x_k = a + t_k (b - a), t_k = k / (n - 1),
n = ceil(|b - a|_inf / resolution) + 1, is free by ``ArmEnvironment.is_free``. Where the covering balls prove
x_k free, every ball k has a gap g_k = sdf~(c_k) - r_k > proof_margin to the scene and every covering ball
pair of non-adjacent links a gap h = |c_i - c_j| - r_i - r_j > proof_margin (``ArmBalls.ball_gaps``). Moving
to t_k + dt moves ball k by at most |dt| W_k . |b - a| and a pair's distance by at most |dt| W_ij . |b - a|
(``pnmp.robots.motion_bound``, from the chain), and the scene's signed distance is 1-Lipschitz, so every
point with

    |dt| <= r = min(min_k (g_k - proof_margin) / (W_k . |b - a|), min_ij (h_ij - proof_margin) / (W_ij . |b - a|))

keeps every gap above proof_margin: it is free, as fcl would find, and needs no test. Points that the
balls do not prove are decided by fcl, as ``is_free`` does (a radius of 0).

Two rounds, each one batched pass over every segment (a pass's fixed cost is that of tens of
configurations; docs/results.md, "The arm's query with smoothing"): the first tests every ``spacing``-th
check point and the last (a blocked segment is usually found here), the second every check point that no
tested neighbour certifies.
The verdicts are those of testing every check point.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pnmp.geometry.link_spheres import ArmBalls
from pnmp.robots.arm import SerialArm
from pnmp.robots.motion_bound import pair_speeds, point_speeds


@dataclass(frozen=True)
class BallSpeeds:
    """How fast the covering balls and their pairs can move: metres per unit of |dx| in each normalised
    joint (``pnmp.robots.motion_bound``)."""

    balls: np.ndarray   # (S, dof) float32, W_k of each covering ball's centre
    pairs: np.ndarray   # (R, dof) float32, W_ij of each covering ball pair of non-adjacent links (ArmBalls.cover_a/b)

    @classmethod
    def of(cls, arm: SerialArm, balls: ArmBalls) -> BallSpeeds:
        links = [balls.links[i] for i in balls.owner.tolist()]
        centers = balls.centers.double().numpy()
        kin = arm.kinematics
        pairs = pair_speeds(kin, links, centers, arm.lower, arm.upper, balls.cover_a.numpy(), balls.cover_b.numpy())
        return cls(point_speeds(kin, links, centers, arm.lower, arm.upper).astype(np.float32), pairs.astype(np.float32))


def _test(env, x: np.ndarray, direction: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Whether each configuration x (N, dof) is free (``is_free``'s verdict) and the certified radius r
    (module docstring) along its segment's ``direction`` |b - a| (N, dof), in units of t; 0 where the
    balls do not prove the configuration."""
    margin = env.proof_margin
    free, radius = np.empty(len(x), bool), np.empty(len(x))
    for i in range(0, len(x), env.check_chunk):
        part = slice(i, i + env.check_chunk)
        exact, balls, pairs = env.ball_gaps(x[part])
        free[part], proven = env.decide(exact, balls, pairs)
        step = direction[part].T.astype(np.float32)
        with np.errstate(divide="ignore"):   # a ball (pair) the segment's joints do not move: +inf
            reach = np.minimum(((balls - margin) / (env.speeds.balls @ step)).min(0),
                               ((pairs - margin) / (env.speeds.pairs @ step)).min(0))
        radius[part] = np.where(proven, reach, 0.0)
    return free, radius


class Verdicts:
    """The verdicts of the segments tested while open (``pnmp.planning.metrics.remembering``), by their
    ends' float64 bytes, the resolution and the bound (the verdict is a function of these): one query's
    smoothing first tests the path that its planner's joins have just tested. Closed, nothing is kept."""

    def __init__(self):
        self.known: dict[bytes, bool] | None = None

    def open(self) -> None:
        self.known = {}

    def close(self) -> None:
        self.known = None


def segments_free(env, a: np.ndarray, b: np.ndarray, resolution: float, bound: float) -> np.ndarray:
    """Whether every check point of each segment a_i -> b_i (module docstring) is free in the arm's
    environment ``env`` (an ``ArmEnvironment``; the segments in ``env.verdicts``, while open, are not tested
    again); both ends within ``bound`` of 0 in every joint put the whole segment in the workspace (it is
    convex)."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    known = env.verdicts.known
    if known is None:
        return _walk(env, a, b, resolution, bound)
    tail = np.array([resolution, bound]).tobytes()
    keys = [x.tobytes() + y.tobytes() + tail for x, y in zip(a, b)]
    new = [i for i, key in enumerate(keys) if key not in known]
    if new:
        known.update(zip([keys[i] for i in new], _walk(env, a[new], b[new], resolution, bound).tolist()))
    return np.array([known[key] for key in keys], bool)


def _walk(env, a: np.ndarray, b: np.ndarray, resolution: float, bound: float, spacing: int = 16) -> np.ndarray:
    """:func:`segments_free` of segments not tested before: the two rounds of the module docstring."""
    seg = b - a
    n = np.maximum(1, np.ceil(np.abs(seg).max(1, initial=0) / resolution)).astype(int) + 1
    free = (np.abs(a) <= bound).all(1) & (np.abs(b) <= bound).all(1)
    direction = np.abs(seg)

    def test(owner: np.ndarray, k: np.ndarray) -> np.ndarray:
        """Test check point k of each segment ``owner``; mark blocked segments; the certified radius in
        check points (-1 where blocked)."""
        ok, r = _test(env, a[owner] + (k / (n[owner] - 1))[:, None] * seg[owner], direction[owner])
        free[owner[~ok]] = False
        return np.where(ok, np.floor(np.minimum(r * (n[owner] - 1), n[owner])), -1).astype(int)

    # round 1: every spacing-th check point and the last of each segment
    todo = np.flatnonzero(free)
    counts = -(-(n[todo] - 1) // spacing) + 1
    owner = np.repeat(todo, counts)
    k = np.minimum((np.arange(len(owner)) - np.repeat(np.cumsum(counts) - counts, counts)) * spacing, n[owner] - 1)
    reach = test(owner, k)
    # round 2: the check points that no tested neighbour certifies, between consecutive tested ones
    inner = np.flatnonzero((owner[1:] == owner[:-1]) & free[owner[1:]])
    lo, hi = k[inner] + reach[inner] + 1, k[inner + 1] - reach[inner + 1] - 1
    runs = np.maximum(hi - lo + 1, 0)
    if runs.sum():
        rest = np.repeat(owner[inner], runs)
        test(rest, np.repeat(lo, runs) + np.arange(runs.sum()) - np.repeat(np.cumsum(runs) - runs, runs))
    return free
