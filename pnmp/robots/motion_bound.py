"""How far points fixed to an arm's links can move for a change of its normalised joints, from the chain alone.

A revolute chain joint J turning by dtheta_J moves a point p beyond it along an arc about its axis, by at
most |dtheta_J| dist(p, axis_J) <= |dtheta_J| lever_J(p), where the axis passes through the origin t_f of the
frame f that J moves (``pnmp.robots.kinematics``: t_f = t_parent + R_parent b_f, R_f = R_parent A_f Rot(a, theta))
and, by the triangle inequality over the frames g from f to p's link l (rotations keep lengths),

    |p - t_f| <= sum_g (|b_g| + max |theta_g| for a prismatic g) + |c|      (c: p in l's frame),

whatever the configuration. A prismatic joint moves the points beyond it by |dtheta_J| (lever 1); joints
not above l do not move p; the base pose moves nothing. Along a straight segment of joint values the speeds
add up, so with theta_all = A theta + b (mimic joints) and theta_i = lo_i + (x_i + 0.5) span_i,

    |p(x + dx) - p(x)| <= sum_i |dx_i| W_i(p),   W_i(p) = span_i sum_J |A_Ji| lever_J(p).

Two points on two links move apart by at most the sum of both sides' bounds over the joints above exactly
one of the two links: the joints above both move them together, which keeps their distance.
"""

from __future__ import annotations

import numpy as np

from pnmp.robots.kinematics import ChainKinematics


def _levers(kin: ChainKinematics, link: str, point: np.ndarray, travel: np.ndarray) -> np.ndarray:
    """lever_J of a point (link frame) of ``link``, (J,): 0 for a joint not above the link, 1 for a
    prismatic one, else the bound on the point's distance from the joint's axis (module docstring)."""
    offsets = kin.offsets.numpy()
    lever = np.zeros(kin.spread.shape[0])
    reach = float(np.linalg.norm(point))
    f = kin.frames[link]
    while f >= 0:   # up the chain from the link: reach is |p - t_f| bounded, before frame f's own offset
        j = kin.joint[f]
        if j >= 0:
            lever[j] += 1.0 if kin.prismatic[f] else reach
        reach += float(np.linalg.norm(offsets[f])) + (float(travel[j]) if j >= 0 and kin.prismatic[f] else 0.0)
        f = kin.parents[f]
    return lever


def _above(kin: ChainKinematics, link: str) -> np.ndarray:
    """Whether each chain joint moves ``link``, (J,) bool."""
    out = np.zeros(kin.spread.shape[0], bool)
    f = kin.frames[link]
    while f >= 0:
        if kin.joint[f] >= 0:
            out[kin.joint[f]] = True
        f = kin.parents[f]
    return out


def _lever_table(kin: ChainKinematics, links: list[str], points: np.ndarray, lower: np.ndarray,
                 upper: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """lever_J of every point (K, J), and the factor (J, dof) that turns levers into W: |A_Ji| span_i."""
    spread = np.abs(kin.spread.numpy())
    span = np.asarray(upper, float) - np.asarray(lower, float)
    # the largest |theta_J| a joint reaches: |b_J| + sum_i |A_Ji| max(|lo_i|, |hi_i|)
    travel = np.abs(kin.offset.numpy()) + spread @ np.maximum(np.abs(lower), np.abs(upper))
    levers = np.stack([_levers(kin, link, p, travel) for link, p in zip(links, points)]) if len(links) else \
        np.zeros((0, len(spread)))
    return levers, spread * span


def point_speeds(kin: ChainKinematics, links: list[str], points: np.ndarray, lower: np.ndarray,
                 upper: np.ndarray) -> np.ndarray:
    """W (K, dof): |p_k(x + dx) - p_k(x)| <= W_k . |dx| for the points ``points`` (K, 3), each in the frame
    of its link ``links[k]``, with x the normalised joints of the range [lower, upper] (module docstring)."""
    levers, scale = _lever_table(kin, links, points, lower, upper)
    return levers @ scale


def pair_speeds(kin: ChainKinematics, links: list[str], points: np.ndarray, lower: np.ndarray,
                upper: np.ndarray, first: np.ndarray, second: np.ndarray) -> np.ndarray:
    """W (P, dof): | |p_i - p_j|(x + dx) - |p_i - p_j|(x) | <= W . |dx| for the point pairs (first[r],
    second[r]) of :func:`point_speeds`' points, over the joints above exactly one of the two links."""
    levers, scale = _lever_table(kin, links, points, lower, upper)
    above = {name: _above(kin, name) for name in set(links)}
    masks = np.stack([above[link] for link in links])                                       # (K, J)
    alone = masks[first] != masks[second]                                                   # (P, J)
    return ((levers[first] + levers[second]) * alone) @ scale
