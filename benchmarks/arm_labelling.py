"""Labelling throughput and accuracy of the arm's fast distance, and fcl's exact checks per second.

On random configurations of the manipulator scene (environment 1, the cabinet with a door), one thread:
configurations/s of the approximation (robot-scene plus self-collision, each part alone, and its batched
forward kinematics against pytorch-kinematics'), and of fcl's exact clearance; the approximation's
robot-scene error d~ - d against fcl where fcl finds the configuration free (both capped at 2 d_max), whether
it is conservative (d~ <= d), how often the sign (validity) disagrees, and the self-collision part against
fcl with the obstacles moved away. Prints JSON lines. Works on an older checkout too (the fields that need
the balls are left out), to compare before/after in one session:
    python benchmarks/arm_labelling.py [--n 200000] [--n-exact 1000]
    mkdir -p .pnmp-cache/7deda66 && git archive 7deda66 | tar -x -C .pnmp-cache/7deda66 && PYTHONPATH=.pnmp-cache/7deda66 python benchmarks/arm_labelling.py
"""

from __future__ import annotations

import argparse
import json
import subprocess
import time

import numpy as np
import torch


def _rate(fn, q, repeats: int = 3) -> tuple[object, float]:
    """fn(q) and the best of ``repeats`` rates, items of q per second."""
    best, out = 0.0, None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn(q)
        best = max(best, len(q) / (time.perf_counter() - t0))
    return out, best


def _quantiles(err: np.ndarray) -> dict[str, float]:
    q = np.percentile(err, [1, 5, 50, 95, 99])
    return {"mean_abs": round(float(np.abs(err).mean()), 5), "min": round(float(err.min()), 5),
            **{f"p{p}": round(float(v), 5) for p, v in zip((1, 5, 50, 95, 99), q)}, "max": round(float(err.max()), 5)}


def _ball_volume(env, rng: np.random.Generator, samples: int = 20000) -> dict[str, float]:
    """Per link: volume of the union of its covering balls over the link's volume (Monte Carlo)."""
    out, start = {}, 0
    for link, count in zip(env.balls.links, env.balls.counts):
        c = env.balls.centers[start : start + count].double().numpy()
        r = env.balls.radii[start : start + count].double().numpy()
        start += count
        lo, hi = (c - r[:, None]).min(0), (c + r[:, None]).max(0)
        p = rng.uniform(lo, hi, size=(samples, 3))
        in_balls = (np.linalg.norm(p[:, None] - c[None], axis=-1) <= r).any(1)
        volume = sum(s.mesh.volume for s in env.arm.shapes[link])
        out[link] = round(float(in_balls.mean() * np.prod(hi - lo) / volume), 2)
    return out


def main() -> None:
    from pnmp.robots.fcl_clearance import FclArmChecker
    from pnmp.solids import Obstacles
    from pnmp_app.conf import load_scene

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--scene", default="manipulator")
    parser.add_argument("--env", type=int, default=1)
    parser.add_argument("--n", type=int, default=200_000, help="configurations for the approximation's rate")
    parser.add_argument("--n-exact", type=int, default=1000, help="configurations checked by fcl")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    torch.set_num_threads(1)
    scene = load_scene(args.scene)
    env = scene.envs[args.env]
    rng = np.random.default_rng(args.seed)
    q = rng.uniform(-0.5, 0.5, size=(args.n, scene.dim))
    new = hasattr(env, "balls")
    code = "balls" if new else "surface points"
    head = {"benchmark": "arm_labelling", "code": code, "scene": scene.name, "env": args.env,
            "threads": torch.get_num_threads(), "uptime": subprocess.run(["uptime"], capture_output=True,
                                                                         text=True).stdout.strip()}
    env.signed_distance(q[:10000])   # warm-up
    approx, approx_rate = _rate(env.signed_distance, q)
    _, scene_rate = _rate(env.scene_distance, q)
    rates = {"approx_configs_per_s": round(approx_rate), "approx_scene_only_configs_per_s": round(scene_rate)}
    if new:
        _, rates["approx_self_only_configs_per_s"] = _rate(env.self_distance, q)
        theta = torch.as_tensor(scene.robot.joints(q), dtype=torch.float32)
        chunk = env.chunk
        _, fk = _rate(lambda t: [scene.robot.kinematics.poses(t[i : i + chunk], scene.robot.links)
                                 for i in range(0, len(t), chunk)], theta)
        _, pk = _rate(lambda t: [scene.robot.chain.forward_kinematics(t[i : i + 32768], end_only=False)
                                 for i in range(0, len(t), 32768)], theta)
        rates.update(fk_configs_per_s=fk, pytorch_kinematics_configs_per_s=pk)
    sub = q[: args.n_exact]
    exact, exact_rate = _rate(env.clearance, sub, repeats=1)
    rates["fcl_configs_per_s"] = exact_rate
    print(json.dumps({**head, **{k: round(v) for k, v in rates.items()}}), flush=True)

    cap = env.cap if new else env.grid.margin
    free = exact > 0
    err = np.minimum(env.scene_distance(sub)[free], cap) - np.minimum(exact[free], cap)
    mine = approx[: args.n_exact]
    accuracy = {
        **head, "configs": int(args.n_exact), "fcl_free_fraction": round(float(free.mean()), 4), "cap_m": round(cap, 4),
        "scene_error_m": _quantiles(err), "conservative_share": round(float((err <= 1e-6).mean()), 4),
        "sign_disagrees": round(float(((mine > 0) != free).mean()), 4),
        "missed_collisions": round(float(((mine > 0) & ~free).mean()), 4),
        "false_collisions": round(float(((mine <= 0) & free).mean()), 4),
        "grid_error_bound_m": round(env.grid.error_bound, 4),
    }
    if new:
        balls = env.balls
        far = FclArmChecker(scene.robot, Obstacles(np.array([[5.0, 5.0, 5.0]]), np.array([[0.1, 0.1, 0.1]])))
        collides = far.clearance(sub) <= 0
        own = env.self_distance(sub) <= 0
        accuracy.update(
            balls_per_link=dict(zip(balls.links, balls.counts)), self_balls_per_link=dict(zip(balls.links, balls.self_counts)),
            ball_excess_m={k: round(v, 4) for k, v in zip(balls.links, balls.excess)},
            ball_volume_over_link=_ball_volume(env, rng),
            self_collisions=round(float(collides.mean()), 4),
            self_found=round(float(own[collides].mean()), 4), self_false=round(float(own[~collides].mean()), 4))
    print(json.dumps(accuracy), flush=True)


if __name__ == "__main__":
    main()
