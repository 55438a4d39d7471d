"""The comparison's rows: their names, the default set of a scene, and the rows of a model trained on
another scene (``evaluate --model``: results ``<method>@<training scene>``), labelled unseen or seen, with the
same model's row on its own training worlds' queries beside it.

A row name is a method or baseline name, or ``<method>@<training scene>``. Without ``-m``, a scene of the
pipeline (``params.yaml``'s ``scenes``) has the pipeline's rows then every model result of another scene in
its metrics folder; any other scene (a family's unseen worlds) has every result in its metrics folder:
learned rows, then the models of other scenes, then the baselines.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from pnmp.errors import PnmpError, short_repr
from pnmp.files import read_yaml
from pnmp.schema import NAME_PATTERN
from pnmp_app.context import StageContext, pipeline_rows

TRAINED_ON = "@"   # <method>@<training scene>
RESULT_KINDS = ("learned", "baseline")   # the metrics files that are rows (not a data stage's statistics)


def row_name(name: str) -> str:
    """``name`` when it is a row name (module docstring), else a one-line error naming ``--method``."""
    parts = name.split(TRAINED_ON)
    if len(parts) > 2 or not all(re.fullmatch(NAME_PATTERN, part) for part in parts):
        raise PnmpError(f"--method: {short_repr(name)} is not a name (letters, digits, '_', '.', '-', at most 100, "
                        f"not starting with '.' or '-'), nor <method>@<training scene> of two names")
    return name


def _held_out_result(path: Path) -> dict | None:
    """The metrics file's content when it is a row's result on the held-out queries, else None."""
    try:
        data = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError):
        return None
    ok = isinstance(data, dict) and data.get("kind") in RESULT_KINDS and data.get("queries") == "held-out"
    return data if ok else None


def scene_results(ctx: StageContext) -> list[str]:
    """Every result on the scene's held-out queries in its metrics folder: the learned rows, the models of
    other scenes (``<method>@<scene>``), then the baselines, each by name."""
    found = {p.stem: data for p in sorted(ctx.metrics_dir.glob("*.json")) if (data := _held_out_result(p))}
    order = {"learned": 0, "baseline": 2}
    return sorted(found, key=lambda n: (1 if TRAINED_ON in n else order[found[n]["kind"]], n))


def default_rows(ctx: StageContext, queries_file: str | None = None, params_file: str | Path = "params.yaml") -> list[str]:
    """The rows without ``-m`` (module docstring); on a user's ``queries_file``, the pipeline's rows."""
    params = read_yaml(Path(params_file)) if Path(params_file).is_file() else {}
    if queries_file is not None:
        return pipeline_rows(ctx.scene.name, params_file)
    if ctx.scene.name not in (params.get("scenes") or []):
        return scene_results(ctx)
    rows = pipeline_rows(ctx.scene.name, params_file)
    return rows + [n for n in scene_results(ctx) if TRAINED_ON in n and n not in rows]


def trained_elsewhere(ctx: StageContext, row: dict) -> dict:
    """A row of a model given by ``--model``, relabelled '<label> — trained on <scene>, unseen' (or 'seen'
    where that scene is this one); any other row as it is."""
    if row.get("trained_on") is None:
        return row
    seen = "seen" if row["trained_on"] == ctx.scene.name else "unseen"
    return {**row, "label": f"{row['label']} — trained on {row['trained_on']}, {seen}"}


def seen_row(ctx: StageContext, row: dict) -> dict | None:
    """The same model and planner on the held-out queries of the scene it was trained on, where it was
    evaluated there (``metrics/<that scene>/<method>@<that scene>.json`` with the same model file, or
    ``<method>.json`` when the model is the method's own there): a row on other queries (``other_queries``:
    that scene), so it has no per-query outcomes here. None for a row not of another scene's model."""
    family = row.get("trained_on")
    if not isinstance(family, str) or not re.fullmatch(NAME_PATTERN, family) or family == ctx.scene.name:
        return None
    method, model = row["method"].split(TRAINED_ON)[0], Path(row["model"]).resolve()
    own = (ctx.root / "models" / family / method / "model.pt").resolve()
    for name in (f"{method}{TRAINED_ON}{family}", method):
        data = _held_out_result(ctx.root / "metrics" / family / f"{name}.json")
        same = data is not None and (Path(data["model"]).resolve() == model if "model" in data else model == own)
        if same:
            return {**data, "method": f"{row['method']} (seen)", "other_queries": family,
                    "label": f"{data['label']} — trained on {family}, seen (its training worlds' queries)"}
    return None
