"""Named plug-ins of one kind (scene generators, baselines): each is a module of a package that registers
its function or class with ``@register("name")``; the package's modules are imported on first lookup, so a
new plug-in is one new file."""

from __future__ import annotations

import importlib
import pkgutil
from typing import Any, Callable

from pnmp.errors import PnmpError


class Registry:
    def __init__(self, kind: str, package: str):
        self.kind, self.package = kind, package
        self._items: dict[str, Any] = {}

    def register(self, name: str) -> Callable[[Any], Any]:
        def deco(obj: Any) -> Any:
            self._items[name] = obj
            return obj

        return deco

    def get(self, name: str, where: str) -> Any:
        """The plug-in ``name``, or a one-line error at ``where`` listing the known ones."""
        pkg = importlib.import_module(self.package)
        for mod in pkgutil.iter_modules(pkg.__path__):
            importlib.import_module(f"{self.package}.{mod.name}")
        if name not in self._items:
            raise PnmpError(f"{where}: unknown {self.kind} {name!r} (known: {', '.join(sorted(self._items))})")
        return self._items[name]
