"""Compiled (numba) inner loop of the alternating ridge solves for K=3; elsewhere the engine uses numpy."""

from __future__ import annotations

import numpy as np

from tidyplan.signals import interrupt_of

try:  # numba is a dependency, but the numpy path keeps working (and tested) if it cannot load
    import numba
except Exception:  # pragma: no cover - exercised only where numba is missing or broken
    numba = None


def _chol4(a00, a10, a11, a20, a21, a22, a30, a31, a32, a33, b0, b1, b2, b3):
    """Solve the symmetric 4x4 system A w = b (lower triangle given) by Cholesky, in scalars.

    Returns (ok, w0, w1, w2, w3); ok is False when A is not positive definite (only possible with
    lambda = 0), and the caller falls back to numpy for that row.
    """
    if not a00 > 0.0:
        return False, 0.0, 0.0, 0.0, 0.0
    l00 = np.sqrt(a00)
    l10 = a10 / l00
    l20 = a20 / l00
    l30 = a30 / l00
    s = a11 - l10 * l10
    if not s > 0.0:
        return False, 0.0, 0.0, 0.0, 0.0
    l11 = np.sqrt(s)
    l21 = (a21 - l20 * l10) / l11
    l31 = (a31 - l30 * l10) / l11
    s = a22 - l20 * l20 - l21 * l21
    if not s > 0.0:
        return False, 0.0, 0.0, 0.0, 0.0
    l22 = np.sqrt(s)
    l32 = (a32 - l30 * l20 - l31 * l21) / l22
    s = a33 - l30 * l30 - l31 * l31 - l32 * l32
    if not s > 0.0:
        return False, 0.0, 0.0, 0.0, 0.0
    l33 = np.sqrt(s)
    y0 = b0 / l00
    y1 = (b1 - l10 * y0) / l11
    y2 = (b2 - l20 * y0 - l21 * y1) / l22
    y3 = (b3 - l30 * y0 - l31 * y1 - l32 * y2) / l33
    w3 = y3 / l33
    w2 = (y2 - l32 * w3) / l22
    w1 = (y1 - l21 * w2 - l31 * w3) / l11
    w0 = (y0 - l10 * w1 - l20 * w2 - l30 * w3) / l00
    return True, w0, w1, w2, w3


# The kernels below call this by its global name, so it must be the compiled one when numba is there.
_chol4_solve = numba.njit(cache=True, nogil=True, inline="always")(_chol4) if numba is not None else _chol4


def _ridge_rows_k3(indptr, indices, centred, other_w, lam_half, out):
    """Exact row minimisers of one side for K = 3, written to `out`; returns (sum y^2 - sum w.b, bad rows).

    Row u: (sum_v x_v x_v^T + lam_half n_u I) w_u = sum_v (c_uv - bias_v) x_v with x_v = [1, f_v] and
    other_w[v] = [bias_v, f_v], the 4x4 system accumulated and Cholesky-solved in scalars (about
    twice as fast as the vectorised numpy path). A row whose matrix is not positive definite (only
    possible with lambda = 0) is flagged for the caller's numpy fallback.
    """
    n_rows = indptr.shape[0] - 1
    bad = np.zeros(n_rows, dtype=np.bool_)
    total = 0.0
    for u in range(n_rows):
        a00 = a10 = a11 = a20 = a21 = a22 = a30 = a31 = a32 = a33 = 0.0
        b0 = b1 = b2 = b3 = 0.0
        yy = 0.0
        start, stop = indptr[u], indptr[u + 1]
        for p in range(start, stop):
            v = indices[p]
            x1, x2, x3 = other_w[v, 1], other_w[v, 2], other_w[v, 3]
            y = centred[p] - other_w[v, 0]
            b0 += y
            b1 += y * x1
            b2 += y * x2
            b3 += y * x3
            a10 += x1
            a20 += x2
            a30 += x3
            a11 += x1 * x1
            a21 += x2 * x1
            a22 += x2 * x2
            a31 += x3 * x1
            a32 += x3 * x2
            a33 += x3 * x3
            yy += y * y
        cnt = stop - start
        ridge = lam_half * cnt
        a00 = cnt + ridge
        a11 += ridge
        a22 += ridge
        a33 += ridge
        ok, w0, w1, w2, w3 = _chol4_solve(a00, a10, a11, a20, a21, a22, a30, a31, a32, a33, b0, b1, b2, b3)
        if not ok:
            bad[u] = True
            continue
        out[u, 0] = w0
        out[u, 1] = w1
        out[u, 2] = w2
        out[u, 3] = w3
        total += yy - (w0 * b0 + w1 * b1 + w2 * b2 + w3 * b3)
    return total, bad


