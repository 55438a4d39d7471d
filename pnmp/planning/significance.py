"""How sure a success rate is: its 95 % Wilson interval, and paired tests between two methods' outcomes on
the same queries."""

from __future__ import annotations

import math

import numpy as np

Z95 = 1.959963984540054   # the standard normal's 97.5 % quantile


def wilson_interval(successes: int, n: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of a rate k / n: (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n),
    p = k / n; (NaN, NaN) for n = 0. Unlike p -+ z sqrt(p(1-p)/n), it stays inside [0, 1] and is not empty
    at p = 0 or 1 (Wilson 1927; Brown, Cai and DasGupta 2001 recommend it for small n)."""
    if n == 0:
        return math.nan, math.nan
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def intervals_overlap(a: tuple[float, float], b: tuple[float, float]) -> bool:
    """Whether two intervals (low, high) share a point."""
    return a[0] <= b[1] and b[0] <= a[1]


def mcnemar_p(a: np.ndarray, b: np.ndarray) -> float:
    """The exact two-sided McNemar p-value of two methods' per-query outcomes (Q,) bool on the same queries:
    of the n queries where they differ, b01 solved by ``a`` only; under "the methods are equally good" b01
    ~ Binomial(n, 1/2). 1.0 where they never differ."""
    a, b = np.asarray(a, bool), np.asarray(b, bool)
    if a.shape != b.shape:
        raise ValueError(f"outcomes of {len(a)} and {len(b)} queries are not paired")
    only_a, only_b = int((a & ~b).sum()), int((~a & b).sum())
    if only_a + only_b == 0:
        return 1.0
    return fair_coin_two_sided_p(only_a, only_a + only_b)


def fair_coin_two_sided_p(k: int, n: int) -> float:
    """The exact two-sided p-value of k heads in n tosses of a fair coin: min(1, 2 P(X <= min(k, n - k))),
    X ~ Binomial(n, 1/2) (symmetric, so the outcomes as unlikely as k are the two tails), summed in
    integers: sum_{i <= m} C(n, i) / 2^n."""
    tail = sum(math.comb(n, i) for i in range(min(k, n - k) + 1))
    return min(1.0, 2 * tail / 2**n)


def paired_p(a: np.ndarray, b: np.ndarray, draws: int = 20_000, seed: int = 0) -> float:
    """The two-sided p-value of "two methods are equally good" from per-query outcomes on the same queries
    (Q,): each a success (bool) or, for a method over several seeds, the share of seeds that solved the
    query. A paired sign-flip test on the differences d_i = a_i - b_i: p = P(|sum s_i d_i| >= |sum d_i|)
    over random signs s_i; for 0/1 outcomes that is McNemar's exact test (:func:`mcnemar_p`), computed
    exactly, else estimated from ``draws`` seeded sign draws."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.shape != b.shape:
        raise ValueError(f"outcomes of {len(a)} and {len(b)} queries are not paired")
    if np.isin(a, (0, 1)).all() and np.isin(b, (0, 1)).all():
        return mcnemar_p(a.astype(bool), b.astype(bool))
    d = (a - b)[a != b]
    if not len(d):
        return 1.0
    signs = np.random.default_rng(seed).choice((-1.0, 1.0), size=(draws, len(d)))
    observed = abs(d.sum())
    return float((1 + np.sum(np.abs(signs @ d) >= observed - 1e-12)) / (draws + 1))
