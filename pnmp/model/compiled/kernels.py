"""tau and its gradient at both ends, compiled for the CPU with numba: one call per planner iteration
instead of a hundred tensor operations. A layer of a few rows is a loop; of BLAS_ROWS or more, one BLAS
product (numba's np.dot) plus a loop for the bias, so a batch of thousands of queries runs at BLAS speed,
with the softplus layers and the Fourier features in vectorised float32 loops.

The network's layers with their constants folded in (``folded_layers``), forward through the Fourier
features, encoder, combination and generator, recording the softplus slopes; then one reverse sweep of
row vectors (tau is one number per query): for y = W x + b, dL/dx = W^T dL/dy; for a softplus,
dL/du = sigmoid(u) dL/dy; a residual block's skip adds dL/dx once more; the combination passes
dL/dA = p dL/dsmax + (1 - p) dL/dsmin, p = sigmoid(A - B); the Fourier features [sin z, cos z],
z = 2 pi x B, pass dL/dx = (cos z dL/dsin - sin z dL/dcos) (2 pi B)^T. Starts and goals go through the
encoder together. Compiled on first use (cached in the package's ``__pycache__``); float32 like the network.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from pnmp.model.compiled.float32_math import exp_nonpositive, log1p_unit, sin_cos

# Every kernel is plain loops over preallocated arrays: numba compiles them in seconds, where broadcasting
# array expressions take a minute. fastmath lets the products vectorise, and so do numpy's error model (a
# division need not raise) and the straight-line exponential, logarithm, sine and cosine of ``float32_math``
# in the softplus layers and Fourier features; every exponential is of -|x|, so nothing overflows.
ONE, ZERO = np.float32(1), np.float32(0)
# rows from which a layer's product is one BLAS call (scipy's, as numba's np.dot): below, its fixed cost of
# packing the weights exceeds the loop's time (docs/results.md, "The compiled backend's parts")
BLAS_ROWS = 16
# layer 0's index typed int64 like every computed index: numba compiles a function called with a literal
# integer once more for that literal, so a literal 0 or 1 would compile a second copy of the layer functions
FIRST_LAYER = np.int64(0)


@njit(cache=True, fastmath=True, error_model="numpy")
def _sigmoid(x):
    e = exp_nonpositive(-abs(x))
    inv = ONE / (ONE + e)
    return inv if x >= 0 else e * inv


@njit(cache=True, fastmath=True, error_model="numpy")
def _matrix(flat, dims, i, rows, cols):
    """Layer i's (rows, cols) matrix, stored contiguous in ``flat`` from offset dims[i, 2]."""
    return flat[dims[i, 2] : dims[i, 2] + rows * cols].reshape(rows, cols)


@njit(cache=True, fastmath=True, error_model="numpy")
def _dense(x, wt, bias, dims, i, out):
    """out = x W_i^T + b_i for x (R, in): W_i^T (in, out) in ``wt`` (``_matrix``), b_i = bias[i] zero-padded;
    by BLAS for at least BLAS_ROWS rows, by a loop for fewer."""
    cols, rows = x.shape[1], out.shape[1]
    wt_i = _matrix(wt, dims, i, cols, rows)
    if x.shape[0] >= BLAS_ROWS:
        np.dot(x, wt_i, out)
        for r in range(x.shape[0]):
            for f in range(rows):
                out[r, f] += bias[i, f]
        return
    for r in range(x.shape[0]):
        for f in range(rows):
            out[r, f] = bias[i, f]
        for k in range(cols):
            xk = x[r, k]
            for f in range(rows):
                out[r, f] += xk * wt_i[k, f]


@njit(cache=True, fastmath=True, error_model="numpy")
def _dense_back(g, w, dims, i, out):
    """out = g W_i for g (R, out): the reverse of :func:`_dense`, W_i (out, in) in ``w``."""
    rows, cols = g.shape[1], out.shape[1]
    w_i = _matrix(w, dims, i, rows, cols)
    if g.shape[0] >= BLAS_ROWS:
        np.dot(g, w_i, out)
        return
    for r in range(g.shape[0]):
        for k in range(cols):
            out[r, k] = 0.0
        for o in range(rows):
            go = g[r, o]
            for k in range(cols):
                out[r, k] += go * w_i[o, k]


