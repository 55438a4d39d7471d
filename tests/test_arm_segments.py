"""The arm's certified segment test: the same verdicts as testing every check point, and the bound on how
far the links' points move that it rests on, on the UR5e and on a small arm built here (revolute,
prismatic, fixed and mimic joints, a base pose)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from pnmp.robots.arm import load_arm
from pnmp.robots.motion_bound import pair_speeds, point_speeds
from pnmp.robots.robot_config import RobotSpec
from pnmp.scenes.arm_segments import segments_free
from pnmp_app.conf import load_scene

SMALL_ARM = """<robot name="small">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
  <link name="upper"><collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.05 0.05"/></geometry></collision></link>
  <link name="slider"><collision><geometry><box size="0.1 0.04 0.04"/></geometry></collision></link>
  <link name="bracket"/>
  <link name="hand"><collision><origin xyz="0 0 0.1"/><geometry><box size="0.04 0.04 0.2"/></geometry></collision></link>
  <link name="finger"><collision><geometry><box size="0.02 0.02 0.06"/></geometry></collision></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0.3 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2.5" effort="1" velocity="1"/></joint>
  <joint name="slide" type="prismatic"><parent link="upper"/><child link="slider"/>
    <origin xyz="0.3 0 0"/><axis xyz="1 0 0"/><limit lower="-0.1" upper="0.2" effort="1" velocity="1"/></joint>
  <joint name="mount" type="fixed"><parent link="slider"/><child link="bracket"/><origin xyz="0.05 0.02 0" rpy="0 0.4 0"/></joint>
  <joint name="wrist" type="revolute"><parent link="bracket"/><child link="hand"/>
    <origin xyz="0 0 0.02"/><axis xyz="0 1 0"/><limit lower="-3.14" upper="3.14" effort="1" velocity="1"/></joint>
  <joint name="grip" type="revolute"><parent link="hand"/><child link="finger"/>
    <origin xyz="0 0 0.2"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="wrist" multiplier="0.5" offset="0.1"/></joint>
</robot>
"""


@pytest.fixture(scope="module")
def scene():
    return load_scene("manipulator")


def _every_point_free(env, a: np.ndarray, b: np.ndarray, resolution: float) -> np.ndarray:
    """The verdict by definition: every check point of each segment free by fcl's collision test alone."""
    n = np.maximum(1, np.ceil(np.abs(b - a).max(1) / resolution)).astype(int) + 1
    owner = np.repeat(np.arange(len(a)), n)
    t = (np.arange(len(owner)) - (np.cumsum(n) - n)[owner]) / (n[owner] - 1)
    ok = env.exact.is_free(a[owner] + t[:, None] * (b - a)[owner])
    return np.bincount(owner, weights=~ok, minlength=len(a)) == 0


def test_the_certified_segment_test_gives_every_points_verdict(scene):
    """Free, blocked and grazing segments (a blocked one cut just before its first blocked check point)."""
    env, resolution = scene.envs[1], scene.path_resolution
    rng = np.random.default_rng(3)
    x = rng.uniform(-0.5, 0.5, (600, 6))
    starts = x[env.is_free(x)][:60]
    a = np.repeat(starts, 3, axis=0)
    b = np.clip(a + rng.normal(size=a.shape) * np.tile([0.02, 0.08, 0.3], len(starts))[:, None], -0.5, 0.5)
    truth = _every_point_free(env, a, b, resolution)
    assert 0.2 < truth.mean() < 0.8   # both verdicts are tried
    blocked = np.flatnonzero(~truth)[:30]
    cut = np.empty(len(blocked))
    for j, i in enumerate(blocked):   # the first blocked check point, then a segment ending just before it
        n = int(max(1, np.ceil(np.abs(b[i] - a[i]).max() / resolution))) + 1
        first = np.flatnonzero(~env.exact.is_free(a[i] + np.linspace(0, 1, n)[:, None] * (b[i] - a[i])))[0]
        cut[j] = max(first - 0.5, 0.0) / (n - 1)
    a = np.vstack([a, a[blocked]])
    b = np.vstack([b, a[len(b):] + cut[:, None] * (b[blocked] - a[blocked])])
    truth = _every_point_free(env, a, b, resolution)
    np.testing.assert_array_equal(segments_free(env, a, b, resolution, 0.5 + 1e-9), truth)
    outside = b[:5].copy()
    outside[:, 0] = 0.6   # an end outside the workspace blocks the segment
    assert not segments_free(env, a[:5], outside, resolution, 0.5 + 1e-9).any()


