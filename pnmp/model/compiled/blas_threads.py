"""One BLAS thread while the planner runs.

The compiled passes (``pnmp.model.compiled``) multiply from BLAS_ROWS to a few thousand rows by 64- or
128-wide layers through numba's np.dot, which calls scipy's OpenBLAS. Called back to back, its threads help
a little; called between the planner's own Python steps, they fall asleep in each pause and waking them
costs more than they gain (docs/results.md, "The compiled backend's parts"). :func:`one_blas_thread` sets
every OpenBLAS library the process has loaded (scipy's, and numpy's, which the planner's numpy hardly uses)
to one thread and gives each its count back afterwards. A BLAS of another kind (MKL, BLIS) is left as it
is, and so are torch's own threads, which its pass for large batches uses.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from functools import cache

from pnmp.model.compiled.kernels import BLAS_ROWS


@cache
def _openblas() -> tuple:
    """threadpoolctl's controllers of the OpenBLAS libraries loaded, scipy's first loaded here (numba's
    np.dot takes it from ``scipy.linalg.cython_blas``); found once per process."""
    import scipy.linalg.cython_blas  # noqa: F401
    from threadpoolctl import ThreadpoolController

    return tuple(ThreadpoolController().select(internal_api="openblas").lib_controllers)


@contextmanager
def one_blas_thread(queries: int) -> Iterator[None]:
    """Every loaded OpenBLAS library at one thread inside the block, at its own count again after it, for a
    batch of at least BLAS_ROWS ``queries``; fewer make few BLAS products, and the change would cost them
    more (10-40 us) than it saves."""
    if queries < BLAS_ROWS:
        yield
        return
    changed = [(lib, n) for lib in _openblas() if (n := lib.get_num_threads()) != 1]
    for lib, _ in changed:
        lib.set_num_threads(1)
    try:
        yield
    finally:
        for lib, n in changed:
            lib.set_num_threads(n)
