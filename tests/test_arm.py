"""The UR5e arm: kinematics against the URDF, fcl validity, the labelling approximation's error bound."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from pnmp.config import RobotSpec
from pnmp.geometry.fcl_distance import FclArmChecker
from pnmp.robots.arm import load_arm
from pnmp.robots.urdf import origin_matrix, resolve_urdf, strip_undeclared_attributes
from pnmp_app.conf import load_scene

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
    root = ET.fromstring(strip_undeclared_attributes(resolve_urdf(UR5E.urdf).read_text()))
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
    names = arm.chain.get_joint_parameter_names()
    theta = np.array([0.3, -PI / 2, PI / 2, -PI / 2, -PI / 2, 0.7])
    x = arm.normalised(theta)
    np.testing.assert_allclose(arm.joints(x), theta, atol=1e-12)
    assert np.all(np.abs(x) <= 0.5)
    poses = arm.link_poses(x[None])
    for link in ("upper_arm_link", "forearm_link", "wrist_3_link"):
        np.testing.assert_allclose(poses[link][0].double().numpy(), _hand_fk(dict(zip(names, theta)), link), atol=1e-5)
    # the UR5e's published zero pose: the arm stretched along -x of base_link_inertia, i.e. +x of base_link
    tip = arm.chain.forward_kinematics(torch.zeros(1, 6)).get_matrix()[0, :3, 3]
    np.testing.assert_allclose(tip.numpy(), [0.8172, 0.2329, 0.0628], atol=1e-4)


def test_joint_space_is_normalised_to_the_urdf_limits_within_pi(arm):
    np.testing.assert_allclose(arm.lower, -PI)   # the UR5e allows +-2 pi (elbow +-pi): all clipped to +-pi
    np.testing.assert_allclose(arm.upper, PI)
    assert frozenset(("wrist_1_link", "wrist_3_link")) in arm.adjacent
    assert ("base_link_inertia", "upper_arm_link") in arm.self_pairs


def test_fcl_validity_on_planted_poses(arm):
    stretched = arm.normalised(np.zeros(6))                       # tool0 at (0.817, 0.233, 0.063)
    box = FclArmChecker(arm, np.array([[0.80, 0.23, 0.06]]), np.array([[0.05, 0.05, 0.05]]))
    assert box.clearance(stretched[None])[0] <= 0                 # the hand is inside the box
    turned = arm.normalised(np.array([PI, 0, 0, 0, 0, 0]))        # the same pose, turned away from it
    assert 0.5 < box.clearance(turned[None])[0] < 0.8              # its shoulder is nearest now
    far = FclArmChecker(arm, np.array([[5.0, 5.0, 5.0]]), np.array([[0.1, 0.1, 0.1]]))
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


def test_label_approximation_error_bound(scene):
    """On random configurations: fcl's distance d <= d~ <= d + spacing (plus the grid's interpolation
    error), capped where the approximation stops resolving (2 d_max); self-collision agrees mostly."""
    env = scene.envs[1]
    q = np.random.default_rng(7).uniform(-0.5, 0.5, size=(600, 6))
    exact = env.clearance(q)
    approx = env.scene_distance(q)
    cap, eps = env.grid.margin, env.grid.error_bound
    free = exact > 0
    err = np.minimum(approx[free], cap) - np.minimum(exact[free], cap)
    assert free.sum() > 200
    assert err.min() >= -eps and err.max() <= env.links.spacing + eps
    # both bounds leave a margin over the measured values (docs/results.md#labelling-and-distance-benchmarks)
    assert np.percentile(err, 95) < 0.006
    agree = (env.signed_distance(q) > 0) == free
    assert agree.mean() > 0.93