@njit(cache=True, fastmath=True, error_model="numpy")
def _softplus(u, slope):
    """u <- softplus(u) = max(u, 0) + log1p(e^-|u|) in place, slope <- sigmoid(u), from one exponential."""
    for r in range(u.shape[0]):
        for f in range(u.shape[1]):
            x = u[r, f]
            e = exp_nonpositive(-abs(x))
            inv = ONE / (ONE + e)
            slope[r, f] = inv if x >= 0 else e * inv
            u[r, f] = max(x, ZERO) + log1p_unit(e)


@njit(cache=True, fastmath=True, error_model="numpy")
def _forward_blocks(h, wt, bias, dims, first, count, slopes):
    """Residual blocks at layers first, first + 2, ...: block j's slopes go to slopes[2 j], slopes[2 j + 1]."""
    for j in range(count):
        u = np.empty_like(h)
        _dense(h, wt, bias, dims, first + 2 * j, u)
        _softplus(u, slopes[2 * j])
        v = np.empty_like(h)
        _dense(u, wt, bias, dims, first + 2 * j + 1, v)
        for r in range(h.shape[0]):
            for f in range(h.shape[1]):
                v[r, f] += h[r, f]
        _softplus(v, slopes[2 * j + 1])
        h = v
    return h


@njit(cache=True, fastmath=True, error_model="numpy")
def _scale(a, s):
    for r in range(a.shape[0]):
        for f in range(a.shape[1]):
            a[r, f] *= s[r, f]


@njit(cache=True, fastmath=True, error_model="numpy")
def _backward_blocks(g, w, dims, first, count, slopes):
    """dL/dH <- dL/dU + ((dL/dU W2) sigmoid(U1)) W1 with dL/dU = sigmoid(U2) dL/dH, last block first."""
    t, t2 = np.empty_like(g), np.empty_like(g)
    for j in range(count - 1, -1, -1):
        _scale(g, slopes[2 * j + 1])
        _dense_back(g, w, dims, first + 2 * j + 1, t)
        _scale(t, slopes[2 * j])
        _dense_back(t, w, dims, first + 2 * j, t2)
        for r in range(g.shape[0]):
            for f in range(g.shape[1]):
                g[r, f] += t2[r, f]
    return g


@njit(cache=True, fastmath=True, error_model="numpy")
def _encode(x, env, fourier, wt, bias, dims, n_enc):
    """The encodings (R, width) of points x (R, d) in environments env (R,), with what the reverse sweep
    needs: the Fourier features [sin z, cos z] and the softplus slopes. Layers: 0 encoder_in, then n_enc
    blocks (inner, outer), then encoder_out."""
    rows, d = x.shape
    m, width = fourier.shape[2], dims[0, 0]
    feats = np.empty((rows, 2 * m), np.float32)
    z = np.empty(m, np.float32)
    for r in range(rows):
        b_e = fourier[env[r]]
        for j in range(m):
            z[j] = ZERO
        for k in range(d):
            for j in range(m):
                z[j] += x[r, k] * b_e[k, j]
        for j in range(m):
            feats[r, j], feats[r, m + j] = sin_cos(z[j])
    h = np.empty((rows, width), np.float32)
    _dense(feats, wt, bias, dims, FIRST_LAYER, h)
    in_slope = np.empty_like(h)
    _softplus(h, in_slope)
    enc_slopes = np.empty((2 * n_enc, rows, width), np.float32)
    h = _forward_blocks(h, wt, bias, dims, FIRST_LAYER + 1, n_enc, enc_slopes)
    enc = np.empty((rows, width), np.float32)
    _dense(h, wt, bias, dims, 1 + 2 * n_enc, enc)
    return enc, feats, in_slope, enc_slopes


