"""The UR5e arm: kinematics against the URDF and pytorch-kinematics, fcl validity, the labelling
approximation's bounds (robot-scene) and agreement (self-collision)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import torch
import trimesh
from scipy.spatial.transform import Rotation

from pnmp.robots.fcl_clearance import FclArmChecker
from pnmp.geometry.link_spheres import ArmBalls
from pnmp.robots.arm import load_arm
from pnmp.robots.robot_config import RobotSpec
from pnmp.robots.urdf import origin_matrix, resolve_urdf, strip_undeclared_attributes
from pnmp.solids import Obstacles
from pnmp_app.conf import load_scene

ROOT = Path(__file__).resolve().parent.parent

PI = math.pi
UR5E = RobotSpec(urdf="airo-models:ur5e", allowed_collisions=[("wrist_1_link", "wrist_3_link")])


@pytest.fixture(scope="module")
def arm():
    return load_arm(UR5E)


@pytest.fixture(scope="module")
def scene():
    return load_scene("manipulator")


def test_undeclared_namespaced_attributes_are_stripped():
    text = '<robot xmlns:ok="u"><limit drake:acceleration="2.5" ok:keep="1" lower="-1"/></robot>'
    assert strip_undeclared_attributes(text) == '<robot xmlns:ok="u"><limit ok:keep="1" lower="-1"/></robot>'


def _hand_fk(theta: dict[str, float], end: str) -> np.ndarray:
    """The URDF's joint origins composed by hand from the root to ``end``, rotating about each joint axis."""
    root = ET.fromstring(strip_undeclared_attributes(resolve_urdf(UR5E.urdf, Path(".")).read_text()))
    by_child = {j.find("child").get("link"): j for j in root.findall("joint")}
    chain, link = [], end
    while link in by_child:
        chain.append(by_child[link])
        link = by_child[link].find("parent").get("link")
    pose = np.eye(4)
    for joint in reversed(chain):
        pose = pose @ origin_matrix(joint.find("origin"))
        if joint.get("type") == "revolute":
            axis = np.array([float(v) for v in joint.find("axis").get("xyz").split()])
            spin = np.eye(4)
            spin[:3, :3] = Rotation.from_rotvec(axis * theta[joint.get("name")]).as_matrix()
            pose = pose @ spin
    return pose


def test_forward_kinematics_matches_the_urdf_joint_origins(arm):
    names = arm.joint_names
    theta = np.array([0.3, -PI / 2, PI / 2, -PI / 2, -PI / 2, 0.7])
    x = arm.normalised(theta)
    np.testing.assert_allclose(arm.joints(x), theta, atol=1e-12)
    assert np.all(np.abs(x) <= 0.5)
    poses = arm.link_poses(x[None])
    for link in ("upper_arm_link", "forearm_link", "wrist_3_link"):
        np.testing.assert_allclose(poses[link][0].double().numpy(), _hand_fk(dict(zip(names, theta)), link), atol=1e-5)
    # the UR5e's published zero pose: the arm stretched along -x of base_link_inertia, i.e. +x of base_link
    tip = arm.chain.forward_kinematics(torch.zeros(1, 6))["tool0"].get_matrix()[0, :3, 3]
    np.testing.assert_allclose(tip.numpy(), [0.8172, 0.2329, 0.0628], atol=1e-4)


def test_joint_space_is_normalised_to_the_urdf_limits_within_pi(arm):
    np.testing.assert_allclose(arm.lower, -PI)   # the UR5e allows +-2 pi (elbow +-pi): all clipped to +-pi
    np.testing.assert_allclose(arm.upper, PI)
    assert frozenset(("wrist_1_link", "wrist_3_link")) in arm.adjacent
    assert ("base_link_inertia", "upper_arm_link") in arm.self_pairs


