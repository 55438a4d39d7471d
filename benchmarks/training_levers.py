"""Training levers side by side: SR against wall-clock training time for each lever of a YAML list.

Each lever (``benchmarks/training_levers.yaml``) trains in its own root ``runs/levers/<scene>/<slug>/``
(the project's ``data/<scene>`` linked in, its own MLflow store) with ``pnmp train`` for the file's
budget, snapshots every ``snapshot_every_s``, then ``pnmp progress``; a lever whose progress file is
already there is not rerun (delete its root to rerun it). Then one MLflow run ``levers/<file stem>``
in the project's store gets each lever's SR and field error at every snapshot (step = seconds of
training), the table ``reports/<scene>/<file stem>.md`` and the plot of every curve. ``--jobs 2``
trains two levers at once (side by side, in the same conditions; on 2 cores with OMP_NUM_THREADS=1). Usage:
python benchmarks/training_levers.py [benchmarks/training_levers.yaml] [--jobs N]
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def slug(name: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-")


def run_lever(scene: str, lever: dict, cfg: dict, root: Path) -> Path:
    """Train and evaluate one lever in ``root`` unless its progress file exists; returns that file."""
    progress = root / "metrics" / scene / f"{lever['method']}_progress.json"
    if progress.is_file():
        return progress
    (root / "data").mkdir(parents=True, exist_ok=True)
    link = root / "data" / scene
    if not link.exists():
        link.symlink_to(ROOT / "data" / scene)
    sets = {"train.epochs": 100_000, "train.time_budget_s": cfg["budget_s"],
            "train.snapshot_every_s": cfg["snapshot_every_s"], **lever.get("set", {})}
    args = [arg for key, value in sets.items() for arg in ("--set", f"{key}={value}")]
    env = {**os.environ, "PNMP_CONF_DIR": str(ROOT / "conf"), "MLFLOW_TRACKING_URI": "sqlite:///mlflow.db"}
    pnmp = [sys.executable, "-m", "pnmp_app.cli"]
    for command in (["train", *args], ["progress"]):
        subprocess.run([*pnmp, *command, "--scene", scene, "--method", lever["method"]], cwd=root, env=env,
                       check=True)
    return progress


def table(scene: str, rows: list[tuple[str, dict]]) -> str:
    lines = [f"Training levers on {scene}: success rate (field error |T - T_FMM|) at each snapshot, minutes of "
             "training", "", "| lever | snapshots | at the end | training steps |", "|---|---|---|---|"]
    for name, progress in rows:
        snaps = progress["snapshots"]
        cells = ", ".join(f"{s['train_time_s'] / 60:.0f}: {s['success_rate']:.3f} ({s['field_mae']:.3f})"
                          for s in snaps)
        last = snaps[-1]
        lines.append(f"| {name} | {cells} | {last['success_rate']:.3f} | {last['global_step']} |")
    return "\n".join(lines) + "\n"


def main() -> None:
    from pnmp_app.context import make_context
    from pnmp_app.tracking import log_metrics, stage_run
    from pnmp.atomic import atomic_path
    from pnmp.viz.comparison_plots import sr_vs_train_time_figure
    from pnmp.viz.save import save_png

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("levers", nargs="?", default=str(ROOT / "benchmarks" / "training_levers.yaml"))
    parser.add_argument("--jobs", type=int, default=1, help="levers trained at once")
    args = parser.parse_args()
    cfg = yaml.safe_load(Path(args.levers).read_text())
    scene = cfg["scene"]
    with ThreadPoolExecutor(max(1, args.jobs)) as pool:
        paths = list(pool.map(lambda lever: run_lever(scene, lever, cfg, ROOT / "runs" / "levers" / scene / slug(lever["name"])),
                              cfg["levers"]))
    rows = [(lever["name"], {**json.loads(path.read_text()), "label": lever["name"]})
            for lever, path in zip(cfg["levers"], paths)]
    ctx = make_context(scene)
    ctx.report_dir.mkdir(parents=True, exist_ok=True)
    study = Path(args.levers).stem   # the report's name: one study per YAML file
    out = ctx.report_dir / f"{study}.md"
    with atomic_path(out) as tmp:
        tmp.write_text(table(scene, rows))
    figure = save_png(sr_vs_train_time_figure([p for _, p in rows], f"{scene}, training levers"),
                      ctx.report_dir / f"{study}.png")
    with stage_run(ctx, study, method="levers",
                   params={"levers": json.dumps(cfg["levers"])}) as (client, run_id):
        for name, progress in rows:
            for snap in progress["snapshots"]:
                step = int(round(snap["train_time_s"]))
                log_metrics(client, run_id, {f"{slug(name)}.success_rate": snap["success_rate"],
                                             f"{slug(name)}.field_mae": snap["field_mae"]}, step=step)
        client.log_artifact(run_id, str(out), "reports")
        client.log_artifact(run_id, str(figure), "reports")
    print(table(scene, rows))
    print(f"wrote {out} and {figure}")


if __name__ == "__main__":
    main()