@njit(cache=True, fastmath=True, error_model="numpy")
def _generate(enc, a_rows, b_rows, wt, bias, dims, n_enc, n_gen, c):
    """tau (n,) of the pairs (enc[a_rows[r]], enc[b_rows[r]]), with what the reverse sweep needs: the
    combination [smax, smin] (scaled by k: smax = logaddexp(A, B), k smin = A + B - smax) and its
    p = d smax / dA, the generator blocks' slopes and the hidden layer's slope. Layers after the
    encoder's: n_gen blocks, generator_hidden, generator_out."""
    n, width = len(a_rows), enc.shape[1]
    last, hidden = 1 + 2 * n_enc, 2 + 2 * n_enc + 2 * n_gen
    h = np.empty((n, 2 * width), np.float32)
    p = np.empty((n, width), np.float32)
    for r in range(n):
        for f in range(width):
            a, b = enc[a_rows[r], f], enc[b_rows[r], f]
            smax = max(a, b) + log1p_unit(exp_nonpositive(-abs(a - b)))
            h[r, f], h[r, width + f] = c * smax, c * (a + b - smax)
            p[r, f] = _sigmoid(a - b)
    gen_slopes = np.empty((2 * n_gen, n, 2 * width), np.float32)
    h = _forward_blocks(h, wt, bias, dims, last + 1, n_gen, gen_slopes)
    u = np.empty((n, dims[hidden, 0]), np.float32)
    _dense(h, wt, bias, dims, hidden, u)
    slope = np.empty_like(u)
    _softplus(u, slope)
    y = np.empty((n, 1), np.float32)
    _dense(u, wt, bias, dims, hidden + 1, y)
    tau = np.empty(n, np.float32)
    for r in range(n):
        tau[r] = _sigmoid(y[r, 0])
    return tau, p, gen_slopes, slope


@njit(cache=True, fastmath=True, error_model="numpy")
def _tau_rows(x, env, a_rows, b_rows, fourier, wt, bias, dims, n_enc, n_gen, c):
    """tau (n,) of the pairs (x[a_rows[r]], x[b_rows[r]]) of points x (R, d) in environments env (R,):
    forward only, each point encoded once however many pairs it is in."""
    enc = _encode(x, env, fourier, wt, bias, dims, n_enc)[0]
    return _generate(enc, a_rows, b_rows, wt, bias, dims, n_enc, n_gen, c)[0]


@njit(cache=True, fastmath=True, error_model="numpy")
def tau_and_gradient(xs, xg, env, fourier, w, wt, bias, dims, n_enc, n_gen, c):
    """tau (N,) and dtau/d(q_s, q_g) (N, 2d): the forward pass of the starts (rows 0..N-1) and goals
    (N..2N-1) together, then the reverse sweep."""
    n, d = xs.shape
    m = fourier.shape[2]
    width = dims[0, 0]
    last, hidden = 1 + 2 * n_enc, 2 + 2 * n_enc + 2 * n_gen
    x, env2 = np.empty((2 * n, d), np.float32), np.empty(2 * n, np.int64)
    for r in range(n):   # element loops: numba compiles slice assignments' shape checks for seconds
        env2[r], env2[n + r] = env[r], env[r]
        for k in range(d):
            x[r, k], x[n + r, k] = xs[r, k], xg[r, k]
    rows = np.arange(n)
    enc, feats, in_slope, enc_slopes = _encode(x, env2, fourier, wt, bias, dims, n_enc)
    tau, p, gen_slopes, slope = _generate(enc, rows, rows + n, wt, bias, dims, n_enc, n_gen, c)
    g = np.empty_like(slope)
    for r in range(n):
        for f in range(slope.shape[1]):
            g[r, f] = (tau[r] - tau[r] * tau[r]) * w[dims[hidden + 1, 2] + f] * slope[r, f]
    g_h = np.empty((n, 2 * width), np.float32)
    _dense_back(g, w, dims, hidden, g_h)
    g_h = _backward_blocks(g_h, w, dims, last + 1, n_gen, gen_slopes)
    g_enc = np.empty((2 * n, width), np.float32)
    for r in range(n):
        for f in range(width):
            g_max, g_min = c * g_h[r, f], c * g_h[r, width + f]
            t = p[r, f] * (g_max - g_min)
            g_enc[r, f], g_enc[n + r, f] = g_min + t, g_max - t
    g = np.empty((2 * n, width), np.float32)
    _dense_back(g_enc, w, dims, last, g)
    g = _backward_blocks(g, w, dims, FIRST_LAYER + 1, n_enc, enc_slopes)
    _scale(g, in_slope)
    g_feats = np.empty((2 * n, 2 * m), np.float32)
    _dense_back(g, w, dims, FIRST_LAYER, g_feats)
    grad = np.zeros((n, 2 * d), np.float32)
    for r in range(2 * n):
        b_e, col = fourier[env[r % n]], d * (r // n)
        for j in range(m):
            # features [sin z, cos z]: dL/dz = cos z dL/dsin - sin z dL/dcos
            g_z = g_feats[r, j] * feats[r, m + j] - g_feats[r, m + j] * feats[r, j]
            for k in range(d):
                grad[r % n, col + k] += g_z * b_e[k, j]
    return tau, grad
