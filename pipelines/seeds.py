"""Training seeds: a learned method trained once per seed on the same data and queries, its results under
``<method>.seed<K>``, and the comparison's rows of a method over its seeds.

A seed K sets the network's initialisation and Fourier features (``model.seed``) and the order of the
training batches (``train.seed``, Lightning's ``seed_everything``); the pairs, labels and queries are the
scene's, shared by every seed, so two seeds differ by their training alone.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections import defaultdict

import numpy as np

from pnmp.planning.significance import wilson_interval
from pnmp_app.context import StageContext

SEEDED = re.compile(r"(?P<method>.+)\.seed(?P<seed>\d+)(?P<derived>\+\w+)?")   # derived: a row of its own (+repair)
AGGREGATED = ("success_rate", "hard_success_rate", "success_rate_unfiltered", "time_s_median", "time_s_mean",
              "hard_time_s_median", "length_mean", "length_mean_raw", "margin_mean", "field_mae", "train_time_s",
              "time_s_batched_per_query")   # the metrics a method's row gives as mean and std over its seeds


def _number(value: object) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def seeded_name(method: str, seed: int) -> str:
    return f"{method}.seed{seed}"


def split_seed(name: str) -> tuple[str, int | None]:
    """(method, seed) of a row ``<method>.seed<K>`` (or ``<method>.seed<K>+repair``: method
    ``<method>+repair``); (name, None) for any other."""
    match = SEEDED.fullmatch(name)
    return (match["method"] + (match["derived"] or ""), int(match["seed"])) if match else (name, None)


def with_seed(ctx: StageContext, seed: int) -> StageContext:
    """``ctx`` for the method's run of training seed ``seed``: its results under ``<method>.seed<seed>``."""
    run = ctx.run
    method = run.method.model_copy(update={"name": seeded_name(ctx.method, seed)})
    run = run.model_copy(update={"method": method, "model": run.model.model_copy(update={"seed": seed}),
                                 "train": run.train.model_copy(update={"seed": seed})})
    return dataclasses.replace(ctx, run=run)


def aggregate_seeds(rows: list[dict], outcomes: dict[str, np.ndarray]) -> list[dict]:
    """``rows`` with the rows of each method run under several seeds (``<method>.seed<K>``, in the order
    first seen) replaced by one: the mean of each :data:`AGGREGATED` metric over the seeds, its standard
    deviation (``<key>_std``) and per-seed values (``<key>_per_seed``), ``seeds``; its success-rate interval is
    the Wilson interval of the mean rate on the n queries (the spread over seeds is the std); its drawn
    paths are the first seed's. Its per-query outcome is the share of seeds that solved each query (added
    to ``outcomes`` under the aggregated row's method)."""
    groups: dict[str, list[dict]] = defaultdict(list)
    for row in rows:
        method, seed = split_seed(row["method"])
        if seed is not None:
            groups[method].append(row)
    out, done = [], set()
    for row in rows:
        method, seed = split_seed(row["method"])
        if seed is None or len(groups[method]) < 2:
            out.append(row)
            continue
        if method in done:
            continue
        done.add(method)
        members = groups[method]
        merged = {k: v for k, v in members[0].items() if not _number(v)}
        merged.update(method=method, seeds=[split_seed(m["method"])[1] for m in members])
        for key in (k for k, v in members[0].items() if _number(v)):
            values = [m.get(key, math.nan) for m in members]
            if not all(_number(v) and not math.isnan(v) for v in values):
                continue
            merged[key] = float(np.mean(values))
            if key in AGGREGATED:
                merged[f"{key}_std"] = float(np.std(values, ddof=1))
                merged[f"{key}_per_seed"] = [float(v) for v in values]
        n = int(members[0].get("n_queries", 0))
        if "success_rate" in merged and n:
            merged["success_rate_ci_low"], merged["success_rate_ci_high"] = wilson_interval(
                round(merged["success_rate"] * n), n)
        solved = [outcomes[m["method"]] for m in members if m["method"] in outcomes]
        if len(solved) == len(members) and len({len(s) for s in solved}) == 1:
            outcomes[method] = np.mean(solved, axis=0)
        out.append(merged)
    return out