def test_fcl_validity_on_planted_poses(arm):
    stretched = arm.normalised(np.zeros(6))                       # tool0 at (0.817, 0.233, 0.063)
    box = FclArmChecker(arm, Obstacles(np.array([[0.80, 0.23, 0.06]]), np.array([[0.05, 0.05, 0.05]])))
    assert box.clearance(stretched[None])[0] <= 0                 # the hand is inside the box
    turned = arm.normalised(np.array([PI, 0, 0, 0, 0, 0]))        # the same pose, turned away from it
    assert 0.5 < box.clearance(turned[None])[0] < 0.8              # its shoulder is nearest now
    far = FclArmChecker(arm, Obstacles(np.array([[5.0, 5.0, 5.0]]), np.array([[0.1, 0.1, 0.1]])))
    upper_arm_into_base = arm.normalised(np.array([0, PI / 2, 0, 0, 0, 0]))
    folded_elbow = arm.normalised(np.array([0, 0, 0.95 * PI, 0, 0, 0]))
    assert far.clearance(np.stack([upper_arm_into_base, folded_elbow])).tolist() == [0.0, 0.0]
    assert far.clearance(arm.normalised(np.array([0, -PI / 2, PI / 2, -PI / 2, -PI / 2, 0]))[None])[0] > 7
    assert box.is_free(np.stack([stretched, turned])).tolist() == [False, True]
    assert far.is_free(np.stack([upper_arm_into_base, folded_elbow, turned])).tolist() == [False, False, True]


def test_collision_test_agrees_with_the_distance(scene):
    """fcl's boolean test (the planners' validity checker) says free exactly where the clearance is > 0."""
    q = np.random.default_rng(3).uniform(-0.5, 0.5, size=(300, 6))
    env = scene.envs[1]
    free = env.is_free(q)
    assert 0.1 < free.mean() < 0.9
    assert np.array_equal(free, env.clearance(q) > 0)


def test_the_balls_proof_of_freedom_is_sound_and_spares_fcl(scene):
    """Points of straight segments between free configurations: every one the covering balls prove free
    is free for fcl, the proof covers a good share of the free ones, and ``is_free`` gives fcl's verdicts."""
    env = scene.envs[1]
    q = np.random.default_rng(11).uniform(-0.5, 0.5, size=(200, 6))
    q = q[env.exact.is_free(q)]
    t = np.linspace(0, 1, 12)[None, :, None]
    pts = (q[:-1, None] + t * (q[1:] - q[:-1])[:, None]).reshape(-1, 6)
    exact, proven = env.exact.is_free(pts), env.certainly_free(pts)
    assert not (proven & ~exact).any()
    assert proven.sum() > 0.2 * exact.sum()
    assert np.array_equal(env.is_free(pts), exact)


def test_the_paths_least_clearance_is_found_with_few_distance_calls(scene):
    """``min_clearance`` (the success check's margin) equals the least fcl distance over every point of a
    segment that is free, and is <= 0 on one that is not; the balls' bound is below each point's distance."""
    env = scene.envs[0]
    q = np.random.default_rng(2).uniform(-0.5, 0.5, size=(40, 6))
    q = q[env.exact.is_free(q)]
    t = np.linspace(0, 1, 40)[:, None]
    kinds = set()
    for a, b in zip(q[:-1], q[1:]):
        pts = a + t * (b - a)
        exact = env.clearance(pts)
        assert (env.scene_bound(pts) <= np.where(exact > 0, exact, np.inf)).all()
        found = env.min_clearance(pts)
        kinds.add(bool(exact.min() > 0))
        assert found == pytest.approx(exact.min(), abs=1e-9) if exact.min() > 0 else found <= 0
    assert kinds == {True, False}


def test_kinematics_matches_pytorch_kinematics(arm):
    x = np.random.default_rng(1).uniform(-0.5, 0.5, size=(200, 6))
    frames = arm.chain.forward_kinematics(torch.as_tensor(arm.joints(x), dtype=torch.float32))
    for dtype in (torch.float64, torch.float32):
        poses = arm.link_poses(x, dtype)
        for link in arm.links:
            ref = frames[link].get_matrix().double()
            assert (poses[link].double() - ref).abs().max() < 1e-5, link