ridge_rows_k3 = numba.njit(cache=True, nogil=True)(_ridge_rows_k3) if numba is not None else None


def _scatter_k3(indptr, indices, centred, other_w, acc):
    """The sums of `_ridge_rows_k3` for the rows of this side, walking the *other* side's CSR.

    `indptr`, `indices`, `centred` are the other side's rows (their ratings point at rows u of this
    side); `acc` (n_this, 15) receives, per row u, a10 a20 a30 a11 a21 a22 a31 a32 a33 b0 b1 b2 b3 yy n.
    Reading other_w row by row (once each) instead of at random keeps a big other side streaming
    through the cache; the accumulators of a small side stay in it.
    """
    acc[:, :] = 0.0
    for v in range(indptr.shape[0] - 1):
        bias = other_w[v, 0]
        x1, x2, x3 = other_w[v, 1], other_w[v, 2], other_w[v, 3]
        x11, x21, x22, x31, x32, x33 = x1 * x1, x2 * x1, x2 * x2, x3 * x1, x3 * x2, x3 * x3
        for p in range(indptr[v], indptr[v + 1]):
            u = indices[p]
            y = centred[p] - bias
            acc[u, 0] += x1
            acc[u, 1] += x2
            acc[u, 2] += x3
            acc[u, 3] += x11
            acc[u, 4] += x21
            acc[u, 5] += x22
            acc[u, 6] += x31
            acc[u, 7] += x32
            acc[u, 8] += x33
            acc[u, 9] += y
            acc[u, 10] += y * x1
            acc[u, 11] += y * x2
            acc[u, 12] += y * x3
            acc[u, 13] += y * y
            acc[u, 14] += 1.0


def _solve_acc_k3(acc, lam_half, out):
    """Cholesky solves of the 4x4 systems summed in `acc` (see `_scatter_k3`); as `_ridge_rows_k3` returns."""
    n_rows = acc.shape[0]
    bad = np.zeros(n_rows, dtype=np.bool_)
    total = 0.0
    for u in range(n_rows):
        cnt = acc[u, 14]
        ridge = lam_half * cnt
        a00 = cnt + ridge
        a10, a20, a30 = acc[u, 0], acc[u, 1], acc[u, 2]
        a11, a21, a22 = acc[u, 3] + ridge, acc[u, 4], acc[u, 5] + ridge
        a31, a32, a33 = acc[u, 6], acc[u, 7], acc[u, 8] + ridge
        b0, b1, b2, b3, yy = acc[u, 9], acc[u, 10], acc[u, 11], acc[u, 12], acc[u, 13]
        ok, w0, w1, w2, w3 = _chol4_solve(a00, a10, a11, a20, a21, a22, a30, a31, a32, a33, b0, b1, b2, b3)
        if not ok:
            bad[u] = True
            continue
        out[u, 0] = w0
        out[u, 1] = w1
        out[u, 2] = w2
        out[u, 3] = w3
        total += yy - (w0 * b0 + w1 * b1 + w2 * b2 + w3 * b3)
    return total, bad


if numba is not None:
    scatter_k3 = numba.njit(cache=True, nogil=True)(_scatter_k3)
    solve_acc_k3 = numba.njit(cache=True, nogil=True)(_solve_acc_k3)
else:  # pragma: no cover
    scatter_k3 = solve_acc_k3 = None


def run_kernel(kernel, *args):
    """`kernel(*args)`. Ctrl-C (or SIGTERM) arriving while compiled code runs surfaces as the
    KeyboardInterrupt it is, not as the SystemError numba's dispatcher makes of it."""
    try:
        return kernel(*args)
    except SystemError as exc:
        stop = interrupt_of(exc)
        if stop is None:
            raise
        raise stop from None
