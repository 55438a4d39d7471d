"""Labelling throughput and accuracy of the arm's fast distance, and fcl's exact checks per second.

On random configurations of the manipulator scene (environment 1, the cabinet with a door): configurations/s
of the approximation (robot-scene points against the grid, plus self-collision spheres) and of fcl's exact
clearance (robot-scene distance and self-collision per configuration); the approximation's robot-scene error
against fcl where fcl finds the configuration free (both capped at 2 d_max), and how often the two agree on
validity. Prints one JSON line. Usage: python benchmarks/arm_labelling.py [--n 100000] [--n-exact 2000]
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np
import torch


def _rate(fn, q: np.ndarray) -> tuple[np.ndarray, float]:
    t0 = time.perf_counter()
    out = fn(q)
    return out, len(q) / (time.perf_counter() - t0)


def main() -> None:
    from pnmp.scenes import load_scene

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--scene", default="manipulator")
    parser.add_argument("--env", type=int, default=1)
    parser.add_argument("--n", type=int, default=100_000, help="configurations for the approximation's rate")
    parser.add_argument("--n-exact", type=int, default=2000, help="configurations checked by fcl")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    scene = load_scene(args.scene)
    env = scene.envs[args.env]
    q = np.random.default_rng(args.seed).uniform(-0.5, 0.5, size=(args.n, scene.dim))
    env.signed_distance(q[:1000])   # warm-up
    approx, approx_rate = _rate(env.signed_distance, q)
    _, scene_rate = _rate(env.scene_distance, q)
    sub = q[: args.n_exact]
    exact, exact_rate = _rate(env.clearance, sub)
    cap = env.grid.margin
    free = exact > 0
    err = np.minimum(env.scene_distance(sub)[free], cap) - np.minimum(exact[free], cap)
    print(json.dumps({
        "benchmark": "arm_labelling", "scene": scene.name, "env": args.env, "threads": torch.get_num_threads(),
        "approx_configs_per_s": round(approx_rate), "approx_scene_only_configs_per_s": round(scene_rate),
        "fcl_configs_per_s": round(exact_rate), "surface_points": int(sum(len(p) for p in env.links.points)),
        "point_spacing_m": round(env.links.spacing, 4), "grid_error_bound_m": round(env.grid.error_bound, 4),
        "scene_error_m": {"p50": round(float(np.median(err)), 5), "p95": round(float(np.percentile(err, 95)), 5),
                          "max": round(float(err.max()), 5), "min": round(float(err.min()), 5)},
        "validity_agreement": round(float(((approx[: args.n_exact] > 0) == free).mean()), 4),
        "missed_collisions": round(float(((approx[: args.n_exact] > 0) & ~free).mean()), 4),
        "false_collisions": round(float(((approx[: args.n_exact] <= 0) & free).mean()), 4),
        "fcl_free_fraction": round(float(free.mean()), 4),
    }))


if __name__ == "__main__":
    main()
