"""Command ``pnmp grid``: the comparison of a grid of DVC experiments (``dvc exp run --queue`` with
``-S methods=...``, ``-S seeds=...``, ``-S scenes=...``, then ``dvc queue start -j N``), as one table per
scene.

Each finished experiment is a commit of DVC's (``refs/exps/...``) holding its metrics, outcome and
summary files (DVC commits the outputs it does not cache). The grid's results are those files of every
experiment named (default: every one of the project), gathered into ``grids/<name>/`` (a file two
experiments both hold, such as a baseline's on the shared queries, is taken from the first), and compared
there by the ``compare`` stage: a method under several seeds is one row (mean, std, per-seed values,
paired tests). The comparison's MLflow run, tagged ``grid=<name>``, holds the tables; the experiments'
own runs (tagged ``dvc_experiment`` by the stages) get the same ``grid`` tag, so the runs table filters the
grid with ``tags.grid = '<name>'``.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import yaml

from pnmp.atomic import atomic_path
from pnmp.errors import PnmpError
from pnmp_app.context import StageContext, make_context

GATHERED = ("metrics", "paths", "summary")   # the experiments' folders the comparison reads


def _git(root: Path, *args: str) -> str:
    out = subprocess.run(["git", *args], cwd=root, capture_output=True, text=True)
    if out.returncode != 0:
        raise PnmpError(f"git {' '.join(args[:2])}: {out.stderr.strip().splitlines()[-1] if out.stderr.strip() else 'failed'}")
    return out.stdout


def experiments(root: Path, names: list[str] | None = None) -> dict[str, str]:
    """Experiment name -> its commit, for the DVC experiments of the project at ``root`` (``names``, in
    that order; default every one, by name)."""
    listed = _git(root, "for-each-ref", "--format=%(refname) %(objectname)", "refs/exps/")
    found = dict(sorted((ref.rsplit("/", 1)[1], rev) for ref, rev in (line.split() for line in listed.splitlines())))
    if names is None:
        if not found:
            raise PnmpError("no DVC experiments in this project (queue them with `dvc exp run --queue -S ...`, "
                            "run them with `dvc queue start`)")
        return found
    missing = [n for n in names if n not in found]
    if missing:
        raise PnmpError(f"--experiment: no DVC experiment {missing[0]!r} (known: {', '.join(found) or 'none'})")
    return {n: found[n] for n in names}


def gather(root: Path, revs: dict[str, str], out: Path) -> list[dict]:
    """Write every file of :data:`GATHERED` of each experiment's commit under ``out`` (the first
    experiment's where two hold one); return each experiment's params (``params.yaml``)."""
    written: set[str] = set()
    params = []
    for name, rev in revs.items():
        params.append({"experiment": name, **(yaml.safe_load(_git(root, "show", f"{rev}:params.yaml")) or {})})
        for path in _git(root, "ls-tree", "-r", "--name-only", rev, "--", *GATHERED).splitlines():
            if path in written:
                continue
            data = subprocess.run(["git", "show", f"{rev}:{path}"], cwd=root, capture_output=True, check=True).stdout
            with atomic_path(out / path) as tmp:
                tmp.write_bytes(data)
            written.add(path)
    if not written:
        raise PnmpError(f"experiments {', '.join(revs)}: no results in them (did they run? `dvc queue status`)")
    return params


def rows_of(params: list[dict]) -> dict[str, list[str]]:
    """Scene -> the comparison's rows over the experiments: every experiment's methods under each of its
    seeds, then the expert methods, then the baselines, each in the order first seen."""
    kinds: dict[str, tuple[list[str], list[str], list[str]]] = {}
    for p in params:
        names = ([f"{m}.seed{k}" for m in p.get("methods", []) for k in p.get("seeds", [0])],
                 p.get("expert_methods", []), p.get("baselines", []))
        for scene in p.get("scenes", []):
            for have, new in zip(kinds.setdefault(scene, ([], [], [])), names):
                have += [n for n in new if n not in have]
    return {scene: [n for kind in lists for n in kind] for scene, lists in kinds.items()}


def tag_members(ctx: StageContext, experiment_names: list[str], grid: str) -> int:
    """Tag the MLflow runs of the grid's experiments (``dvc_experiment``) in the scene's experiment with
    ``grid``; how many."""
    from pnmp_app.tracking import Tracker, tracking_uri

    tracker = Tracker(tracking_uri())
    found = tracker.get_experiment_by_name(ctx.scene.name)
    if found is None:
        return 0
    runs = [run for name in experiment_names
            for run in tracker.search_runs([found.experiment_id], f"tags.dvc_experiment = '{name}'") or []]
    for run in runs:
        tracker.set_tag(run.info.run_id, "grid", grid)
    return len(runs)


def run(root: Path, grid: str, names: list[str] | None = None) -> dict[str, list[dict]]:
    """Compare the grid's experiments: ``grids/<grid>/reports/<scene>/comparison.*`` per scene."""
    from pnmp_app import compare

    revs = experiments(root, names)
    out = root / "grids" / grid
    params = gather(root, revs, out)
    tables = {}
    for scene, names_in_scene in rows_of(params).items():
        preset = next(p.get("preset", "cpu") for p in params if scene in p.get("scenes", []))
        ctx = make_context(scene, preset, None, [], root=out)
        tables[scene] = compare.run(ctx, names_in_scene, tags={"grid": grid})
        print(f"grid {grid}: {tag_members(ctx, list(revs), grid)} runs of experiments {', '.join(revs)} tagged grid={grid}")
    return tables
