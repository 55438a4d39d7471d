"""Planning latency of one query and throughput of 1000 batched queries on C3D held-out queries.

Uses the trained model of the pipeline (models/c3d/pntfields/model.pt) when present, else says it timed an
untrained one. Prints one JSON line. Usage: python benchmarks/planning_latency.py [--scene c3d]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import torch


def main() -> None:
    from pnmp.config import ModelConfig
    from pnmp.data.sampling import sample_queries
    from pnmp.model import TimeField
    from pnmp.model.checkpoint import load_time_field
    from pnmp.planning.planner import plan
    from pnmp.scenes import load_scene

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--scene", default="c3d")
    parser.add_argument("--method", default="pntfields")
    parser.add_argument("--single", type=int, default=50)
    parser.add_argument("--batch", type=int, default=1000)
    args = parser.parse_args()
    scene = load_scene(args.scene)
    device = torch.device("cuda" if torch.cuda.is_available() else "cpu")
    model_file = Path("models") / scene.name / args.method / "model.pt"
    if model_file.is_file():
        field, _ = load_time_field(model_file, device)
    else:
        field = TimeField(scene.dim, len(scene.envs), ModelConfig()).to(device).eval()
    n_per_env = -(-args.batch // len(scene.envs))
    q = sample_queries(scene, n_per_env, seed=999, clearance=scene.d_max)
    starts, goals, env = q["starts"][: args.batch], q["goals"][: args.batch], q["env"][: args.batch]
    p = scene.config.planner
    kw = dict(beta=p.beta, d_g=p.d_g, max_iters=p.max_iters)
    times = []
    for i in range(args.single):
        t0 = time.perf_counter()
        plan(field, starts[i : i + 1], goals[i : i + 1], env[i : i + 1], **kw)
        times.append(time.perf_counter() - t0)
    t0 = time.perf_counter()
    result = plan(field, starts, goals, env, **kw)
    batched = time.perf_counter() - t0
    print(json.dumps({
        "benchmark": "planning_latency", "scene": scene.name, "device": str(device), "trained_model": model_file.is_file(),
        "single_query_s_median": round(float(np.median(times)), 5), "single_query_s_mean": round(float(np.mean(times)), 5),
        "batched_queries": len(starts), "batched_total_s": round(batched, 4),
        "batched_queries_per_s": round(len(starts) / batched, 1), "reached_rate": float(result.reached.mean()),
    }))


if __name__ == "__main__":
    main()
