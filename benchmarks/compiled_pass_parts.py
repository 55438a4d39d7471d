"""The parts of the compiled pass (``pnmp/model/compiled/kernels.py``) whose worth is measured, each against
its alternative in one process, rounds alternating: the hand-written float32 exp / log1p / sin / cos
(``float32_math``) against numba's own np.exp, np.log1p, np.sin, np.cos; and BLAS_ROWS (the rows from which
a layer is one BLAS product) at 1, 16 (the kernels'), 64 and never. Each variant is the kernels' source with
that one change, compiled into a temporary folder; each times tau and grad tau (``tau_and_gradient``) of
the same untrained cpu-preset network (64 Fourier features, 64 wide, 2 + 3 blocks). One JSON line per
variant, dimension and batch size: the median seconds per call. With ``--blas-threads``, instead, the
planner's one OpenBLAS thread (``one_blas_thread``) against none, OpenBLAS at 2 threads: a planner that
decides between steps (checked joins, every segment free) on 64 and 400 queries of the same network in
2-D, alternating. Run with one thread:

    OMP_NUM_THREADS=1 python benchmarks/compiled_pass_parts.py [--rounds 7] [--blas-threads]
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import pnmp.model.compiled.kernels as kernels
from pnmp.model.model_config import ModelConfig
from pnmp.model.network import TimeField
from pnmp.model.compiled.cpu_pass import CpuPass

MATH_IMPORT = "from pnmp.model.compiled.float32_math import exp_nonpositive, log1p_unit, sin_cos\n"
NUMBA_MATH = '''FLAGS = dict(cache=True, fastmath=True, error_model="numpy")
exp_nonpositive = njit(**FLAGS)(lambda y: np.exp(y))
log1p_unit = njit(**FLAGS)(lambda e: np.log1p(e))
sin_cos = njit(**FLAGS)(lambda z: (np.sin(z), np.cos(z)))
'''
BLAS_LINE = "BLAS_ROWS = 16\n"


def variants() -> dict[str, str]:
    """name -> the kernels' source with one change."""
    source = Path(kernels.__file__).read_text()
    assert MATH_IMPORT in source and BLAS_LINE in source
    out = {"as_is": source, "numba_math": source.replace(MATH_IMPORT, "").replace(
        "from numba import njit\n", "from numba import njit\n\n" + NUMBA_MATH)}
    for rows in (1, 64, 10**9):
        out[f"blas_rows_{rows}"] = source.replace(BLAS_LINE, f"BLAS_ROWS = {rows}\n")
    return out


def load(name: str, source: str, folder: Path):
    path = folder / f"kernels_{name}.py"
    path.write_text(source)
    spec = importlib.util.spec_from_file_location(f"kernels_{name}", path)
    module = sys.modules[spec.name] = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


CFG = ModelConfig(fourier_features=64, fourier_std=1.0, encoder_width=64, encoder_blocks=2, generator_blocks=3)


def blas_threads(rounds: int) -> None:
    from contextlib import nullcontext

    import scipy.linalg.cython_blas  # noqa: F401  (the OpenBLAS numba's np.dot calls, loaded)
    from threadpoolctl import ThreadpoolController

    import pnmp.planning.planner as planner
    from pnmp.planning.planner_config import PlannerSpec

    field = TimeField(2, 1, CFG).eval()
    spec = PlannerSpec(beta=0.03, d_g=0.05, max_iters=100,
                       join={"straight_first": False, "checked": True, "line_of_sight_every": 0})
    free = lambda a, b, e: np.ones(len(a), bool)  # noqa: E731
    juggling = planner.one_blas_thread
    rng = np.random.default_rng(0)
    with ThreadpoolController().select(internal_api="openblas").limit(limits=2):
        for n in (64, 400):
            xs, xg = rng.uniform(-0.45, 0.45, (2, n, 2))
            env = np.zeros(n, np.int64)
            times = {"one_blas_thread": [], "none": []}
            for _ in range(rounds + 1):
                for name, ctx in (("one_blas_thread", juggling), ("none", lambda n: nullcontext())):
                    planner.one_blas_thread = ctx
                    t0 = time.perf_counter()
                    planner.plan(field, xs, xg, env, spec, free)
                    times[name].append((time.perf_counter() - t0) / n)
            planner.one_blas_thread = juggling
            for name, t in times.items():
                print(json.dumps({"benchmark": "compiled_pass_parts", "variant": name, "queries": n,
                                  "per_query_s": round(float(np.median(t[1:])), 8),
                                  "vs_one_blas_thread": round(float(np.median(t[1:]) / np.median(
                                      times["one_blas_thread"][1:])), 3)}), flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--blas-threads", action="store_true", help="time one_blas_thread against none instead")
    args = parser.parse_args()
    if args.blas_threads:
        blas_threads(args.rounds)
        return
    cfg = CFG
    with tempfile.TemporaryDirectory() as tmp:
        modules = {name: load(name, src, Path(tmp)) for name, src in variants().items()}
        for dim in (3, 6):
            weights = CpuPass(TimeField(dim, 1, cfg).eval()).weights
            rng = np.random.default_rng(dim)
            for n in (1, 8, 64, 256, 1024):
                xs, xg = rng.uniform(-0.5, 0.5, (2, n, dim)).astype(np.float32)
                env = np.zeros(n, np.int64)
                calls = max(3, 2000 // n)
                times: dict[str, list[float]] = {name: [] for name in modules}
                for m in modules.values():
                    m.tau_and_gradient(xs, xg, env, *weights)   # compile, warm up
                for _ in range(args.rounds):
                    for name, m in modules.items():
                        t0 = time.perf_counter()
                        for _ in range(calls):
                            m.tau_and_gradient(xs, xg, env, *weights)
                        times[name].append((time.perf_counter() - t0) / calls)
                for name, t in times.items():
                    print(json.dumps({"benchmark": "compiled_pass_parts", "variant": name, "dim": dim, "queries": n,
                                      "median_s": round(float(np.median(t)), 8),
                                      "vs_as_is": round(float(np.median(t) / np.median(times["as_is"])), 3)}),
                          flush=True)


if __name__ == "__main__":
    main()
