"""SR on unseen worlds against the number of training worlds, at a fixed training time.

For each n of ``--envs``: ``runs/c3d_family<n>.yaml`` (``conf/scenes/c3d_family.yaml`` with ``n_envs: n``),
its pairs, labels and queries (quick preset), ``pnmp train --method pntfields_local`` for ``--minutes``
(epochs 160, the schedule's period a third of them, stopped at the budget), then ``pnmp evaluate`` on
``c3d_unseen`` with ``--model`` (zero-shot) and on its own training worlds; a stage whose output is there
is not rerun. Then RRT-Connect + simplify and the straight line on the unseen queries, the table of
docs/results.md ("Unseen worlds") and the picture ``docs/img/unseen_sr_vs_envs.png``. One job at a time: run it on an otherwise idle machine for timings.
Usage: python benchmarks/unseen_worlds.py [--envs 8 32 128] [--minutes 10] [--plot-only]
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
METHOD, UNSEEN = "pntfields_local", "c3d_unseen"
EVALUATE = ["--set", "field_error.sources_per_env=1", "--set", "evaluate.single_query_samples=100"]


def pnmp(*args: str) -> None:
    subprocess.run(["pnmp", *args, "--preset", "quick"], cwd=ROOT, check=True)


def family_file(n: int) -> Path:
    """``c3d_family.yaml`` with n worlds, named ``c3d_family<n>``, in ``runs/``."""
    text = (ROOT / "conf" / "scenes" / "c3d_family.yaml").read_text()
    text = re.sub(r"^name: c3d_family$", f"name: c3d_family{n}", text, flags=re.M)
    text = re.sub(r"n_envs: 32 ", f"n_envs: {n} ", text)
    path = ROOT / "runs" / f"c3d_family{n}.yaml"
    path.parent.mkdir(exist_ok=True)
    path.write_text(text)
    return path


def run_point(n: int, minutes: float) -> None:
    scene, name = family_file(n), f"c3d_family{n}"
    for stage, out in (("sample", "pairs.npz"), ("label", "labels.npz"), ("queries", "queries.npz")):
        if not (ROOT / "data" / name / out).is_file():
            pnmp(stage, "--scene", str(scene))
    model = ROOT / "models" / name / METHOD / "model.pt"
    if not model.is_file():
        pnmp("train", "--scene", str(scene), "--method", METHOD, "--set", "train.epochs=160",
             "--set", "train.alpha.period_epochs=53", "--set", f"train.time_budget_s={minutes * 60:g}")
    if not (ROOT / "metrics" / UNSEEN / f"{METHOD}@{name}.json").is_file():
        pnmp("evaluate", "--scene", UNSEEN, "--method", METHOD, "--model", str(model.relative_to(ROOT)), *EVALUATE)
    if not (ROOT / "metrics" / name / f"{METHOD}.json").is_file():
        pnmp("evaluate", "--scene", str(scene), "--method", METHOD, *EVALUATE)


def metrics(scene: str, name: str) -> dict:
    return json.loads((ROOT / "metrics" / scene / f"{name}.json").read_text())


def epochs(n: int) -> int:
    """The epochs the point's training ran within its budget (its model file's meta)."""
    import torch

    model = ROOT / "models" / f"c3d_family{n}" / METHOD / "model.pt"
    return int(torch.load(model, weights_only=True)["meta"]["epochs"])


def length_ratio(name: str, reference: str = "rrt_connect") -> float:
    """Mean over the unseen queries both solve of ``name``'s path length over ``reference``'s."""
    import numpy as np

    a, b = (np.load(ROOT / "paths" / UNSEEN / f"{n}.npz") for n in (name, reference))
    both = a["solved"] & b["solved"]
    return float(np.mean(a["length"][both] / b["length"][both]))


def table(envs: list[int]) -> str:
    """The Markdown table of every point: unseen and seen SR (and on the hard queries), times, length."""
    rows = ["| training worlds | epochs | unseen SR | unseen SR hard | seen SR | seen SR hard | median ms "
            "(hard) | encoding ms per world | length / RRT-Connect's |", "|" + "---|" * 9]
    for n in envs:
        u, s = metrics(UNSEEN, f"{METHOD}@c3d_family{n}"), metrics(f"c3d_family{n}", METHOD)
        rows.append(f"| {n} | {epochs(n)} | {u['success_rate']:.3f} [{u['success_rate_ci_low']:.2f}, "
                    f"{u['success_rate_ci_high']:.2f}] | {u['hard_success_rate']:.3f} | {s['success_rate']:.3f} | "
                    f"{s['hard_success_rate']:.3f} ({int(s['hard_n_queries'])}) | {1e3 * u['time_s_median']:.2f} "
                    f"({1e3 * u['hard_time_s_median']:.1f}) | {1e3 * u['encoding_s']:.0f} | "
                    f"{length_ratio(f'{METHOD}@c3d_family{n}'):.3f} |")
    for b in ("rrt_connect", "straight_line"):
        m = metrics(UNSEEN, b)
        rows.append(f"| {b} (unseen) | | {m['success_rate']:.3f} | {m['hard_success_rate']:.3f} | | | "
                    f"{1e3 * m['time_s_median']:.2f} ({1e3 * m['hard_time_s_median']:.1f}) | | |")
    return "\n".join(rows)


def plot(envs: list[int]) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    unseen = [metrics(UNSEEN, f"{METHOD}@c3d_family{n}") for n in envs]
    seen = [metrics(f"c3d_family{n}", METHOD) for n in envs]
    rrt, line = metrics(UNSEEN, "rrt_connect"), metrics(UNSEEN, "straight_line")
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    for ax, key, title in ((axes[0], "success_rate", "all queries"),
                           (axes[1], "hard_success_rate", "hard queries (the straight segment fails)")):
        ax.plot(envs, [m[key] for m in unseen], "o-", label="P-NTFields, local features: unseen worlds (zero-shot)")
        ax.plot(envs, [m[key] for m in seen], "s--", label="the same model on its training worlds")
        ax.axhline(rrt[key], color="k", lw=1, label="RRT-Connect + simplify (unseen)")
        ax.axhline(line[key], color="grey", ls=":", label="straight line (unseen)")
        ax.set_xscale("log", base=2)
        ax.set_xticks(envs, [str(n) for n in envs])
        ax.set_xlabel("training worlds (C3D-like, 10 boxes each)")
        ax.set_ylabel("success rate")
        ax.set_title(title)
        ax.set_ylim(0.8 if key == "success_rate" else 0, 1.02)
    axes[0].legend(loc="lower right", fontsize=8)
    minutes = unseen[0]["train_time_s"] / 60
    fig.suptitle(f"SR on {int(unseen[0]['n_queries'])} queries in unseen worlds, about {minutes:.0f} min of training each")
    out = ROOT / "docs" / "img" / "unseen_sr_vs_envs.png"
    fig.savefig(out, dpi=110)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--envs", type=int, nargs="+", default=[8, 32, 128])
    parser.add_argument("--minutes", type=float, default=10.0)
    parser.add_argument("--plot-only", action="store_true")
    args = parser.parse_args()
    if not args.plot_only:
        if not (ROOT / "data" / UNSEEN / "queries.npz").is_file():
            pnmp("queries", "--scene", UNSEEN)
        for baseline in ("rrt_connect", "straight_line"):
            if not (ROOT / "metrics" / UNSEEN / f"{baseline}.json").is_file():
                pnmp("baseline", "--scene", UNSEEN, "--baseline", baseline)
        for n in args.envs:
            run_point(n, args.minutes)
    print(table(args.envs))
    print(f"wrote {plot(args.envs)}")


if __name__ == "__main__":
    main()
