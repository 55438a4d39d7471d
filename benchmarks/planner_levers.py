"""The planner's levers on trained fields: every learned method's model of a scene planned with each
planner variant on the evaluate stage's held-out queries, judged by the shared success check.

Variants, each adding to the one before, on the scene's own planner (its beta and d_g): the gradient
step rule, no restarts, no line of sight; joining by checked segments only; + line-of-sight joins every 5 iterations; + stall restarts
(window 50, jumps of 15 steps); + lookahead steps (the Bellman rule on S*, 8 directions); + the
training's step (beta 0.1, `bellman`'s shortest, d_g 0.15, 5 pieces, jumps of 1.5 steps: the same 0.15);
+ free steps (only candidates along free segments: `bellman`'s planner). Writes
``reports/<scene>/planner_levers.md`` and logs it, with one metric per method and variant, to an MLflow run
``planner_levers`` in the scene's experiment. Usage:
python benchmarks/planner_levers.py --scene maze4 -m pntfields -m bellman
"""

from __future__ import annotations

import argparse
import time

LEVERS = {   # changes to the planner's settings (docs/reference.md, "How the neural planner answers a query")
    "gradient": {"step": {"rule": "gradient"}, "join": {"checked": False, "line_of_sight_every": 0}, "restart": None},
    "checked": {"join": {"checked": True}},
    "+ line of sight": {"join": {"line_of_sight_every": 5}},
    "+ stall restarts": {"restart": {"window": 50, "jump": 15.0}},
    "+ lookahead": {"step": {"rule": "lookahead", "directions": 8, "pieces": 4}},
    "+ training's step": {"beta": 0.1, "d_g": 0.15, "step": {"pieces": 5}, "restart": {"jump": 1.5}},
    "+ free steps": {"step": {"free_only": True}},
}


def cumulative(levers: dict[str, dict]) -> dict[str, dict]:
    """Each lever's variant: the changes of every lever up to it."""
    from pnmp.planning.planner_config import merged

    out, so_far = {}, {}
    for name, change in levers.items():
        so_far = merged(so_far, change)
        out[name] = so_far
    return out


def main() -> None:
    from pnmp_app.context import make_context
    from pnmp_app.trained import device
    from pnmp_app.evaluate import query_set, run_planner
    from pnmp_app.tracking import log_metrics, stage_run
    from pnmp.atomic import atomic_path
    from pnmp.model.checkpoint import load_time_field
    from pnmp.planning.evaluation import evaluate_neural

    variants = cumulative(LEVERS)
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--scene", default="maze4")
    parser.add_argument("-m", "--method", action="append", required=True)
    args = parser.parse_args()
    ctx = make_context(args.scene)
    queries = query_set(ctx, None)
    rows = ["| field | " + " | ".join(variants) + " |", "|---" * (len(variants) + 1) + "|"]
    metrics = {}
    for method in args.method:
        mctx = make_context(args.scene, method=method)
        field, _ = load_time_field(mctx.model_file, device())
        cells = []
        for name, change in variants.items():
            t0 = time.perf_counter()
            ev = evaluate_neural(ctx.scene, field, queries, run_planner(ctx).changed(change), 0)
            sr = ev.metrics["success_rate"]
            cells.append(f"{sr:.3f}")
            key = name.replace("+ ", "").replace(" ", "_")
            metrics[f"{method}.{key}.success_rate"] = sr
            print(f"{method:>12} {name:>18}: SR {sr:.3f} reached {ev.metrics['reached_rate']:.3f} "
                  f"({time.perf_counter() - t0:.0f} s)", flush=True)
        rows.append(f"| {method} | " + " | ".join(cells) + " |")
    out = ctx.report_dir / "planner_levers.md"
    with atomic_path(out) as tmp:
        tmp.write_text(f"Planner levers on {args.scene} ({len(queries['env'])} queries), success rate\n\n"
                       + "\n".join(rows) + "\n")
    with stage_run(ctx, "planner_levers", method="+".join(args.method)) as (client, run_id):
        log_metrics(client, run_id, metrics)
        client.log_artifact(run_id, str(out), "reports")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