def test_the_checkers_numpy_kinematics_equals_pytorch_kinematics(arm):
    """The segment test's float64 kinematics in numpy gives pytorch-kinematics' float64 link poses."""
    import copy

    x = np.random.default_rng(2).uniform(-0.5, 0.5, size=(300, 6))
    frames = copy.deepcopy(arm.chain).to(dtype=torch.float64).forward_kinematics(torch.as_tensor(arm.joints(x)))
    poses = arm.pose_matrices(*arm.kinematics.poses(arm.joints(x), arm.links))
    for link in arm.links:
        assert isinstance(poses[link], np.ndarray) and poses[link].dtype == np.float64
        np.testing.assert_allclose(poses[link], frames[link].get_matrix().numpy(), rtol=0, atol=1e-9, err_msg=link)


def test_the_checkers_ball_gaps_in_numpy_equal_the_torch_ones(scene):
    """Per ball, per ball pair, per link and per pair of links, the segment test's numpy gaps (float64 poses,
    float32 balls) are the torch pass's on the same configurations."""
    env = scene.envs[1]
    arm, balls = env.arm, env.balls
    x = np.random.default_rng(4).uniform(-0.5, 0.5, size=(2000, 6))
    theta = arm.joints(x)
    numeric = balls.ball_gaps(balls.world(*arm.kinematics.poses(theta, arm.links)), env.grid)
    reference = balls.ball_gaps(balls.world(*arm.kinematics.poses(torch.as_tensor(theta, dtype=torch.float32),
                                                                  arm.links)), env.grid)
    for ours, theirs in zip(numeric + balls.link_gaps(*numeric), reference + balls.link_gaps(*reference)):
        assert isinstance(ours, np.ndarray) and ours.shape == theirs.shape
        np.testing.assert_allclose(ours, theirs.numpy(), rtol=0, atol=2e-5)


def test_balls_cover_the_links(arm):
    """Every vertex of every collision mesh lies in one of its link's covering balls."""
    env_balls = ArmBalls.build(arm.links, arm.shapes, arm.self_pairs, 6, 3, 0.015)
    start = 0
    for link, count in zip(arm.links, env_balls.counts):
        c, r = env_balls.centers[start : start + count].double(), env_balls.radii[start : start + count].double()
        start += count
        for shape in arm.shapes[link]:
            v = torch.as_tensor(shape.mesh.vertices)
            assert ((v[:, None] - c[None]).norm(dim=-1) - r).amin(1).max() < 1e-5, link


def test_label_approximation_is_conservative(scene):
    """On random configurations: d~ <= d (fcl's distance) <= d~ + the balls' excess + the grid's error,
    both capped where the approximation stops resolving (2 d_max)."""
    env = scene.envs[1]
    q = np.random.default_rng(7).uniform(-0.5, 0.5, size=(400, 6))
    exact = env.clearance(q)
    approx = env.scene_distance(q)
    free = exact > 0
    assert free.sum() > 150
    err = np.minimum(approx[free], env.cap) - np.minimum(exact[free], env.cap)
    assert err.max() <= 1e-5
    assert err.min() >= -(max(env.balls.excess) + env.grid.error_bound)


def test_self_collision_agrees_with_fcl(arm, scene):
    """Far from any obstacle: the balls find most configurations where two non-adjacent links touch, and
    call few of the others colliding (docs/results.md#labelling-and-distance-benchmarks)."""
    env = scene.envs[1]
    far = FclArmChecker(arm, Obstacles(np.array([[5.0, 5.0, 5.0]]), np.array([[0.1, 0.1, 0.1]])))
    q = np.random.default_rng(5).uniform(-0.5, 0.5, size=(600, 6))
    collides = far.clearance(q) <= 0
    approx = env.self_distance(q)
    found = approx[collides] <= 0
    assert collides.sum() > 30
    assert found.mean() > 0.9
    assert (approx[~collides] <= 0).mean() < 0.15


def test_speed_oracle_reads_the_arm_on_tensors(scene):
    """The oracle's tensor path gives the labels' S* (the same fast distance, one formula)."""
    from pnmp.scenes.speed_oracle import SpeedOracle

    x = torch.rand(300, 6, dtype=torch.float64) - 0.5
    env = torch.arange(300) % 2
    s = SpeedOracle(scene)(x, env)
    assert s.dtype == torch.float64
    for e in (0, 1):
        np.testing.assert_allclose(s[env == e].numpy(), scene.speed(e, x[env == e].numpy()), atol=1e-6)
    assert scene.d_min / scene.d_max - 1e-6 <= s.min() and s.max() <= 1   # S* in [d_min / d_max, 1]


