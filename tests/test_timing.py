"""The timing of joint paths: every written point within every joint's velocity and acceleration limit, on
the polyline, at rest at both ends and at every corner, no joint moving more than a step between points,
each segment in the least time its limits allow; the limits read from a MoveIt joint_limits.yaml, the
URDF and the scene."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pnmp.errors import PnmpError
from pnmp.planning.timing import Limits, timed_polyline

STEP = 0.01


def _paths(n: int = 6) -> list[tuple[np.ndarray, Limits]]:
    """Seeded joint paths of 2 to 9 corners in 2 to 6 joints, with limits that differ per joint."""
    rng = np.random.default_rng(7)
    out = []
    for _ in range(n):
        dof, corners = rng.integers(2, 7), rng.integers(2, 10)
        theta = np.cumsum(rng.uniform(-0.6, 0.6, (corners, dof)), axis=0)
        out.append((theta, Limits(rng.uniform(0.3, 3.0, dof), rng.uniform(0.5, 8.0, dof))))
    return out


def _distance_to_polyline(points: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """Each point's Euclidean distance to the nearest segment of ``theta``."""
    best = np.full(len(points), np.inf)
    for a, b in zip(theta[:-1], theta[1:]):
        d = b - a
        u = np.clip((points - a) @ d / max(d @ d, 1e-300), 0, 1)
        best = np.minimum(best, np.linalg.norm(points - (a + u[:, None] * d), axis=1))
    return best


def _least_time(length: float, top: float, rate: float) -> float:
    """Rest to rest over ``length`` at speed <= top and acceleration <= rate: bang-coast-bang."""
    return length / top + top / rate if length >= top ** 2 / rate else 2 * math.sqrt(length / rate)


@pytest.mark.parametrize("k", range(6))
def test_every_point_keeps_every_limit_on_the_polyline_and_stops_at_its_corners(k):
    theta, limits = _paths()[k]
    timed = timed_polyline(theta, limits, STEP)
    assert timed.excess(limits) <= 1 + 1e-9
    assert timed.times[0] == 0 and np.all(np.diff(timed.times) > 0)
    assert np.abs(np.diff(timed.positions, axis=0)).max() <= STEP * (1 + 1e-9)
    assert _distance_to_polyline(timed.positions, theta).max() < 1e-9
    corners = [int(np.flatnonzero(np.all(np.isclose(timed.positions, q, atol=1e-12), axis=1))[-1]) for q in theta]
    assert corners == sorted(corners) and corners[-1] == len(timed.times) - 1   # every corner, in order
    np.testing.assert_array_equal(timed.velocities[corners], 0)
    # each segment in the least time its tightest joints allow
    expected = sum(_least_time(1.0, np.min(limits.velocity / np.abs(b - a)), np.min(limits.acceleration / np.abs(b - a)))
                   for a, b in zip(theta[:-1], theta[1:]))
    assert timed.times[-1] == pytest.approx(expected, rel=1e-12)


def test_one_joint_may_limit_the_speed_and_another_the_acceleration():
    """d = (2, 0.5): joint 1 caps du/dt at 0.1 / 0.5 = 0.2, joint 0 caps d2u/dt2 at 2 / 2 = 1: 0.2 s up,
    4.8 s at 0.2, 0.2 s down; 0.05 rad at speed 0.5 and acceleration 4 is a triangle, 2 sqrt(0.05 / 4)."""
    timed = timed_polyline(np.array([[0.0, 0.0], [2.0, 0.5]]), Limits(np.array([1.0, 0.1]), np.array([2.0, 10.0])), STEP)
    assert timed.times[-1] == pytest.approx(5.2)
    assert np.abs(timed.velocities[:, 1]).max() == pytest.approx(0.1) and np.abs(timed.accelerations[:, 0]).max() == 2.0
    triangle = timed_polyline(np.array([[0.0], [0.05]]), Limits(np.array([0.5]), np.array([4.0])), STEP)
    assert triangle.times[-1] == pytest.approx(2 * math.sqrt(0.05 / 4)) and triangle.velocities.max() < 0.5


def test_the_velocities_are_the_positions_derivatives():
    theta, limits = _paths()[1]
    timed = timed_polyline(theta, limits, STEP)
    mean = (timed.velocities[1:] + timed.velocities[:-1]) / 2   # exact on each interval of constant acceleration
    np.testing.assert_allclose(np.diff(timed.positions, axis=0), mean * np.diff(timed.times)[:, None], atol=1e-5)


def test_joint_limits_come_from_the_moveit_file_then_the_urdf_then_the_scene(tmp_path):
    from pnmp.robots.joint_limits import planned_limits, read_joint_limits
    from pnmp.robots.urdf import Joint

    joints = {n: Joint(n, "revolute", "a", "b", None, v) for n, v in (("j1", 2.0), ("j2", None), ("j3", 3.0))}
    path = tmp_path / "joint_limits.yaml"
    path.write_text("joint_limits:\n"
                    "  j1: {has_velocity_limits: true, max_velocity: 1.5, has_acceleration_limits: true, max_acceleration: 5}\n"
                    "  j2: {has_velocity_limits: false, max_velocity: 9, has_acceleration_limits: false}\n")
    velocity, acceleration = planned_limits(["j1", "j2", "j3"], joints, read_joint_limits(path, joints), 0.7, 1.1)
    assert velocity.tolist() == [1.5, 0.7, 3.0] and acceleration.tolist() == [5.0, 1.1, 1.1]
    for text, needle in (("joint_limits:\n  j9: {}\n", "joint_limits.j9: the URDF has no such joint"),
                         ("joint_limits:\n  j1: {has_velocity_limits: true, max_velocity: -1}\n",
                          "joint_limits.j1.max_velocity: expected a finite number > 0, got -1"),
                         ("joint_limits: [j1]\n", "joint_limits: expected a mapping")):
        path.write_text(text)
        with pytest.raises(PnmpError, match=needle):
            read_joint_limits(path, joints)
