"""Numba's kernels filed by their path within the package (pnmp/kernel_cache.py): two copies of a package in
different folders share one compiled kernel."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from pnmp.kernel_cache import package_path

KERNEL = "from numba import njit\n\n\n@njit(cache=True)\ndef plus_one(x):\n    return x + 1\n"
CALL = "from kpkg.sub.k import plus_one; plus_one(1); print(plus_one.stats.cache_hits and 'hit' or 'miss')"


def test_the_path_within_the_package_names_the_folder():
    import pnmp.model.compiled.kernels as kernels

    assert package_path(kernels.__file__) == Path("pnmp/model/compiled")


def test_a_kernel_compiled_in_one_copy_is_loaded_in_another(tmp_path):
    copies = [tmp_path / "a", tmp_path / "b" / "deeper"]
    for root in copies:
        (root / "kpkg" / "sub").mkdir(parents=True)
        (root / "kpkg" / "__init__.py").write_text("")
        (root / "kpkg" / "sub" / "__init__.py").write_text("")
        (root / "kpkg" / "sub" / "k.py").write_text(KERNEL)
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "kernels"),
           "NUMBA_CACHE_LOCATOR_CLASSES": "pnmp.kernel_cache.PackagePathLocator"}
    seen = [subprocess.run([sys.executable, "-c", CALL], cwd=root, env=env, capture_output=True, text=True,
                           timeout=120) for root in copies]
    assert [out.stdout.strip() for out in seen] == ["miss", "hit"], [out.stderr[-2000:] for out in seen]
    assert (tmp_path / "kernels" / "kpkg" / "sub").is_dir()
