"""What `dvc metrics show` and `dvc plots show` read: per scene, one small file of headline numbers per
method or baseline (one row each in `dvc metrics show`), and the comparison's data series as CSV (success
rate per method; success rate against training time)."""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from pnmp.atomic import atomic_path, write_json
from pnmp_app.context import StageContext

HEADLINE = (  # (key in the metrics, key in the summary, scale)
    ("success_rate", "success_rate", 1.0),
    ("success_rate_ci_low", "success_rate_ci_low", 1.0),
    ("success_rate_ci_high", "success_rate_ci_high", 1.0),
    ("hard_success_rate", "hard_success_rate", 1.0),
    ("time_s_median", "time_ms_median", 1e3),
    ("length_mean", "length_mean", 1.0),
)


def headline(metrics: dict[str, Any]) -> dict[str, float]:
    """The headline numbers of a metrics dict, median time in milliseconds; a missing or NaN value is left out."""
    out = {}
    for key, name, scale in HEADLINE:
        value = metrics.get(key)
        if isinstance(value, (int, float)) and not math.isnan(value):
            out[name] = round(float(value) * scale, 4)
    return out


def write_summary(ctx: StageContext, name: str, metrics: dict[str, Any]) -> None:
    """``summary/<scene>/<name>.json``: :func:`headline` of ``metrics`` (empty for a baseline that does not
    apply to the scene)."""
    write_json(ctx.summary_file(name), headline(metrics))


def csv_text(header: list[str], rows: Iterable[list[Any]]) -> str:
    """A CSV table: the header line, then one line per row."""
    out = io.StringIO()
    writer = csv.writer(out)
    writer.writerow(header)
    writer.writerows(rows)
    return out.getvalue()


def _write_csv(path: Path, header: list[str], rows: Iterable[list[Any]]) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(csv_text(header, rows))


def write_plot_data(ctx: StageContext, rows: list[dict], progress: list[dict]) -> None:
    """``summary/<scene>/success_rate.csv`` (label, success rate, median time in ms per supported row) and
    ``summary/<scene>/sr_vs_train_time.csv`` (label, training minutes, success rate): every training
    snapshot of ``progress`` and, for every learned row, its final model."""
    supported = [r for r in rows if r.get("supported", True) and "success_rate" in r]
    _write_csv(ctx.summary_dir / "success_rate.csv", ["method", "success_rate", "time_ms_median"],
               ([r["label"], r["success_rate"], round(r["time_s_median"] * 1e3, 4)] for r in supported))
    points = [[p["label"], round(s["train_time_s"] / 60, 3), s["success_rate"]] for p in progress for s in p["snapshots"]]
    points += [[r["label"], round(r["train_time_s"] / 60, 3), r["success_rate"]] for r in supported
               if r.get("kind") == "learned" and not math.isnan(r.get("train_time_s", math.nan))]
    _write_csv(ctx.summary_dir / "sr_vs_train_time.csv", ["method", "train_minutes", "success_rate"],
               sorted(points, key=lambda p: (p[0], p[1])))