def test_the_planners_speed_of_rows_in_several_cabinets_is_each_cabinets_own(scene):
    """``speeds`` of rows mixed over both cabinets (numpy passes, the chunks splitting a cabinet's rows) is
    each cabinet's own ``Scene.speed`` of its rows (torch's passes) to float32's rounding."""
    from pnmp.scenes.speed import speeds

    rng = np.random.default_rng(3)
    n = 2 * scene.envs[0].check_chunk + 37
    x = rng.uniform(-0.5, 0.5, (n, 6)).astype(np.float32)
    env = rng.integers(0, 2, n)
    mixed = speeds(scene, x, env)
    for e in (0, 1):
        np.testing.assert_allclose(mixed[env == e], scene.speed(e, x[env == e]), rtol=0, atol=1e-5)
    same = np.zeros(n, np.int64)
    assert (speeds(scene, x, same) != speeds(scene, x, same + 1)).any()   # a row's own cabinet counts


def test_the_arms_speed_check_bounds_how_fast_its_balls_move(scene):
    """The sufficient condition's K bounds the balls' speed at configurations it was not estimated at, and
    the chosen d_min passes the condition at twice itself with E* = sqrt(6)."""
    from pnmp.scenes.speed_check import MARGIN, arm_tests

    tests = arm_tests(scene)
    arm, env = scene.robot, scene.envs[0]
    rng = np.random.default_rng(1)
    x = torch.as_tensor(rng.uniform(-0.5, 0.5, (256, arm.dof)))
    dx = torch.as_tensor(rng.normal(size=(256, arm.dof))) * 1e-3

    def centres(q):
        return env.balls.world(*arm.kinematics.poses(arm.joints(q), arm.links))

    moved = (centres(x + dx) - centres(x)).norm(dim=1).max(0).values / dx.norm(dim=1)
    k = scene.d_max / (2 * tests.band)   # the band is d_max / (2 K)
    assert float(moved.max()) <= 1.05 * k
    chosen = tests.choose()   # what the check picks when the scene file leaves d_min to it
    assert chosen is not None and chosen[1] == "sufficient" and tests.excess == pytest.approx(6 ** 0.5)
    assert tests.sufficient(MARGIN * chosen[0]) and not tests.sufficient(0.1)
    assert scene.speed_model.source == "paper" and scene.d_min == pytest.approx(scene.d_max / 10)   # speed_check: false


def test_the_arms_motion_frames_are_evenly_spaced_along_the_path():
    from pnmp.viz.arm_motion import evenly_along

    path = np.array([[0.0, 0, 0, 0, 0, 0], [0.3, 0, 0, 0, 0, 0], [0.3, 0.1, 0, 0, 0, 0]])   # length 0.4
    dense, at = evenly_along(path, 5, step=0.005)
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(dense, axis=0), axis=1))])
    assert at[0] == 0 and at[-1] == len(dense) - 1
    np.testing.assert_allclose(arc[at], [0.0, 0.1, 0.2, 0.3, 0.4], atol=0.005 + 1e-9)   # within a step
    np.testing.assert_allclose(dense[at[3]], [0.3, 0, 0, 0, 0, 0], atol=0.005 + 1e-9)   # the corner, 3/4 along


def test_the_balls_of_a_mesh_are_the_same_at_every_build():
    """The UR5 forearm of the shipped MotionBenchMaker robot, whose inside test by embree's rays differs
    from call to call: its balls (and with them the grids' cache keys and every label) do not."""
    from pnmp.geometry.link_spheres import interior_centers

    mesh = trimesh.load(ROOT / "benchmarks/motionbenchmaker/ur5/meshes/ur5/collision/forearm.stl")
    first, again = (interior_centers(mesh, 6, np.random.default_rng(0)) for _ in range(2))
    assert all(np.array_equal(a, b) for a, b in zip(first, again)) and (first[1] > 0).all()
