"""The unseen-worlds gate: `bellman_local` trained on a family, zero-shot and after a short adaptation, on the
1,000 feasible queries of ``c3d_unseen`` (100 worlds x 10), against RRT-Connect + simplify and the straight line.

Steps (a stage whose output is there is not rerun): the family ``runs/c3d_family<n>.yaml``
(``unseen_worlds.family_file``), its pairs and labels; ``pnmp train --method bellman_local`` on it for
``--minutes`` (the roadmap's build included); the unseen queries and both baselines; the family model
evaluated zero-shot (``--model``: ``bellman_local@c3d_family<n>``); the unseen worlds' own pairs and labels;
``--adapt-seconds`` of training on them from the family model (``--init-from``: ``bellman_local``, the unseen
scene's own model) and as long from scratch (``--seed 0``, the same config: ``bellman_local.seed0``), both
without the roadmap (its build alone takes minutes), each evaluated on the same queries. Every query is
also planned alone (``evaluate.single_query_samples``), smoothing included. Prints the table of
docs/results.md ("Unseen worlds", "The gate": with P-NTFields' row where ``unseen_worlds.py --envs <n>`` has
evaluated its model of the same family) and the gate's checks.
Usage: python benchmarks/unseen_gate.py [--envs 128] [--minutes 30] [--adapt-seconds 60]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from unseen_worlds import ROOT, UNSEEN, family_file, metrics, pnmp

METHOD = "bellman_local"
EVALUATE = ["--set", "field_error.sources_per_env=1", "--set", "evaluate.single_query_samples=1000"]
ADAPT = ["--set", "method.roadmap_nodes=null", "--set", "train.epochs=10000"]   # stopped by the time budget
GATE = {"sr": 0.95, "median_ms": 5.0, "encoding_ms": 100.0, "length_ratio": 1.2, "adapted_sr": 0.98}


def timed(*args: str) -> float:
    """Seconds of one ``pnmp`` command (its imports included)."""
    t0 = time.perf_counter()
    pnmp(*args)
    return time.perf_counter() - t0


def model_file(scene: str, name: str = METHOD) -> str:
    return f"models/{scene}/{name}/model.pt"


def run(n: int, minutes: float, adapt_s: float) -> None:
    family = family_file(n)
    name = f"c3d_family{n}"
    for stage, out in (("sample", "pairs.npz"), ("label", "labels.npz")):
        if not (ROOT / "data" / name / out).is_file():
            print(f"{stage} {name}: {timed(stage, '--scene', str(family)):.1f} s")
    if not (ROOT / model_file(name)).is_file():
        pnmp("train", "--scene", str(family), "--method", METHOD, "--set", "train.epochs=10000",
             "--set", f"train.time_budget_s={minutes * 60:g}")
    if not (ROOT / "data" / UNSEEN / "queries.npz").is_file():
        pnmp("queries", "--scene", UNSEEN)
    for baseline in ("rrt_connect", "straight_line"):
        if not (ROOT / "metrics" / UNSEEN / f"{baseline}.json").is_file():
            pnmp("baseline", "--scene", UNSEEN, "--baseline", baseline)
    if not (ROOT / "metrics" / UNSEEN / f"{METHOD}@{name}.json").is_file():
        pnmp("evaluate", "--scene", UNSEEN, "--method", METHOD, "--model", model_file(name), *EVALUATE)
    for stage, out in (("sample", "pairs.npz"), ("label", "labels.npz")):
        if not (ROOT / "data" / UNSEEN / out).is_file():
            print(f"{stage} {UNSEEN}: {timed(stage, '--scene', UNSEEN):.1f} s")
    budget = ["--set", f"train.time_budget_s={adapt_s:g}", *ADAPT]
    seed = ["--seed", "0"]
    for result, start, own in ((f"{METHOD}.seed0", seed, seed), (METHOD, ["--init-from", model_file(name)], [])):
        if not (ROOT / model_file(UNSEEN, result)).is_file():
            print(f"train {result}: {timed('train', '--scene', UNSEEN, '--method', METHOD, *budget, *start):.1f} s")
        if not (ROOT / "metrics" / UNSEEN / f"{result}.json").is_file():
            pnmp("evaluate", "--scene", UNSEEN, "--method", METHOD, *own, *EVALUATE)


def training(path: str) -> str:
    """``<epochs> epochs, <s> s`` from a model file's meta."""
    import torch

    meta = torch.load(ROOT / path, weights_only=True)["meta"]
    return f"{meta['epochs']} epochs, {meta['train_time_s']:.0f} s"


