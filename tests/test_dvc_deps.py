"""Each DVC stage depends on exactly the code it runs: the stage's module of ``pipelines/`` with every module
it imports, transitively, as units (a file of ``pipelines/``, a top-level module of ``pnmp``, or a whole
subpackage of ``pnmp``, whose plug-in modules its registry imports by name), with ``pipelines/cli.py`` and what
it imports at its top level; read from the AST of every import statement (function-level ones included), and
compared with the ``deps`` of ``dvc.yaml``."""

from __future__ import annotations

import ast
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parent.parent
CODE = ("pnmp", "pipelines")


def _imported_names(path: Path, top_level_only: bool = False) -> set[str]:
    """The absolute module names (and module.name) that ``path`` imports."""
    rel = path.relative_to(REPO)
    package = ["pnmp_app" if rel.parts[0] == "pipelines" else "pnmp", *rel.parts[1:-1]]
    tree = ast.parse(path.read_text())
    nodes = tree.body if top_level_only else ast.walk(tree)
    out: set[str] = set()
    for node in nodes:
        if isinstance(node, ast.Import):
            out |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = ".".join(package[: len(package) - node.level + 1] + [node.module or ""]).rstrip(".") if node.level \
                else node.module
            out |= {base, *(f"{base}.{alias.name}" for alias in node.names)}
    return out


def _unit(name: str) -> str | None:
    """The dependency unit of an imported name, None outside the project's code."""
    parts = name.split(".")
    if len(parts) < 2:
        return None
    if parts[0] == "pnmp_app" and (REPO / "pipelines" / f"{parts[1]}.py").is_file():
        return f"pipelines/{parts[1]}.py"
    if parts[0] == "pnmp" and (REPO / "pnmp" / parts[1]).is_dir():
        return f"pnmp/{parts[1]}"
    if parts[0] == "pnmp" and (REPO / "pnmp" / f"{parts[1]}.py").is_file():
        return f"pnmp/{parts[1]}.py"
    return None


def _files(unit: str) -> list[Path]:
    path = REPO / unit
    return sorted(path.rglob("*.py")) if path.is_dir() else [path]


def code_units(module: str) -> set[str]:
    """The units that ``pnmp <stage>`` runs when the stage is ``pipelines/<module>.py``."""
    entry = REPO / "pipelines" / "cli.py"
    todo = [f"pipelines/{module}.py", *filter(None, map(_unit, _imported_names(entry, top_level_only=True)))]
    seen = {"pipelines/cli.py"}
    while todo:
        unit = todo.pop()
        if unit in seen:
            continue
        seen.add(unit)
        todo += [u for f in _files(unit) for u in filter(None, map(_unit, _imported_names(f))) if u not in seen]
    return seen


def test_every_stage_depends_on_the_code_it_runs_and_no_other():
    stages = yaml.safe_load((REPO / "dvc.yaml").read_text())["stages"]
    assert len(stages) >= 10
    wrong = []
    for name, stage in stages.items():
        body = stage.get("do", stage)
        module = body["cmd"].split()[1].replace("-", "_")   # pnmp <command> ...
        declared = {d for d in body["deps"] if isinstance(d, str) and d.startswith(CODE)}
        needed = code_units(module)
        if declared != needed:
            wrong.append(f"{name}: missing {sorted(needed - declared)}, not run {sorted(declared - needed)}")
    assert not wrong, "\n".join(wrong)


def test_the_units_follow_the_imports():
    """A stage that trains nothing does not depend on the training code; training does; every stage depends
    on the command line and the run context."""
    train, compare, sample = code_units("train"), code_units("compare"), code_units("sample")
    assert "pnmp/training" in train and "pipelines/lightning_log.py" in train
    assert "pnmp/training" not in compare | sample and "pnmp/baselines" not in sample
    assert {"pipelines/cli.py", "pipelines/context.py", "pnmp/config.py"} <= train & compare & sample
