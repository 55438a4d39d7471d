"""The speed model's check (pnmp/scenes/speed_check.py): a thin wall gets a d_min at which FMM on S* goes
round it, a scene file's unsafe d_min is a one-line error through the CLI, the paper's d_max / 10 stays
reachable, and thick obstacles keep it."""

from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest
from typer.testing import CliRunner

from pnmp.baselines.fmm import FastMarching
from pnmp.errors import PnmpError
from pnmp.planning.metrics import check_path
from pnmp.scenes import load_scene_file
from pnmp.scenes.speed_check import LADDER, MARGIN, crossing_excess
from pnmp_app.cli import app

# a 0.02 wall from the bottom to y = 0.3: going round from one side's bottom to the other's is ~1.6 long
THIN = """\
name: thin
dim: 2
d_max: 0.1
{extra}obstacles:
  - {{type: box, center: [0.0, -0.1], size: [0.02, 0.8]}}
"""
ACROSS = {"starts": np.array([[-0.15, -0.4]]), "goals": np.array([[0.15, -0.4]]), "env": np.array([0])}


def scene_file(tmp_path, extra: str = "", text: str = THIN):
    path = tmp_path / "thin.yaml"
    path.write_text(text.format(extra=extra))
    return path


def fmm_goes_round(scene) -> bool:
    """Whether FMM on the scene's S* joins the two sides of the wall by a path that passes the success check."""
    result = FastMarching().solve(scene, ACROSS, FastMarching.Params(grid_2d=129), progress=False)
    return check_path(scene, 0, result.paths[0], ACROSS["starts"][0], ACROSS["goals"][0]).success


def test_a_thin_wall_gets_a_d_min_at_which_fmm_goes_round_it(tmp_path):
    paper = load_scene_file(scene_file(tmp_path, "speed_check: false\n"))
    assert paper.speed_model.source == "paper" and paper.d_min == pytest.approx(0.01)
    assert not fmm_goes_round(paper)          # the paper's S* crosses the wall
    scene = load_scene_file(scene_file(tmp_path))
    model = scene.speed_model
    assert model.source == "chosen" and model.d_min < paper.d_min
    assert any(math.isclose(model.d_min / model.d_max, r) for r in LADDER)
    assert fmm_goes_round(scene)
    # the test it passes holds at twice the chosen rho (the margin)
    rho = MARGIN * model.d_min / model.d_max
    assert model.test == "exact" or crossing_excess(rho, model.thickness, model.d_max) >= model.excess


def test_an_unsafe_d_min_in_the_scene_file_is_one_line_through_the_cli(tmp_path):
    path = scene_file(tmp_path, "d_min: 0.01\n")
    result = CliRunner().invoke(app, ["sample", "--scene", str(path), "--preset", "smoke"])
    assert result.exit_code == 2, result.output
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and f"{path}: d_min: 0.01 (d_max / 10) makes crossing an obstacle cheaper" in lines[0]
    safe = float(re.search(r"set d_min: ([0-9.e-]+)", lines[0]).group(1))
    assert "speed_check: false" in lines[0] and safe < 0.01
    assert not (tmp_path / "data" / "thin" / "pairs.npz").exists()
    path.write_text(THIN.format(extra=f"d_min: {safe}\n"))   # the value it names is accepted
    model = load_scene_file(path).speed_model
    assert (model.d_min, model.source) == (safe, "set")


def test_the_papers_setting_and_a_checked_off_d_min_are_kept_as_set(tmp_path):
    kept = load_scene_file(scene_file(tmp_path, "d_min: 0.03\nspeed_check: false\n")).speed_model
    assert (kept.d_min, kept.source, kept.test) == (0.03, "unchecked", "none")
    with pytest.raises(PnmpError, match=r"thin.yaml: speed_check: Input should be a valid boolean"):
        load_scene_file(scene_file(tmp_path, "speed_check: paper\n"))


def test_thick_obstacles_keep_the_papers_d_min(tmp_path):
    box = THIN.replace("center: [0.0, -0.1], size: [0.02, 0.8]", "center: [0.0, 0.0], size: [0.3, 0.3]")
    model = load_scene_file(scene_file(tmp_path, text=box)).speed_model
    assert (model.d_min, model.source) == (pytest.approx(0.01), "chosen")


def test_the_crossing_excess_is_what_a_straight_crossing_costs():
    """Straight through a wall of thickness w from clearance d_max to clearance d_max, the time minus the
    length is exactly X(rho): the bound is tight."""
    d_max, w, rho = 0.1, 0.02, 0.05
    x = np.linspace(-w / 2 - d_max, w / 2 + d_max, 400_001)
    d = np.abs(x) - w / 2
    slow = 1 / (np.clip(d, rho * d_max, d_max) / d_max)
    excess = np.trapezoid(slow - 1, x)
    assert excess == pytest.approx(crossing_excess(rho, w, d_max), rel=1e-4)


def test_the_verdict_is_cached_with_the_scene(tmp_path, monkeypatch):
    path = scene_file(tmp_path)
    first = load_scene_file(path, tmp_path / "cache").speed_model
    (cached,) = (tmp_path / "cache").glob("speed-thin-*.json")
    monkeypatch.setattr("pnmp.scenes.speed_check._decide", lambda scene: pytest.fail("decided again"))
    assert load_scene_file(path, tmp_path / "cache").speed_model == first
    path.write_text(THIN.format(extra="").replace("0.02, 0.8", "0.03, 0.8"))   # other geometry: decided again
    with pytest.raises(pytest.fail.Exception):
        load_scene_file(path, tmp_path / "cache").speed_model