def lengths(name: str, reference: str = "rrt_connect") -> tuple[float, float]:
    """On the queries both solve: the mean per-query ratio of ``name``'s length to ``reference``'s, and the
    ratio of their mean lengths."""
    a, b = (np.load(ROOT / "paths" / UNSEEN / f"{r}.npz") for r in (name, reference))
    both = a["solved"] & b["solved"]
    return float(np.mean(a["length"][both] / b["length"][both])), float(a["length"][both].mean() / b["length"][both].mean())


def table(n: int, adapt_s: float) -> tuple[str, dict[str, float]]:
    """The Markdown table and the zero-shot and adapted values the gate checks."""
    name = f"c3d_family{n}"
    rows = [(f"`bellman_local` zero-shot ({n} worlds)", f"{METHOD}@{name}", model_file(name)),
            (f"`bellman_local` adapted {adapt_s:g} s (`--init-from`)", METHOD, model_file(UNSEEN)),
            (f"`bellman_local` from scratch {adapt_s:g} s", f"{METHOD}.seed0", model_file(UNSEEN, f"{METHOD}.seed0")),
            ("RRT-Connect + simplify", "rrt_connect", None), ("straight line", "straight_line", None)]
    if (ROOT / "metrics" / UNSEEN / f"pntfields_local@{name}.json").is_file():   # unseen_worlds.py's model of this family
        rows.insert(3, (f"P-NTFields, local features, zero-shot ({n} worlds; median of 100 queries)",
                        f"pntfields_local@{name}", model_file(name, "pntfields_local")))
    out = ["| method | training | SR | SR hard | median ms (hard) | encoding ms per world | T error | length / "
           "RRT-Connect's (mean ratio; ratio of means) |", "|" + "---|" * 8]
    for label, result, model in rows:
        m = metrics(UNSEEN, result)
        encoding = f"{1e3 * m['encoding_s']:.0f}" if "encoding_s" in m else ""
        error = f"{m['field_mae']:.3f}" if "field_mae" in m else ""
        ratio = "{:.3f}; {:.3f}".format(*lengths(result)) if model else ""   # the learned rows
        out.append(f"| {label} | {training(model) if model else ''} | {m['success_rate']:.3f} "
                   f"[{m['success_rate_ci_low']:.3f}, {m['success_rate_ci_high']:.3f}] | {m['hard_success_rate']:.3f} "
                   f"({int(m['hard_n_queries'])}) | {1e3 * m['time_s_median']:.2f} ({1e3 * m['hard_time_s_median']:.1f}) | "
                   f"{encoding} | {error} | {ratio} |")
    zero, adapted = metrics(UNSEEN, f"{METHOD}@{name}"), metrics(UNSEEN, METHOD)
    values = {"sr": zero["success_rate"], "median_ms": 1e3 * zero["time_s_median"],
              "encoding_ms": 1e3 * zero["encoding_s"], "length_ratio": lengths(f"{METHOD}@{name}")[1],
              "adapted_sr": adapted["success_rate"]}
    return "\n".join(out), values


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--envs", type=int, default=128, help="training worlds of the family")
    parser.add_argument("--minutes", type=float, default=30.0, help="the family model's training budget")
    parser.add_argument("--adapt-seconds", type=float, default=60.0, help="the adaptation's training budget")
    parser.add_argument("--table-only", action="store_true")
    args = parser.parse_args()
    if not args.table_only:
        run(args.envs, args.minutes, args.adapt_seconds)
    text, values = table(args.envs, args.adapt_seconds)
    print(text)
    for key, bound in GATE.items():
        met = values[key] >= bound if key.endswith("sr") else values[key] <= bound
        print(f"gate {key}: {values[key]:.3f} ({'>=' if key.endswith('sr') else '<='} {bound:g}): "
              f"{'met' if met else 'NOT met'}")


if __name__ == "__main__":
    main()
