"""A mesh written to disk is loaded as a scene, and a tiny model trained on it plans through its doorway
(by `bellman`, which did so on each of six data seeds, where P-NTFields' tiny field did on five:
benchmarks/tiny_models.py; docs/results.md, "The tests' tiny models")."""

from __future__ import annotations

from pathlib import Path

import pytest

import numpy as np
import trimesh

from pnmp_app import label, sample, train
from pnmp_app.context import make_context
from pnmp_app.evaluate import run_planner
from pnmp_app.trained import device
from pnmp.model.checkpoint import load_time_field
from pnmp.planning.metrics import check_path
from pnmp.planning.evaluation import plan_queries

# Two 3 m rooms: end walls at x = 0 and 3 m, a 0.36 m divider at x = 1.5 m with a 0.9 m full-height door
# at y in [1.05, 1.95] m. The workspace is 3 m wide: the divider is 0.12 thick, the door 0.3 wide, y < 0.15.
ROOMS = [((0, 0, 0), (0.2, 3, 3)), ((2.8, 0, 0), (3, 3, 3)),
         ((1.32, 0, 0), (1.68, 1.05, 3)), ((1.32, 1.95, 0), (1.68, 3, 3))]
SCENE = """\
name: rooms
dim: 3
d_max: 0.1
mesh: {path: rooms.obj, grid: 48}
planner: {beta: 0.03, d_g: 0.05, max_iters: 300}
"""
TINY = [   # a small network (32 features, width 32), so that the test stays short
    "data.pairs_per_env=40000", "train.epochs=70", "train.steps_per_epoch=4", "train.batch_size=1000",
    "train.field_images_every=1000", "model.fourier_std=0.5",
    "model.fourier_features=32", "model.encoder_width=32", "model.encoder_blocks=1", "model.generator_blocks=2",
]
START, GOAL = np.array([-0.25, -0.3, 0.0]), np.array([0.25, -0.3, 0.0])   # either side of the divider


def write_rooms(folder: Path) -> Path:
    """The rooms as ``folder/rooms.obj`` and their scene file ``folder/rooms.yaml`` (returned)."""
    mesh = trimesh.util.concatenate([trimesh.creation.box(bounds=np.array(b, float)) for b in ROOMS])
    mesh.export(folder / "rooms.obj")
    (folder / "rooms.yaml").write_text(SCENE)
    return folder / "rooms.yaml"


@pytest.mark.slow
def test_mesh_scene_plans_through_the_doorway(tmp_path):
    ctx = make_context(str(write_rooms(tmp_path)), "cpu", "bellman", TINY, root=tmp_path)
    for stage in (sample, label, train):
        stage.run(ctx)

    start, goal = START, GOAL
    assert not check_path(ctx.scene, 0, np.stack([start, goal]), start, goal).success
    field, _ = load_time_field(ctx.model_file, device())
    result = plan_queries(ctx.scene, field, start[None], goal[None], np.array([0]), run_planner(ctx))
    path = result.paths[0]
    check = check_path(ctx.scene, 0, path if result.reached[0] else None, start, goal)
    assert check.success, check.reason
    i = int(np.flatnonzero(np.diff(np.sign(path[:, 0])))[0])   # the segment that crosses x = 0
    crossing = path[i] + path[i, 0] / (path[i, 0] - path[i + 1, 0]) * (path[i + 1] - path[i])
    assert abs(crossing[1]) < 0.15            # it crossed the divider in the doorway
