"""Where numba keeps the compiled kernels (``cache=True``) of a copy of this package: one cache shared by
every copy. Numba's own user-directory locator files a kernel under a hash of its source folder's
absolute path, so each copy of the project (DVC runs a queued experiment in a temporary checkout) compiles
the kernels again, tens of seconds per stage process. This locator files it under the source's path within
its package (``pnmp/model/compiled/``), the layout of the package's own ``__pycache__`` folders, and numba
already keys each entry on a hash of the source's text, so a folder holds the kernels of every version
met. Chosen with ``NUMBA_CACHE_DIR=<folder>`` and
``NUMBA_CACHE_LOCATOR_CLASSES=pnmp.kernel_cache.PackagePathLocator``."""

from __future__ import annotations

import os
from pathlib import Path

from numba.core import config
from numba.core.caching import UserProvidedCacheLocator


def package_path(source: str | Path) -> Path:
    """The folder of ``source`` from its top-level package on: the folders above it that hold an
    ``__init__.py``, e.g. ``pnmp/model/compiled`` for ``.../pnmp/model/compiled/kernels.py``."""
    folder = Path(source).resolve().parent
    top = folder
    while (top.parent / "__init__.py").is_file():
        top = top.parent
    return folder.relative_to(top.parent)


class PackagePathLocator(UserProvidedCacheLocator):
    """Numba's ``NUMBA_CACHE_DIR`` locator with the kernels filed under :func:`package_path`."""

    def __init__(self, py_func, py_file):
        super().__init__(py_func, py_file)
        self._cache_path = os.path.join(config.CACHE_DIR, package_path(py_file))

