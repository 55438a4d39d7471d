"""e^y (y <= 0), log(1 + e) (0 <= e <= 1) and sin z, cos z in float32 as straight-line arithmetic, for the
compiled passes' softplus layers and Fourier features: a loop over them vectorises (8 lanes with AVX2),
where numba calls the C library's scalar exp, log1p, sin and cos per element. The first two are within
3e-7 relative of the exact functions, sin and cos within 3e-7 absolute for |z| <= 1000
(``tests/test_compiled_pass.py``). Each is its own numba function with fast-math flags that exclude
reassociation, which would fold the two- and three-part constants of their argument reductions into one
(and lose up to 2.8e-5 in sin z at |z| = 1000); LLVM inlines them into a caller's loop with their own
flags. Called from kernels compiled with ``error_model="numpy"`` (a division that may not raise is what
lets such loops vectorise).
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
EXACT_STEPS = {"nnan", "ninf", "nsz", "arcp", "contract", "afn"}   # fastmath=True less "reassoc"
TWO_OVER_PI = np.float32(0.6366197723675814)
# pi / 2 in three parts of few significant bits (Cephes' sinf, doubled): n pi / 2 is exact in the first two
# for |n| < 2^15
HALF_PI_1, HALF_PI_2, HALF_PI_3 = np.float32(1.5703125), np.float32(4.837512969970703125e-4), \
    np.float32(7.54978995489188216e-8)
# Cephes' sinf and cosf polynomials in r^2 for |r| <= pi / 4
SIN_P = tuple(np.float32(c) for c in (-1.9515295891e-4, 8.3321608736e-3, -1.6666654611e-1))
COS_P = tuple(np.float32(c) for c in (2.443315711809948e-5, -1.388731625493765e-3, 4.166664568298827e-2))


@intrinsic
def _float32_from_bits(typingctx, bits):
    """The float32 whose bit pattern is the int32 ``bits``."""
    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.FloatType())
    return types.float32(types.int32), codegen


@njit(cache=True, fastmath=EXACT_STEPS, error_model="numpy")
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


@njit(cache=True, fastmath=EXACT_STEPS, error_model="numpy")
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


@njit(cache=True, fastmath=EXACT_STEPS, error_model="numpy")
def sin_cos(z):
    """(sin z, cos z): z = n pi / 2 + r with n = round(2 z / pi) and r in three parts (Cody and Waite),
    |r| <= pi / 4; sin r and cos r by Cephes' polynomials, swapped and negated by the quadrant n mod 4."""
    n = np.floor(z * TWO_OVER_PI + HALF)
    r = z - n * HALF_PI_1 - n * HALF_PI_2 - n * HALF_PI_3
    r2 = r * r
    ps, pc = SIN_P[0], COS_P[0]
    for c in SIN_P[1:]:
        ps = ps * r2 + c
    for c in COS_P[1:]:
        pc = pc * r2 + c
    sin_r = r + r * r2 * ps
    cos_r = ONE - HALF * r2 + r2 * r2 * pc
    q = np.int32(n) & np.int32(3)
    sin_z = cos_r if q & 1 else sin_r
    cos_z = sin_r if q & 1 else cos_r
    return (-sin_z if q & 2 else sin_z), (-cos_z if (q + 1) & 2 else cos_z)
