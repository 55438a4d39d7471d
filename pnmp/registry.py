"""Named plug-ins of one kind (scene generators, baselines, learned methods): each is a module of a package
that registers its function or class with ``@register("name")``; on a lookup, the package's module of that
name first (a plug-in named as its module costs only its own imports), else all of its modules, so a new
plug-in is one new file. Plug-ins from other installed packages come in through the
entry-point group given (``[project.entry-points."pnmp.methods"] name = "module:Class"``), as in
nerfstudio's method registry."""

from __future__ import annotations

import contextlib
import importlib
import importlib.metadata
import pkgutil
from typing import Any, Callable

from pnmp.errors import PnmpError


class Registry:
    """Plug-ins of one ``kind``: the modules of ``package``, imported on first lookup (None: those that the
    modules registering into it registered as they were imported), and those of the entry-point group."""

    def __init__(self, kind: str, package: str | None, entry_points: str | None = None):
        self.kind, self.package, self.entry_points = kind, package, entry_points
        self._items: dict[str, Any] = {}
        self._loaded = False

    def register(self, name: str) -> Callable[[Any], Any]:
        def deco(obj: Any) -> Any:
            self._items[name] = obj
            return obj

        return deco

    def _load(self) -> None:
        """Import the package's modules and load the entry points, once."""
        if self._loaded:
            return
        if self.package is not None:
            pkg = importlib.import_module(self.package)
            for mod in pkgutil.iter_modules(pkg.__path__):
                importlib.import_module(f"{self.package}.{mod.name}")
        if self.entry_points:
            for ep in importlib.metadata.entry_points(group=self.entry_points):
                try:
                    self._items.setdefault(ep.name, ep.load())
                except Exception as exc:   # a broken third-party plug-in must not hide the others
                    raise PnmpError(f"entry point {ep.name} = {ep.value} ({self.entry_points}): cannot be loaded: "
                                    f"{type(exc).__name__}: {exc}") from None
        self._loaded = True

    def names(self) -> list[str]:
        self._load()
        return sorted(self._items)

    def get(self, name: str, where: str) -> Any:
        """The plug-in ``name``, or a one-line error at ``where`` listing the known ones."""
        if name not in self._items and self.package is not None and name.isidentifier():
            with contextlib.suppress(ModuleNotFoundError):   # no module of that name: the full load below
                importlib.import_module(f"{self.package}.{name}")
        if name in self._items:
            return self._items[name]
        self._load()
        if name not in self._items:
            raise PnmpError(f"{where}: unknown {self.kind} {name!r} (known: {', '.join(sorted(self._items))})")
        return self._items[name]
