"""e^y (y <= 0) and log(1 + e) (0 <= e <= 1) in float32 as straight-line arithmetic, for the compiled
passes' softplus layers: a loop over them vectorises (8 lanes with AVX2), where numba calls the C
library's scalar exp and log1p per element. Both are within 3e-7 relative of the exact functions
(``tests/test_planning_pass.py``). Inlined into numba kernels compiled with ``error_model="numpy"`` (a
division that may not raise is what lets such loops vectorise).
"""

from __future__ import annotations

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic

ONE, HALF, ZERO, TWO = np.float32(1), np.float32(0.5), np.float32(0), np.float32(2)
LOG2E = np.float32(1.4426950408889634)
LN2, LN2_HI, LN2_LO = np.float32(0.6931471805599453), np.float32(0.693359375), np.float32(-2.12194440e-4)
EXP_FLOOR = np.float32(-87.0)   # y is raised to it so that 2^n stays a normal float32: e^y <= e^-87 = 1.6e-38
# Cephes' expf polynomial: e^r = 1 + r + r^2 P(r) for |r| <= ln2 / 2
EXP_P = tuple(np.float32(c) for c in (1.9875691500e-4, 1.3981999507e-3, 8.3334519073e-3, 4.1665795894e-2,
                                      1.6666665459e-1, 5.0000001201e-1))
SQRT2_M1 = np.float32(0.41421356)


@intrinsic
def _float32_from_bits(typingctx, bits):
    """The float32 whose bit pattern is the int32 ``bits``."""
    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.FloatType())
    return types.float32(types.int32), codegen


@njit(cache=True, fastmath=True, error_model="numpy", inline="always")
def exp_nonpositive(y):
    """e^y for y <= 0: y = n ln2 + r with n = round(y / ln2) and r in two parts (Cody and Waite), e^r by
    Cephes' degree-6 polynomial, 2^n written into the exponent bits."""
    y = max(y, EXP_FLOOR)
    n = np.floor(y * LOG2E + HALF)
    r = y - n * LN2_HI - n * LN2_LO
    p = EXP_P[0]
    for c in EXP_P[1:]:
        p = p * r + c
    p = p * r * r + r + ONE
    return p * _float32_from_bits((np.int32(n) + np.int32(127)) << np.int32(23))


@njit(cache=True, fastmath=True, error_model="numpy", inline="always")
def log1p_unit(e):
    """log(1 + e) for 0 <= e <= 1: 1 + e = 2^k (1 + f) with k = 1 where e > sqrt 2 - 1 (then f = (e - 1) / 2,
    else f = e exactly, so small e keep their precision), and log(1 + f) = 2 atanh(s), s = f / (2 + f),
    |s| <= 0.172, by its series to s^9."""
    big = e > SQRT2_M1
    f = (e - ONE) * HALF if big else e
    k = LN2 if big else ZERO
    s = f / (TWO + f)
    z = s * s
    series = ONE + z * (np.float32(1 / 3) + z * (np.float32(1 / 5) + z * (np.float32(1 / 7) + z * np.float32(1 / 9))))
    return k + TWO * s * series
