"""Stage ``compare``: every method's metrics on one scene, side by side, as Markdown, CSV and JSON, with a
success-rate-against-time plot, one figure of every method's paths and, where ``pnmp progress`` has run,
success rate against training time for every method with a progress file; all logged to MLflow."""

from __future__ import annotations

import json
import math
from itertools import combinations

import numpy as np

from pnmp_app.compare_rows import row_name, seen_row, trained_elsewhere
from pnmp_app.context import StageContext, result_name
from pnmp_app.seeds import aggregate_seeds
from pnmp_app.summary import csv_text, write_plot_data
from pnmp_app.tracking import stage_run
from pnmp.atomic import atomic_path, write_json
from pnmp.errors import PnmpError
from pnmp.planning.path_store import load_outcomes, load_paths
from pnmp.planning.significance import intervals_overlap, paired_p
from pnmp.viz.comparison_plots import all_paths_figure, sr_vs_time_figure, sr_vs_train_time_figure
from pnmp.viz.save import save_png

REFERENCE = "rrt_connect"   # the classical planner whose time and path length the others are compared with
COLUMNS = [  # (key in the metrics, header, scale, format)
    ("success_rate", "SR", 1, "{:.3f}"),
    ("success_rate_unfiltered", "SR unfiltered", 1, "{:.3f}"),
    ("hard_success_rate", "SR hard", 1, "{:.3f}"),
    ("hard_n_queries", "hard queries", 1, "{:.0f}"),
    ("time_s_mean", "time mean (ms)", 1e3, "{:.1f}"),
    ("time_s_std", "time std (ms)", 1e3, "{:.1f}"),
    ("time_s_median", "time median (ms)", 1e3, "{:.1f}"),
    ("time_s_median_raw", "time median unsmoothed (ms)", 1e3, "{:.1f}"),
    ("hard_time_s_median", "time median hard (ms)", 1e3, "{:.1f}"),
    ("length_mean", "length", 1, "{:.3f}"),
    ("length_mean_raw", "length unsmoothed", 1, "{:.3f}"),
    (f"length_ratio_to_{REFERENCE}", f"length / {REFERENCE}'s (both solve)", 1, "{:.2f}"),
    ("margin_mean", "safe margin", 1, "{:.4f}"),
    ("field_mae", "T error vs FMM", 1, "{:.4f}"),
    ("data_time_s", "data time (s)", 1, "{:.1f}"),
    ("train_time_s", "train time (s)", 1, "{:.0f}"),
    ("first_solution_time_s", "first solution (ms)", 1e3, "{:.1f}"),
    ("n_queries", "queries", 1, "{:.0f}"),
]
DATA_TIMES = {"sample": "sample_time_s", "label": "label_time_s", "fmm_data": "fmm_data_time_s"}
DERIVED = {"repair_": ("+repair", " + repair")}   # metrics prefix -> (method suffix, label suffix) of its own row
SHARED = ("field_mae", "data_time_s", "train_time_s")   # what a derived row shares with its method's row


def _read(path) -> dict:
    try:
        return json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise PnmpError(f"{path}: not a readable metrics file ({type(exc).__name__})") from None


def data_time(ctx: StageContext, stage: str, method: str) -> float:
    """What data stage ``stage`` cost for ``method``, from its stats file (NaN without one)."""
    path = ctx.stats_file(stage, method)
    return _read(path).get(DATA_TIMES[stage], math.nan) if path.is_file() else math.nan


def collect(ctx: StageContext, names: list[str], queries_file: str | None = None) -> list[dict]:
    """One row per method, in the order given (its results on the held-out queries, or on ``queries_file``:
    ``results`` names the files), a model of another scene's labelled unseen and followed on the held-out
    queries by its seen row where there is one (``pnmp_app.compare_rows``); data-generation time added to
    the learned methods."""
    rows = []
    for name in names:
        results = result_name(row_name(name), queries_file)
        path = ctx.metrics_file(results)
        if not path.is_file():
            again = f" --queries {queries_file}" if queries_file else ""
            raise PnmpError(f"{path}: no metrics for {name!r} (run its evaluate or baseline stage{again} first)")
        row = trained_elsewhere(ctx, {**_read(path), "method": name, "results": results})
        if "data_stages" in row and "trained_on" not in row:   # a model of another scene: not this scene's data
            row["data_time_s"] = sum(data_time(ctx, stage, name) for stage in row["data_stages"])
        seen = seen_row(ctx, row) if queries_file is None else None
        rows += [row, *derived_rows(row), *([seen] if seen else [])]
    reference = next((r for r in rows if r["method"] == REFERENCE and r.get("supported", True)), None)
    for row in rows:
        if reference and row.get("kind") == "learned" and "other_queries" not in row:
            row[f"time_ratio_to_{REFERENCE}"] = row["time_s_median"] / reference["time_s_median"]
    return rows


