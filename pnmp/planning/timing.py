"""The time-optimal timing of a joint path (a polyline: the path the success check passed) under per-joint
velocity and acceleration limits, at rest at both ends.

A path that keeps to its polyline must stop at every corner (a change of direction at non-zero speed
needs an infinite acceleration), so its fastest timing is the fastest of each segment alone from rest to
rest. Along a segment q = a + u (b - a), u in [0, 1], the limits are du/dt <= min_j v_j / |d_j| and
d2u/dt2 <= min_j a_j / |d_j| (d = b - a), and the fastest timing is bang-coast-bang: full acceleration to
the top speed, that speed, full deceleration (a triangle where the top speed is not reached). Points are
written every dt = step / max_j v_j, so that no joint moves more than ``step`` between two of them; every
point is within every limit. A faster timing would have to leave the polyline at its corners (MoveIt's
TOTG blends them by arcs) and be checked again.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

@dataclass(frozen=True)
class Limits:
    velocity: np.ndarray       # (dof,) > 0, rad/s (m/s for a prismatic joint)
    acceleration: np.ndarray   # (dof,) > 0, rad/s^2 (m/s^2)

    def scaled(self, velocity: float, acceleration: float) -> Limits:
        return Limits(self.velocity * velocity, self.acceleration * acceleration)


@dataclass(frozen=True)
class Timed:
    times: np.ndarray           # (K,) seconds from the start
    positions: np.ndarray       # (K, dof)
    velocities: np.ndarray      # (K, dof)
    accelerations: np.ndarray   # (K, dof)

    def excess(self, limits: Limits) -> float:
        """The largest |v_j| / v_max_j and |a_j| / a_max_j over the points (<= 1: every point within)."""
        return max(float(np.max(np.abs(self.velocities) / limits.velocity, initial=0.0)),
                   float(np.max(np.abs(self.accelerations) / limits.acceleration, initial=0.0)))


def timed_polyline(theta: np.ndarray, limits: Limits, step: float) -> Timed:
    """The fastest timing of the polyline ``theta`` (K, dof) within ``limits`` (module docstring)."""
    theta = np.asarray(theta, float)
    dt = step / float(limits.velocity.max())
    parts = [(np.zeros(1), theta[:1], np.zeros((1, theta.shape[1])), np.zeros((1, theta.shape[1])))]
    start = 0.0
    for a, b in zip(theta[:-1], theta[1:]):
        d = b - a
        moving = np.abs(d) > 0
        if not moving.any():
            continue
        top = float(np.min(limits.velocity[moving] / np.abs(d[moving])))
        rate = float(np.min(limits.acceleration[moving] / np.abs(d[moving])))
        ramp = min(top / rate, math.sqrt(1 / rate))   # the time to the top speed (or to the middle)
        peak = rate * ramp
        cruise = max(0.0, (1 - peak * ramp) / peak)
        total = 2 * ramp + cruise
        t = np.linspace(0.0, total, max(2, math.ceil(total / dt) + 1))[1:]
        down = np.clip(t - ramp - cruise, 0.0, ramp)
        u = rate * np.minimum(t, ramp) ** 2 / 2 + peak * np.clip(t - ramp, 0.0, cruise) + peak * down - rate * down ** 2 / 2
        u_dot = np.where(t < ramp, rate * t, np.where(t <= ramp + cruise, peak, peak - rate * down))
        u_ddot = np.where(t < ramp, rate, np.where(t <= ramp + cruise, 0.0, -rate))
        u[-1], u_dot[-1] = 1.0, 0.0
        parts.append((start + t, a + u[:, None] * d, u_dot[:, None] * d, u_ddot[:, None] * d))
        start += total
    times, positions, velocities, accelerations = (np.concatenate(x) for x in zip(*parts))
    return Timed(times, positions, velocities, accelerations)
