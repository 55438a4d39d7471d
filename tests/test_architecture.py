"""The library's boundary: the import graph of pnmp's first-level subpackages and modules, from the AST of
every import statement (function-level ones included), has no cycle, and pnmp imports no MLflow, Typer or
application code."""

from __future__ import annotations

import ast
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "pnmp"


def _imported(path: Path, package: list[str]) -> Iterator[str]:
    """Absolute names of the modules (and of the names from them) that ``path``, a module of the package
    ``package`` (its dotted parts), imports."""
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = ".".join([*package[: len(package) - node.level + 1], node.module or ""]) if node.level \
                else node.module
            yield from (f"{base.rstrip('.')}.{alias.name}" for alias in node.names)


def import_graph(package: Path = PACKAGE) -> dict[str, dict[str, Path]]:
    """first-level unit -> {unit it imports: one file that does}, units being pnmp's subpackages and
    top-level modules."""
    units = {p.stem for p in package.iterdir() if p.suffix == ".py" or (p / "__init__.py").is_file()} - {"__init__"}
    graph: dict[str, dict[str, Path]] = {u: {} for u in units}
    for path in sorted(package.rglob("*.py")):
        inside = path.relative_to(package)
        unit = inside.parts[0].removesuffix(".py")
        if unit not in units:
            continue
        for name in _imported(path, ["pnmp", *inside.parent.parts]):
            parts = name.split(".")
            if parts[0] == "pnmp" and len(parts) > 1 and parts[1] in units and parts[1] != unit:
                graph[unit].setdefault(parts[1], path.relative_to(package.parent))
    return graph


def find_cycle(graph: dict[str, dict[str, Path]]) -> list[str] | None:
    """One cycle [a, b, ..., a] by depth-first search, or None."""
    state: dict[str, str] = {}   # "open" while on the stack, "done" after
    stack: list[str] = []

    def visit(u: str) -> list[str] | None:
        state[u] = "open"
        stack.append(u)
        for v in sorted(graph[u]):
            if state.get(v) == "open":
                return stack[stack.index(v):] + [v]
            if v not in state and (cycle := visit(v)):
                return cycle
        stack.pop()
        state[u] = "done"
        return None

    for u in sorted(graph):
        if u not in state and (cycle := visit(u)):
            return cycle
    return None


def test_first_level_import_graph_has_no_cycle():
    graph = import_graph()
    assert {"planning", "data", "baselines", "grid"} <= graph.keys()
    assert graph["baselines"], "the graph holds pnmp's imports"
    cycle = find_cycle(graph)
    assert cycle is None, "import cycle " + " -> ".join(cycle) + ": " + ", ".join(
        f"{a} -> {b} in {graph[a][b]}" for a, b in zip(cycle, cycle[1:]))


def module_graph(package: Path = PACKAGE) -> dict[str, dict[str, int]]:
    """module -> {module of pnmp it imports: the line}, every module of the package (a package's
    ``__init__`` by the package's name), with the imports under ``TYPE_CHECKING`` too."""
    modules = {}
    for path in sorted(package.rglob("*.py")):
        parts = ["pnmp", *path.relative_to(package).with_suffix("").parts]
        modules[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    graph: dict[str, dict[str, int]] = {}
    for name, path in modules.items():
        inside = path.relative_to(package).parent.parts
        graph[name] = {}
        for imported in _imported(path, ["pnmp", *inside]):
            while imported not in modules and "." in imported:   # ``from pnmp.x import f``: the module pnmp.x
                imported = imported.rsplit(".", 1)[0]
            if imported in modules and imported != name:
                graph[name].setdefault(imported, 1)
    return graph


def test_no_module_imports_itself_through_others():
    """No import circle between any two modules (a package and its own modules included)."""
    graph = module_graph()
    assert len(graph) > 90 and graph["pnmp.planning.planner"], "the graph holds every module's imports"
    cycle = find_cycle(graph)
    assert cycle is None, "import cycle " + " -> ".join(cycle)


def test_planning_and_geometry_stand_below_what_they_must_not_know():
    """The planner and its checks use the OMPL wrapper and the grids, not the baselines or the training
    data; the geometry knows no robot."""
    graph = module_graph()
    rules = {"pnmp.planning.": ("pnmp.baselines", "pnmp.data", "pnmp.training", "pnmp.methods"),
             "pnmp.geometry.": ("pnmp.robots", "pnmp.planning", "pnmp.baselines"),
             "pnmp.baselines.": ("pnmp.planning.planner", "pnmp.training", "pnmp.methods")}
    wrong = [f"{module} imports {imported}" for module, imports in graph.items() for prefix, banned in rules.items()
             if module.startswith(prefix) for imported in imports if imported.startswith(banned)]
    assert not wrong, wrong
    assert "pnmp.ompl_planning" in graph["pnmp.planning.feasible"] and "pnmp.ompl_planning" in graph["pnmp.planning.repair"]


def test_module_file_names_say_what_they_hold():
    """No two modules of the library share a file name (``arm.py`` in three folders said little)."""
    names: dict[str, list[str]] = {}
    for path in PACKAGE.rglob("*.py"):
        if path.name != "__init__.py":
            names.setdefault(path.name, []).append(str(path.relative_to(PACKAGE)))
    assert len(names) > 80
    assert {n: p for n, p in names.items() if len(p) > 1} == {}


def test_the_library_imports_no_tracking_cli_or_application_code():
    """Every module of pnmp imports with mlflow, typer and the application package blocked."""
    script = (
        "import importlib, pkgutil, sys\n"
        "for name in ('mlflow', 'typer', 'pnmp_app'):\n"
        "    sys.modules[name] = None\n"
        "import pnmp\n"
        "for m in pkgutil.walk_packages(pnmp.__path__, 'pnmp.'):\n"
        "    importlib.import_module(m.name)\n"
        "print(sum(1 for k in sys.modules if k.startswith('pnmp.')))\n"
    )
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert int(out.stdout.split()[-1]) > 40   # every module was imported
