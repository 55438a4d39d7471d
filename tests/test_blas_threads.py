"""A planner that steps from Python runs a batch with one OpenBLAS thread and gives the libraries their
thread counts back; a few queries, and a descent in compiled calls, leave them as they are."""

from __future__ import annotations

import numpy as np
import pytest
from threadpoolctl import ThreadpoolController

from pnmp.model.model_config import ModelConfig
from pnmp.model.network import PerEnvironmentField, TimeField
from pnmp.model.compiled.blas_threads import one_blas_thread
from pnmp.model.compiled.kernels import BLAS_ROWS
from pnmp.planning.planner import plan
from pnmp.planning.planner_config import PlannerSpec


def _openblas_threads() -> list[int]:
    return [lib.get_num_threads() for lib in ThreadpoolController().select(internal_api="openblas").lib_controllers]


@pytest.fixture
def two_openblas_threads():
    """Every loaded OpenBLAS library at 2 threads (the suite runs them at one), as a user's process has them."""
    import scipy.linalg.cython_blas  # noqa: F401  (the library numba's np.dot calls, loaded)

    with ThreadpoolController().select(internal_api="openblas").limit(limits=2):
        assert _openblas_threads() and set(_openblas_threads()) == {2}
        yield


@pytest.mark.parametrize("field_type, queries, checked, inside", [
    (TimeField, BLAS_ROWS, True, 1), (TimeField, BLAS_ROWS - 1, True, 2), (TimeField, BLAS_ROWS, False, 2),
    (PerEnvironmentField, BLAS_ROWS, False, 1)])
def test_a_batch_plans_with_one_openblas_thread_and_gives_the_counts_back(two_openblas_threads, field_type, queries,
                                                                          checked, inside):
    """The thread counts seen from the planner's segment test, called while it plans. ``checked`` joins
    make the planner decide between steps, and a field of one network per environment has no single
    compiled pass: both step from Python."""
    seen = []

    def segment_free(a: np.ndarray, b: np.ndarray, env: np.ndarray) -> np.ndarray:
        seen.extend(_openblas_threads())
        return np.ones(len(a), bool)

    rng = np.random.default_rng(0)
    starts, goals = rng.uniform(-0.4, 0.4, (2, queries, 2))
    cfg = ModelConfig(fourier_features=8, encoder_width=8, encoder_blocks=1, generator_blocks=1)
    model = field_type(2, 2, cfg).eval()
    spec = PlannerSpec(beta=0.03, d_g=0.05, max_iters=3, join={"checked": checked})
    plan(model, starts, goals, np.arange(queries) % 2, spec, segment_free)
    assert seen and set(seen) == {inside}
    assert set(_openblas_threads()) == {2}


def test_the_counts_come_back_when_the_block_raises(two_openblas_threads):
    with pytest.raises(RuntimeError), one_blas_thread(BLAS_ROWS):
        assert set(_openblas_threads()) == {1}
        raise RuntimeError
    assert set(_openblas_threads()) == {2}
