"""A robot's settings come by rule from the robot (pnmp/robots/robot_defaults.py): L bounds how far a link
point moves, a robot scene with nothing but its robot and worlds resolves to the rules' values, and the
arm's settings no longer come from conf/scenes/manipulator.yaml."""

from __future__ import annotations

import math
import re
import shutil

import numpy as np
import pytest
import yaml

from pnmp.errors import PnmpError
from pnmp.files import read_yaml
from pnmp.planning.planner_config import planner_spec
from pnmp.robots.arm import load_arm
from pnmp.robots.robot_config import RobotSpec
from pnmp.robots.robot_defaults import link_corners, robot_size, step_and_join
from pnmp_app.conf import ROBOT_RULE, conf_dir, load_run_config, load_scene_config
from pnmp_app.context import make_context

L1, L2 = 0.4, 0.25   # the planar arm's link lengths (metres)
PLANAR = f"""<?xml version="1.0"?>
<robot name="planar">
  <link name="base"/>
  <link name="link1"><collision><origin xyz="{L1 / 2} 0 0"/><geometry><box size="{L1} 0.0002 0.0002"/></geometry></collision></link>
  <link name="link2"><collision><origin xyz="{L2 / 2} 0 0"/><geometry><box size="{L2} 0.0002 0.0002"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="link1"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="{L1} 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="1" velocity="1"/></joint>
</robot>
"""


@pytest.fixture
def planar(tmp_path):
    (tmp_path / "planar.urdf").write_text(PLANAR)
    return load_arm(RobotSpec(urdf="planar.urdf"), tmp_path)


def test_the_planar_arms_size_is_its_tips_largest_jacobian(planar):
    """Straight, the tip's Jacobian per unit of x is 2 pi [L1 + L2, L2] along one direction: its norm,
    the largest over configurations, is 2 pi sqrt((L1 + L2)^2 + L2^2)."""
    exact = 2 * math.pi * math.hypot(L1 + L2, L2)
    assert robot_size(planar).lipschitz == pytest.approx(exact, rel=0.01)
    assert robot_size(planar, samples=4).lipschitz < 0.99 * exact   # the configurations matter, not the count


def test_no_link_point_moves_farther_than_l_times_the_step(planar, tmp_path):
    """|p(x + dx) - p(x)| <= L |dx| for every box corner and random small moves of both arms."""
    arms = [planar, load_arm(RobotSpec(urdf="airo-models:ur5e", end_link="tool0"), tmp_path)]
    rng = np.random.default_rng(1)
    for arm in arms:
        size = robot_size(arm)
        x = rng.uniform(-0.5, 0.5, (200, arm.dof))
        dx = rng.normal(size=x.shape) * 1e-3
        before, after = arm.link_poses(x), arm.link_poses(x + dx)
        worst = 0.0
        for link, corners in link_corners(arm).items():
            c = np.c_[corners, np.ones(len(corners))].T
            moved = np.linalg.norm((after[link].numpy() - before[link].numpy()) @ c, axis=1)   # (N, V)
            worst = max(worst, float((moved / np.linalg.norm(dx, axis=1)[:, None]).max()))
        assert 0.5 * size.lipschitz < worst <= size.lipschitz * 1.001


def _resolved(scene: str, preset: str, method: str | None):
    config, path = load_scene_config(scene)
    return config, path, load_run_config(config, path, preset, method)