def query_outcomes(ctx: StageContext, rows: list[dict]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Method -> every query's (success, length), from the paths files (rows without one, and derived
    rows, have none)."""
    outcomes = {r["method"]: load_outcomes(ctx.paths_file(r["results"])) for r in rows
                if r.get("supported", True) and "results" in r and ctx.paths_file(r["results"]).is_file()}
    return {k: v for k, v in outcomes.items() if v is not None}


def add_length_ratios(rows: list[dict], outcomes: dict[str, tuple[np.ndarray, np.ndarray]]) -> None:
    """``length_ratio_to_<REFERENCE>``: a row's mean path length over the reference's on the queries both
    solve (``outcomes``, :func:`query_outcomes`; rows without one, and derived rows, get none), with
    ``both_solved``, how many queries that is."""
    if REFERENCE not in outcomes:
        return
    ref_ok, ref_length = outcomes[REFERENCE]
    for row in rows:
        if row["method"] in outcomes and row["method"] != REFERENCE and len(outcomes[row["method"]][0]) == len(ref_ok):
            ok, length = outcomes[row["method"]]
            both = ok & ref_ok
            row["both_solved"] = float(both.sum())
            if both.any():
                row[f"length_ratio_to_{REFERENCE}"] = float(length[both].mean() / ref_length[both].mean())


def paired_tests(rows: list[dict], outcomes: dict[str, np.ndarray]) -> list[dict]:
    """For every two rows with per-query outcomes on the same queries (a success, or a method's share of
    seeds that solved it): on how many queries each does better, the paired test's p-value
    (:func:`paired_p`: McNemar's exact test for single runs) and whether their SR intervals overlap."""
    by_method = {r["method"]: r for r in rows}
    tests = []
    for a, b in combinations([m for m in by_method if m in outcomes], 2):
        ok_a, ok_b = np.asarray(outcomes[a], float), np.asarray(outcomes[b], float)
        if len(ok_a) != len(ok_b):
            continue
        tests.append({"first": a, "second": b, "only_first": int((ok_a > ok_b).sum()),
                      "only_second": int((ok_a < ok_b).sum()), "p_value": paired_p(ok_a, ok_b),
                      "intervals_overlap": intervals_overlap(_interval(by_method[a]), _interval(by_method[b]))})
    return tests


def _interval(row: dict) -> tuple[float, float]:
    return row.get("success_rate_ci_low", math.nan), row.get("success_rate_ci_high", math.nan)


def ranking_note(rows: list[dict], tests: list[dict]) -> list[str]:
    """Which rows' SR intervals overlap the best row's (not ranked apart at this number of queries), and
    the paired tests as a table."""
    rated = [r for r in rows if r.get("supported", True) and "success_rate_ci_low" in r and "other_queries" not in r]
    if len(rated) < 2:
        return []
    best = max(rated, key=lambda r: r["success_rate"])
    tied = [r["label"] for r in rated if r is not best and intervals_overlap(_interval(r), _interval(best))]
    low, high = _interval(best)
    lines = ["", f"Highest SR: {best['label']}, {best['success_rate']:.3f} [{low:.2f}, {high:.2f}] (95 % Wilson "
                 f"interval). " + (f"Its interval overlaps those of {', '.join(tied)}: not ranked apart on these "
                                   f"queries." if tied else "No other row's interval overlaps it.")]
    if tests:
        labels = {r["method"]: r["label"] for r in rows}
        lines += ["", "Paired on the same queries (a sign-flip test of the per-query differences; for single runs "
                      "McNemar's exact test; p < 0.05: the two rows differ):", "",
                  "| first | second | queries the first does better | the second does better | p | intervals overlap |",
                  "|---|---|---|---|---|---|"]
        lines += [f"| {labels[t['first']]} | {labels[t['second']]} | {t['only_first']} | {t['only_second']} | "
                  f"{t['p_value']:.3g} | {'yes' if t['intervals_overlap'] else 'no'} |" for t in tests]
    return lines


def derived_rows(row: dict) -> list[dict]:
    """The rows a metrics file holds besides its own: for each prefix of :data:`DERIVED` with a
    ``<prefix>success_rate``, a row of the ``<prefix>`` metrics under their own names (e.g. the repairing
    planner, ``repair_*``: method ``<method>+repair``, label ``<label> + repair``)."""
    out = []
    for prefix, (method, label) in DERIVED.items():
        if f"{prefix}success_rate" in row:
            metrics = {k[len(prefix):]: v for k, v in row.items() if k.startswith(prefix)}
            out.append({**{k: row[k] for k in ("scene", "kind", "supported", "preset", *SHARED) if k in row},
                        **metrics, "method": row["method"] + method, "label": row["label"] + label})
    return out


def _cell(row: dict, key: str, scale: float, fmt: str) -> str:
    """The value, followed by its 95 % interval where the row holds one (``<key>_ci_low``, ``_high``)."""
    value = row.get(key)
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    low, high, std = row.get(f"{key}_ci_low"), row.get(f"{key}_ci_high"), row.get(f"{key}_std")
    spread = f" ± {fmt.format(std * scale)}" if std is not None else ""
    interval = f" [{low * scale:.2f}, {high * scale:.2f}]" if low is not None and high is not None else ""
    return fmt.format(value * scale) + spread + interval


def seeds_note(rows: list[dict]) -> list[str]:
    """Each row over several training seeds: its per-seed success rates, median times and training times."""
    lines = []
    for row in (r for r in rows if "seeds" in r):
        parts = [f"{header} " + ", ".join(fmt.format(v * scale) for v in row[f"{key}_per_seed"])
                 for key, header, scale, fmt in COLUMNS if f"{key}_per_seed" in row
                 and key in ("success_rate", "hard_success_rate", "time_s_median", "length_mean", "train_time_s")]
        lines.append(f"- {row['label']}, seeds {', '.join(map(str, row['seeds']))}: " + "; ".join(parts))
    return ["", "Rows over several training seeds give mean ± standard deviation; per seed:", *lines] if lines else []


def seen_note(rows: list[dict]) -> list[str]:
    """What the rows on another scene's queries (``other_queries``, a model's seen row) are."""
    seen = [r for r in rows if "other_queries" in r]
    return ["", "Rows marked seen: the same model and planner on the held-out queries of the scene it was "
                "trained on (" + "; ".join(f"{r['label']}: {int(r.get('n_queries', 0))} queries, "
                                           f"{int(r.get('hard_n_queries', 0))} hard" for r in seen) +
            "), other queries than the rest: no paired test and no ranking against them."] if seen else []


def query_note(queries: dict | None) -> list[str]:
    """What the query set is, from the ``queries`` stage's metrics file (nothing without one)."""
    if queries is None:
        return []
    cfg = queries["settings"]
    if cfg.get("hard_only"):
        return ["", f"Queries: only candidates whose straight segment fails the success check, "
                    f"{int(queries['queries_candidates'])} of them decided, from {int(queries['candidates_drawn'])} "
                    f"candidates drawn; {cfg['queries_per_env']} per environment kept"
                    f"{' that ' + cfg['witness'] + ' connects' if cfg['feasible'] else ''}."]
    if not cfg["feasible"]:
        return ["", f"Queries unfiltered: the first {cfg['queries_per_env']} candidates per environment (both ends "
                    f"with clearance {cfg['clearance']:g})."]
    return ["", f"Queries: the first {cfg['queries_per_env']} candidates per environment that {cfg['witness']} connects "
                f"within {cfg['witness_params']['time_limit']:g} s ({int(queries['queries_dropped'])} of "
                f"{int(queries['queries_candidates'])} candidates dropped). SR unfiltered: on the first "
                f"{cfg['queries_per_env']} candidates per environment, the {int(queries['queries_dropped_unfiltered'])} "
                f"dropped among them included (the query set before filtering)."]


def markdown_table(rows: list[dict], scene: str, queries: dict | None = None, tests: list[dict] = ()) -> str:
    head = ["method", *[c[1] for c in COLUMNS]]
    seen = " (the seen rows: on their training scene's)" if any("other_queries" in r for r in rows) else ""
    lines = [f"# {scene}: every method on the same {int(rows[0].get('n_queries', 0)) if rows else 0} queries{seen}",
             *query_note(queries), "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for row in rows:
        if not row.get("supported", True):
            lines.append(f"| {row['label']} | not applicable: {row['reason']} |" + " |" * (len(head) - 2))
            continue
        cells = [_cell(row, key, scale, fmt) for key, _, scale, fmt in COLUMNS]
        lines.append("| " + " | ".join([row["label"], *cells]) + " |")
    ratios = [f"{r['label']} {r[f'time_ratio_to_{REFERENCE}']:.3f}" for r in rows if f"time_ratio_to_{REFERENCE}" in r]
    if ratios:
        lines += ["", f"Median time per query relative to {REFERENCE} on the same queries: " + ", ".join(ratios) + "."]
    lines += seeds_note(rows)
    lines += seen_note(rows)
    lines += ranking_note(rows, list(tests))
    return "\n".join(lines) + "\n"


def csv_table(rows: list[dict], scene: str) -> str:
    """One line per row; ``queries_of``: the scene whose queries the row is on (another for a seen row)."""
    return csv_text(["method", "label", "kind", "queries_of", *[c[0] for c in COLUMNS]],
                    ([row["method"], row["label"], row.get("kind", ""), row.get("other_queries", scene),
                      *[row.get(c[0], "") for c in COLUMNS]] for row in rows))


def shown_queries(paths: dict[str, dict[int, tuple]], n: int = 4) -> list[int]:
    """The queries to draw: first those the straight line fails (the ones that need planning)."""
    if not paths:
        return []
    ids = sorted(next(iter(paths.values())))
    straight = paths.get("straight_line", {})
    hard = [q for q in ids if q in straight and not straight[q][1]]
    return (hard + [q for q in ids if q not in hard])[:n]


def table(ctx: StageContext, names: list[str], queries_file: str | None = None) -> tuple[list[dict], list[dict]]:
    """The comparison's rows (:func:`collect`, with length ratios and a method's seeds as one row) and the
    paired tests between the rows on the same queries."""
    rows = collect(ctx, names, queries_file)
    per_query = query_outcomes(ctx, rows)   # the paths files, read once
    add_length_ratios(rows, per_query)
    outcomes = {method: solved for method, (solved, _) in per_query.items()}
    rows = aggregate_seeds(rows, outcomes)   # a method run under several seeds: one row
    return rows, paired_tests(rows, outcomes)


def run(ctx: StageContext, names: list[str], queries_file: str | None = None,
        tags: dict[str, str] | None = None) -> list[dict]:
    """The comparison of ``names`` on the held-out queries (``reports/<scene>/``, with the pipeline's plot
    data and SR against training time), or on a user's ``queries_file`` (``reports/<scene>/<file stem>/``);
    its MLflow run also tagged with ``tags``."""
    rows, tests = table(ctx, names, queries_file)
    report = ctx.queries_report_dir(queries_file) if queries_file else ctx.report_dir
    supported = [r for r in rows if r.get("supported", True) and "other_queries" not in r]   # on these queries
    stats = ctx.stats_file("queries")
    queries = _read(stats) if stats.is_file() and queries_file is None else None
    on = f"queries from {queries_file}" if queries_file else "the held-out queries"
    note = f"every method on {ctx.scene.name} side by side, on {on}: {', '.join(r['label'] for r in rows)}"
    with stage_run(ctx, "compare", method="compare", note=note) as (client, run_id):
        for key, value in (tags or {}).items():
            client.set_tag(run_id, key, value)
        for suffix, text in (("md", markdown_table(rows, ctx.scene.name, queries, tests)), ("csv", csv_table(rows, ctx.scene.name))):
            with atomic_path(report / f"comparison.{suffix}") as tmp:
                tmp.write_text(text)
        write_json(report / "comparison.json", {"scene": ctx.scene.name, "queries": queries_file or "held-out",
                                                "methods": rows, "paired_tests": tests})
        save_png(sr_vs_time_figure(supported, ctx.scene.name), report / "sr_vs_time.png")
        if queries_file is None:
            progress = [_read(path) for path in ctx.progress_files()]
            write_plot_data(ctx, supported, progress)
            if progress:
                save_png(sr_vs_train_time_figure(progress, ctx.scene.name), report / "sr_vs_train_time.png")
        paths = {r["method"]: load_paths(ctx.paths_file(r["results"])) for r in supported
                 if "results" in r and ctx.paths_file(r["results"]).is_file()}
        queries = shown_queries(paths)
        if queries:
            labels = {r["method"]: r["label"] for r in supported}
            save_png(all_paths_figure(ctx.scene, 0, queries, paths, labels), report / "paths.png")
        for file in sorted(f for f in report.iterdir() if f.is_file()):
            client.log_artifact(run_id, str(file), "comparison")
    print((report / "comparison.md").read_text())
    return rows
