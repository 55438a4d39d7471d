"""What the speed model's check (``pnmp/scenes/speed_check.py``) finds on scenes: the verdict on the scene
file as it is and the d_min it would choose without one, each with its time; the exact test's share of
(source, valid node) pairs that S* joins sooner through an obstacle, at the paper's d_max / 10 and at the
chosen d_min; and, with ``--queries N``, FMM's success rate on S* (the fmm baseline, judged by the success
check) on the evaluate stage's held-out queries (N per environment) at both. One markdown row per scene:

    OMP_NUM_THREADS=1 python benchmarks/speed_check.py demo2d maze4 maze6 --queries 25
    OMP_NUM_THREADS=1 python benchmarks/speed_check.py indoor --queries 10 --grid-3d 97
    OMP_NUM_THREADS=1 python benchmarks/speed_check.py c3d manipulator
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from pnmp.baselines.fmm import FastMarching
from pnmp.data.sampling import sample_queries
from pnmp.errors import PnmpError
from pnmp.planning.metrics import check_path
from pnmp.scenes import Scene, build_scene
from pnmp.scenes.scene import SceneParts, with_speed_model
from pnmp.scenes.speed_check import PAPER_RATIO, GridTimes, SpeedModel, box_thickness, speed_model
from pnmp_app.conf import load_scene_config


def with_speed(scene: Scene, d_min: float | None, check: bool) -> SceneParts:
    """The same scene with another d_min / speed_check (its environments reused), its speed model undecided."""
    config = scene.config.model_copy(update={"d_min": d_min, "speed_check": check})
    return SceneParts(config=config, envs=scene.envs, source=scene.source, robot=scene.robot)


def timed_verdict(parts: SceneParts) -> tuple[str, SpeedModel | None, float]:
    """The check's verdict in short ("d_max / 50, set, exact" or "refused"), its model (None when refused)
    and the seconds it took."""
    t0 = time.perf_counter()
    try:
        model = speed_model(parts)
    except PnmpError:
        return "refused", None, time.perf_counter() - t0
    return f"d_max / {model.d_max / model.d_min:.4g} ({model.source}, {model.test})", model, time.perf_counter() - t0


def fmm_success(scene: Scene, queries: dict[str, np.ndarray], grid_3d: int) -> float:
    """The fmm baseline's success rate on S* (257^2 or ``grid_3d``^3), by the success check."""
    result = FastMarching().solve(scene, queries, FastMarching.Params(grid_2d=257, grid_3d=grid_3d), progress=False)
    return float(np.mean([check_path(scene, int(e), p, s, g).success
                          for p, s, g, e in zip(result.paths, queries["starts"], queries["goals"], queries["env"])]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenes", nargs="+")
    parser.add_argument("--queries", type=int, default=0, help="held-out queries per environment for FMM's SR")
    parser.add_argument("--grid-3d", type=int, default=65, help="FMM's grid in 3-D (the fmm baseline's: 65)")
    args = parser.parse_args()
    print("| scene | scene file's d_min | s | chosen without it | s | E* | w | crossing pairs at d_max / 10 | "
          "at the file's | at the chosen | FMM SR at d_max / 10 | at the file's | at the chosen |")
    print("|---" * 13 + "|")
    for name in args.scenes:
        config, path = load_scene_config(name)
        scene = build_scene(config.model_copy(update={"speed_check": False}), path)   # checked below, timed
        as_set, _, t_set = timed_verdict(with_speed(scene, config.d_min, config.speed_check))
        auto, model, t_auto = timed_verdict(with_speed(scene, None, True))
        variants = [with_speed_model(with_speed(scene, d, False)) for d in (PAPER_RATIO * scene.d_max, config.d_min or model.d_min,
                                                          model.d_min)]
        shares, success = ["-"] * 3, ["-"] * 3
        if scene.robot is None:
            grid = GridTimes(scene, box_thickness(scene.envs))
            shares = [f"{c / n:.3f}" for c, n in (grid.crossings(v.d_min / v.d_max) for v in variants)]
            if args.queries:
                queries = sample_queries(scene, args.queries, 12345, scene.d_max)
                rates = {d: fmm_success(with_speed_model(with_speed(scene, d, False)), queries, args.grid_3d)
                         for d in {v.d_min for v in variants}}
                success = [f"{rates[v.d_min]:.3f}" for v in variants]
        print(f"| {name} | {as_set} | {t_set:.1f} | {auto} | {t_auto:.1f} | {model.excess:.3g} | {model.thickness:.3g} "
              f"| {' | '.join(shares)} | {' | '.join(success)} |", flush=True)


if __name__ == "__main__":
    main()
