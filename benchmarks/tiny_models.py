"""The tests' tiny models over data seeds: does each method's field take the door?

For each recipe of a test that trains a tiny model and plans one query around an obstacle (the wall of
``tests/test_train_and_plan.py``, the rooms of ``tests/test_mesh_plan.py``, with their own settings), each
method and each ``data.seed``: train, plan the test's query with the evaluate stage's planner, and judge it
by the success check; on the wall also the SR on the test's 40 held-out queries. Two jobs at once, one
thread each; prints one JSON line per run and a summary per recipe and method:
    python benchmarks/tiny_models.py [--seeds 6] [--methods pntfields bellman]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
TESTS = Path(__file__).resolve().parent.parent / "tests"
sys.path.insert(0, str(TESTS))

import numpy as np  # noqa: E402


def _wall(root: Path) -> tuple[Path, list[str], np.ndarray, np.ndarray]:
    from conftest import WALL_SCENE
    from test_train_and_plan import GOAL, START, TINY

    (root / "wall.yaml").write_text(WALL_SCENE)
    return root / "wall.yaml", TINY, START, GOAL


def _rooms(root: Path) -> tuple[Path, list[str], np.ndarray, np.ndarray]:
    from test_mesh_plan import GOAL, START, TINY, write_rooms

    return write_rooms(root), TINY, START, GOAL


RECIPES = {"wall": _wall, "rooms": _rooms}


def run(recipe: str, method: str, seed: int) -> dict:
    """Train the recipe's tiny model of ``method`` on data seed ``seed`` and judge the test's query."""
    from pnmp_app import evaluate, label, queries, sample, train
    from pnmp_app.context import make_context
    from pnmp_app.evaluate import run_planner
    from pnmp_app.trained import device
    from pnmp.model.checkpoint import load_time_field
    from pnmp.planning.evaluation import plan_queries
    from pnmp.planning.metrics import check_path

    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        scene, tiny, start, goal = RECIPES[recipe](root)
        ctx = make_context(str(scene), "cpu", method, [*tiny, f"data.seed={seed}"], root=root)
        for stage in (sample, label, train):
            stage.run(ctx)
        field, _ = load_time_field(ctx.model_file, device())
        result = plan_queries(ctx.scene, field, start[None], goal[None], np.array([0]), run_planner(ctx))
        path = result.paths[0] if result.reached[0] else None
        out = {"recipe": recipe, "method": method, "seed": seed,
               "door": bool(check_path(ctx.scene, 0, path, start, goal).success)}
        if recipe == "wall":
            queries.run(ctx)
            out["success_rate"] = evaluate.run(ctx)["success_rate"]
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=6)
    parser.add_argument("--methods", nargs="+", default=["pntfields", "bellman"])
    args = parser.parse_args()
    jobs = [(r, m, s) for r in RECIPES for m in args.methods for s in range(args.seeds)]
    with ProcessPoolExecutor(2) as pool:
        results = list(pool.map(run, *zip(*jobs)))
    for out in results:
        print(json.dumps(out))
    for recipe in RECIPES:
        for method in args.methods:
            rows = [o for o in results if o["recipe"] == recipe and o["method"] == method]
            summary = {"recipe": recipe, "method": method, "door": f"{sum(o['door'] for o in rows)}/{len(rows)}"}
            if recipe == "wall":
                summary["success_rate"] = [o["success_rate"] for o in rows]
            print(json.dumps(summary))


if __name__ == "__main__":
    main()