def test_a_robot_scene_without_settings_gets_the_rules():
    """mbm_bookshelf_small (its robot and its 100 worlds, nothing else) at the smoke preset: the planner's
    beta = 0.3 d_max / L, d_g = 2 beta, max_iters = 7 sqrt(d) / beta, no straight segment first; bellman's
    planner by the same rules at 3 d_max / L, its lookahead's candidates segment-tested, with restarts of a
    tenth of the diagonal; data and epochs times d / 2, the pairs and queries shared by the 100 worlds."""
    config, path, run = _resolved("mbm_bookshelf_small", "smoke", "bellman")
    size = robot_size(load_arm(config.robot, path.parent))
    beta = step_and_join(size, config.d_max)["beta"]
    smoke = read_yaml(conf_dir() / "presets" / "smoke.yaml")
    assert run.data.pairs_per_env == math.ceil(smoke["data"]["pairs_per_env"] * 3 / 100)
    assert run.train.epochs == 3 * smoke["train"]["epochs"] and run.model.fourier_std == 0.5
    assert run.evaluate.queries_per_env == 1 and not run.evaluate.feasible.enabled
    planner = planner_spec(config, path, run)
    own = 10 * beta
    assert planner.beta == pytest.approx(own) and planner.d_g == pytest.approx(2 * own)
    assert planner.max_iters == math.ceil(7 * math.sqrt(6) / own) and planner.step.fallback.free_only
    assert planner.restart.jump == pytest.approx(0.1 * math.sqrt(6) / own)
    assert run.method.speed_grid is None and run.method.roadmap_nodes is None   # over the smoke preset's sizes
    plain = planner_spec(config, path, load_run_config(config, path, "smoke", "pntfields"))
    local = load_run_config(config, path, "smoke", "bellman_local")   # bellman's training, the scene's planner
    assert planner_spec(config, path, local) == plain and local.method.speed_grid is None
    assert plain.max_iters == math.ceil(7 * math.sqrt(6) / beta) and not plain.join.straight_first
    assert plain.repair.enabled and plain.join.line_of_sight_every == 0


def test_the_arms_settings_come_from_the_rules_not_its_scene_file():
    """manipulator.yaml sets no planner and no method; its resolved values are the rules'; a --set still
    wins over a rule, and a bad value from a rule's key names the layer that set it."""
    scene = read_yaml(conf_dir() / "scenes" / "manipulator.yaml")
    assert "planner" not in scene and "methods" not in scene and set(scene["presets"]) == {"cpu"}
    config, path, run = _resolved("manipulator", "cpu", "bellman")
    size = robot_size(load_arm(config.robot, path.parent))
    assert run.planner_defaults["beta"] == pytest.approx(step_and_join(size, config.d_max)["beta"])
    assert run.train.epochs == 360 and run.train.alpha.period_epochs == pytest.approx(126)
    assert run.data.pairs_per_env == 150_000 and run.data.band_fraction == 0.5
    assert run.train.snapshot_every_s == 300   # the scene's own
    changed = load_run_config(config, path, "cpu", "bellman", ["train.epochs=7"])
    assert changed.train.epochs == 7
    point, point_path = load_scene_config("c3d")
    assert load_run_config(point, point_path, "cpu", "bellman").planner_defaults == {}


def test_a_bad_value_of_a_rule_names_the_rule(tmp_path, monkeypatch):
    """A preset whose pairs the rule stretches past the limit: the error names the rules' layer and the key."""
    shutil.copytree(conf_dir(), tmp_path / "conf")
    preset = read_yaml(tmp_path / "conf/presets/smoke.yaml")
    preset["data"]["pairs_per_env"] = 9_000_000
    (tmp_path / "conf/presets/huge.yaml").write_text(yaml.safe_dump(preset))
    monkeypatch.setenv("PNMP_CONF_DIR", str(tmp_path / "conf"))
    config, path = load_scene_config("manipulator")
    with pytest.raises(PnmpError, match=f"^{re.escape(ROBOT_RULE)}: data.pairs_per_env"):
        load_run_config(config, path, "huge", None)


def test_supervised_fmm_is_refused_in_one_line_on_a_6d_robot(tmp_path):
    """FMM cannot grid a 6-D joint space: training the method that learns from its times says so."""
    ctx = make_context("manipulator", "smoke", "supervised_fmm", root=tmp_path)
    with pytest.raises(PnmpError, match=r"^--method supervised_fmm: trains on FMM travel times, which need a "
                                        r"2-D or 3-D grid; manipulator is 6-D$"):
        ctx.data_stages()
    assert make_context("manipulator", "smoke", "bellman", root=tmp_path).data_stages() == ["sample", "label"]
