"""Shared fixtures: an isolated MLflow store and output root per test, and a tiny 2-D scene file."""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(autouse=True)
def isolated_tracking(tmp_path, monkeypatch):
    """Each test gets its own SQLite MLflow store and runs in its own directory (with the repo's conf)."""
    monkeypatch.setenv("MLFLOW_TRACKING_URI", f"sqlite:///{tmp_path / 'mlflow.db'}")
    monkeypatch.setenv("PNMP_CONF_DIR", str(REPO / "conf"))
    monkeypatch.chdir(tmp_path)
    return tmp_path


WALL_SCENE = """\
name: wall
dim: 2
d_max: 0.1
obstacles:
  - {type: box, center: [0.0, -0.25], size: [0.12, 0.5]}   # a wall with a door at the top (y > 0)
planner: {beta: 0.03, d_g: 0.05, max_iters: 300}
"""


@pytest.fixture
def wall_scene(tmp_path) -> Path:
    path = tmp_path / "wall.yaml"
    path.write_text(WALL_SCENE)
    return path