def _moved(arm, links: list[str], points: torch.Tensor, x: np.ndarray, dx: np.ndarray) -> np.ndarray:
    """World positions (2, K, N, 3) of the link-frame points at x and x + dx (N, dof)."""
    out = []
    for q in (x, x + dx):
        rotations, translations = arm.kinematics.poses(arm.joints(torch.as_tensor(q)), arm.links)
        pose = {link: (r, t) for link, r, t in zip(arm.links, rotations, translations)}
        out.append(torch.stack([torch.einsum("k,kin->ni", p, pose[link][0]) + pose[link][1].T
                                for link, p in zip(links, points)]))
    return torch.stack(out).numpy()


@pytest.mark.parametrize("robot", ["small", "ur5e"])
def test_the_motion_bound_holds_for_random_joint_changes(robot, tmp_path):
    """|p(x + dx) - p(x)| <= W . |dx| for points of every link, and a pair's distance changes by at most
    its pair bound, for small and large dx; the bound is not loose by orders of magnitude."""
    if robot == "small":
        (tmp_path / "small.urdf").write_text(SMALL_ARM)
        arm = load_arm(RobotSpec(urdf="small.urdf", base_xyz=[0.3, -0.2, 0.5], base_rpy=[0.2, 0.1, 1.0]), tmp_path)
    else:
        arm = load_arm(RobotSpec(urdf="airo-models:ur5e"))
    rng = np.random.default_rng(0)
    links = [arm.links[i % len(arm.links)] for i in range(4 * len(arm.links))]
    points = rng.uniform(-0.1, 0.1, (len(links), 3))
    w = point_speeds(arm.kinematics, links, points, arm.lower, arm.upper)
    first, second = np.triu_indices(len(links), 1)
    w_pair = pair_speeds(arm.kinematics, links, points, arm.lower, arm.upper, first, second)
    for scale in (1e-3, 0.05, 0.3):
        x = rng.uniform(-0.5, 0.5, (200, arm.dof))
        dx = np.clip(x + rng.normal(size=x.shape) * scale, -0.5, 0.5) - x
        before, after = _moved(arm, links, torch.as_tensor(points), x, dx)
        moved = np.linalg.norm(after - before, axis=-1)                       # (K, N)
        bound = w @ np.abs(dx).T
        assert (moved <= bound + 1e-6).all()   # the chain's offsets are float32 numbers: rotations orthonormal to ~1e-8
        assert moved.max() > 0.05 * bound.max()
        gap = lambda p: np.linalg.norm(p[first] - p[second], axis=-1)   # noqa: E731
        assert (np.abs(gap(after) - gap(before)) <= w_pair @ np.abs(dx).T + 1e-6).all()


def test_a_segment_is_tested_once_while_its_verdicts_are_remembered(scene, monkeypatch):
    from pnmp.planning.metrics import remembering, segments_free as check
    import pnmp.scenes.arm_segments as arm_segments

    rng = np.random.default_rng(5)
    a, b = rng.uniform(-0.2, 0.2, (2, 6, 6))
    env = np.array([0, 0, 0, 1, 1, 1])
    walked = []
    walk = arm_segments._walk
    monkeypatch.setattr(arm_segments, "_walk", lambda e, a, b, *rest: walked.append(len(a)) or walk(e, a, b, *rest))
    with remembering(scene):
        first = check(scene, env, a, b)
        again = check(scene, env[::-1], a[::-1], b[::-1])   # the same segments, in the other order
        assert sum(walked) == 6
    np.testing.assert_array_equal(again, first[::-1])
    check(scene, env, a, b)   # closed: tested again
    assert sum(walked) == 12 and all(e.verdicts.known is None for e in scene.envs)
