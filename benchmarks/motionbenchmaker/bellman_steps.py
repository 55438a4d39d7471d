"""bellman's step length on a MotionBenchMaker scenario: its trained model planned on the first N requests
(each in its own planning scene) with its planner's beta, d_g, max_iters and restart jump by the robot
defaults' rules (``pnmp.robots.robot_defaults.step_and_join``) at each step clearance c (a step moves no
link point by more than c d_max), the lookahead's candidates segment-tested or not; every path judged by
the success check. Prints one Markdown row per variant. Usage (in the folder holding ``models/``, after
``pnmp train --scene mbm_bookshelf_small --method bellman``):

OMP_NUM_THREADS=1 python benchmarks/motionbenchmaker/bellman_steps.py --scenario bookshelf_small --requests 10
"""

from __future__ import annotations

import argparse
import json
import math
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
VARIANTS = [(0.3, False), (0.3, True), (1.0, True), (3.0, True), (5.0, True)]   # (clearance c, free_only)


def main() -> None:
    import yaml

    from pnmp.files import read_yaml
    from pnmp.model.checkpoint import load_time_field
    from pnmp.planning.evaluation import plan_queries
    from pnmp.planning.judging import judge
    from pnmp.planning.user_queries import load_queries
    from pnmp.robots.arm import load_arm
    from pnmp.robots.robot_defaults import RESTART_DIAGONAL, robot_size, step_and_join
    from pnmp_app.conf import load_scene_config
    from pnmp_app.context import make_context
    from pnmp_app.evaluate import run_planner
    from pnmp_app.trained import device

    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", default="bookshelf_small")
    parser.add_argument("--requests", type=int, default=10)
    parser.add_argument("--max-iters", type=int, default=3000, help="the most iterations of every variant")
    args = parser.parse_args()
    config, path = load_scene_config(f"mbm_{args.scenario}")
    problems = HERE / "ur5" / "problems" / args.scenario
    with tempfile.TemporaryDirectory() as tmp:
        scene = read_yaml(path)   # the scenario cut to its first N planning scenes, paths made absolute
        scene["robot"] = {**scene["robot"], **{k: str((path.parent / scene["robot"][k]).resolve()) for k in ("urdf", "srdf")}}
        scene["environments"] = [{"moveit_scene": str((path.parent / e["moveit_scene"]).resolve())}
                                 for e in scene["environments"][: args.requests]]
        cut, requests = Path(tmp) / f"mbm_{args.scenario}.yaml", Path(tmp) / "requests.json"
        cut.write_text(yaml.safe_dump(scene))
        requests.write_text(json.dumps({"moveit_requests": [str(problems / f"request{i:04d}.yaml")
                                                            for i in range(1, args.requests + 1)],
                                        "env": list(range(args.requests))}))
        ctx = make_context(str(cut), "cpu", "bellman")
        queries = load_queries(requests, ctx.scene).queries
    field, _ = load_time_field(ctx.model_file, device())
    size = robot_size(load_arm(config.robot, path.parent))
    base = run_planner(ctx)
    print("| step clearance (beta) | candidates tested | success | reached | planning | iterations (mean, most) |")
    print("|---|---|---|---|---|---|")
    for clearance, free_only in VARIANTS:
        steps = step_and_join(size, config.d_max, clearance)
        spec = base.changed({**steps, "max_iters": min(steps["max_iters"], args.max_iters),
                             "restart": {"jump": RESTART_DIAGONAL * math.sqrt(size.dof) / steps["beta"]},
                             "step": {"fallback": {"free_only": free_only}}})
        t0 = time.perf_counter()
        result = plan_queries(ctx.scene, field, queries["starts"], queries["goals"], queries["env"], spec)
        seconds = time.perf_counter() - t0
        paths = [p if ok else None for p, ok in zip(result.paths, result.reached)]
        success = sum(c.success for c in judge(ctx.scene, queries, paths))
        n = len(paths)
        print(f"| {clearance} d_max / L ({spec.beta:.4f}) | {'yes' if free_only else 'no'} | {success} / {n} | "
              f"{int(result.reached.sum())} / {n} | {seconds:.1f} s | {result.iterations.mean():.0f}, "
              f"{result.iterations.max()} (of {spec.max_iters}) |", flush=True)


if __name__ == "__main__":
    main()
