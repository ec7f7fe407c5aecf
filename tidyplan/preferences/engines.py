"""Fit engines for the biased factorisation: an explicit registry of optimisers of the same objective."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from tidyplan.errors import TidyplanError
from tidyplan.preferences.blas import single_threaded_blas
from tidyplan.preferences.kernels import ridge_rows_k3, run_kernel, scatter_k3, solve_acc_k3
from tidyplan.preferences.model import ModelArrays, objective
from tidyplan.preferences.ratings import Ratings


class EngineError(TidyplanError):
    """A fit engine is unknown or failed; preference engines exit with 40-49."""

    exit_code = 40


@dataclass(frozen=True)
class FitResult:
    """What an engine returns: the parameters, iterations used and whether the stopping test was met."""

    arrays: ModelArrays
    n_iter: int
    converged: bool
    loss: float | None = None  # the objective at `arrays`, if the engine computed it on the way


def initial_arrays(ratings: Ratings, k: int, reg: float, seed) -> ModelArrays:
    """The shared starting point: mu the mean rating, zero biases, N(0, 0.1^2) factors from `seed`."""
    rng = np.random.default_rng(seed)
    m, n = ratings.shape
    return ModelArrays(tuple(ratings.pairs), tuple(ratings.users), float(ratings.values.mean()),
                       np.zeros(m), np.zeros(n), rng.normal(0.0, 0.1, (m, k)), rng.normal(0.0, 0.1, (n, k)),
                       float(reg))


@functools.lru_cache(maxsize=None)
def _triu(d: int) -> tuple[np.ndarray, np.ndarray]:
    return np.triu_indices(d)


def spd_solve_packed(upper: np.ndarray, diag_add: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Solve A_n w_n = b_n for a stack of small symmetric positive definite matrices.

    `upper` (d(d+1)/2, n) holds the entries A[i, j], i <= j, in `np.triu_indices(d)` order, one
    contiguous row per entry; `diag_add` (n,) is added to every diagonal entry; b is (n, d). A
    Cholesky factorisation written out over the d x d entries and vectorised across the stack: for
    d = 4 several times faster than `np.linalg.solve` on thousands of systems. Systems that are not
    positive definite (possible only with reg = 0) fall back to the pseudo-inverse.
    """
    n, d = b.shape
    iu, ju = _triu(d)
    entry = {(int(i), int(j)): upper[q] for q, (i, j) in enumerate(zip(iu, ju))}
    low = [[None] * d for _ in range(d)]
    bad = np.zeros(n, dtype=bool)
    for j in range(d):
        s = entry[(j, j)] + diag_add
        for q in range(j):
            s = s - low[j][q] * low[j][q]
        bad |= ~(s > 0)
        low[j][j] = np.sqrt(np.where(s > 0, s, 1.0))
        for i in range(j + 1, d):
            v = entry[(j, i)]
            for q in range(j):
                v = v - low[i][q] * low[j][q]
            low[i][j] = v / low[j][j]
    bt = b.T
    y = [None] * d
    for i in range(d):
        v = bt[i]
        for q in range(i):
            v = v - low[i][q] * y[q]
        y[i] = v / low[i][i]
    w = [None] * d
    for i in reversed(range(d)):
        v = y[i]
        for q in range(i + 1, d):
            v = v - low[q][i] * w[q]
        w[i] = v / low[i][i]
    out = np.stack(w, axis=1)
    if bad.any():
        a = np.empty((int(bad.sum()), d, d))
        a[:, iu, ju] = upper[:, bad].T
        a[:, ju, iu] = upper[:, bad].T
        a[:, np.arange(d), np.arange(d)] += diag_add[bad, None]
        out[bad] = np.einsum("nij,nj->ni", np.linalg.pinv(a), b[bad])
    return out


class _Side:
    """The normal equations of one side (users, or pairs) of the factorisation, with the other fixed.

    For a row u of this side and the other side's [bias_v, factors_v] fixed, the objective restricted
    to row u is sum_v (c_uv - bias_v - x_v . w_u)^2 + reg/2 n_u |w_u|^2 with x_v = [1, factors_v],
    w_u = [bias_u, factors_u] and c = r - mu; its minimiser solves
        (sum_v x_v x_v^T + reg/2 n_u I) w_u = sum_v (c_uv - bias_v) x_v.
    Both sums over the known ratings are sparse (this x other) products with fixed structure.
    """

    def __init__(self, this: np.ndarray, other: np.ndarray, n_this: int, n_other: int, centred: np.ndarray):
        self._this, self._other, self._centred_in = this, other, centred
        self.shape = (n_this, n_other)
        self.counts = np.bincount(this, minlength=n_this).astype(np.float64)
        self.other_counts = np.bincount(other, minlength=n_other).astype(np.float64)
        self.other_sums = np.bincount(other, centred, minlength=n_other)
        self.sum_sq = float(centred @ centred)
        self._csr = None
        self._ones = self._centred = None
        self.partner: _Side | None = None  # the other side, whose rows a streaming half-step may walk

    @property
    def csr(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(indptr, indices, centred data) of this side's rows, built on first use (a sort of the ratings)."""
        if self._csr is None:
            n_this, n_other = self.shape
            # Grouped by row of this side; the order inside a row does not matter to the sums.
            order = np.argsort(self._this, kind="stable")
            index_dtype = np.int32 if max(n_other, len(order)) < 2 ** 31 - 1 else np.int64
            indptr = np.zeros(n_this + 1, dtype=index_dtype)
            np.cumsum(self.counts.astype(np.int64), out=indptr[1:])
            self._csr = (indptr, self._other[order].astype(index_dtype),
                         np.ascontiguousarray(self._centred_in[order]))
        return self._csr

    def solve(self, other_w: np.ndarray, lam_half: float, compiled: bool = True) -> tuple[np.ndarray, float]:
        """(w, loss) with w (n_this, d) the exact row minimisers and loss the objective there.

        The loss is computed from the normal equations rather than the residuals:
        at the solution (A + reg/2 n_u I) w_u = b_u, so sum_uv (y_uv - x_v.w_u)^2 + reg/2 n_u |w_u|^2 =
        sum y^2 - w.b; add the other side's penalty. No pass over the ratings is needed.
        """
        n_other, d = other_w.shape
        penalty_other = lam_half * self.other_counts @ np.einsum("nd,nd->n", other_w, other_w)
        if compiled and d == 4 and ridge_rows_k3 is not None:
            w = np.empty((self.counts.shape[0], d))
            other_w = np.ascontiguousarray(other_w)
            if self.partner is not None and n_other > 4 * self.counts.shape[0]:
                # A big other side (many users, few pairs): stream it instead of gathering at random.
                acc = np.empty((self.counts.shape[0], 15))
                run_kernel(scatter_k3, *self.partner.csr, other_w, acc)
                part, bad = run_kernel(solve_acc_k3, acc, float(lam_half), w)
            else:
                part, bad = run_kernel(ridge_rows_k3, *self.csr, other_w, float(lam_half), w)
            if not bad.any():
                return w, float(part + penalty_other)
            # Only with lambda = 0: some row's system is singular; the numpy path handles it.
        if self._ones is None:  # the numpy path's sparse matrices, built on first use
            import scipy.sparse as sp

            indptr, indices, data = self.csr
            self._ones = sp.csr_matrix((np.ones(len(indices)), indices, indptr), shape=self.shape)
            self._centred = sp.csr_matrix((data, indices, indptr), shape=self.shape)
        bias = other_w[:, 0]
        x = other_w.copy()
        x[:, 0] = 1.0
        iu, ju = _triu(d)
        n_tri = len(iu)
        dense = np.empty((n_other, n_tri + d))
        np.multiply(x[:, iu], x[:, ju], out=dense[:, :n_tri])
        np.multiply(bias[:, None], x, out=dense[:, n_tri:])
        prod = self._ones @ dense
        b = self._centred @ x - prod[:, n_tri:]
        w = spd_solve_packed(np.ascontiguousarray(prod[:, :n_tri].T), lam_half * self.counts, b)
        sum_y2 = self.sum_sq - 2.0 * bias @ self.other_sums + self.other_counts @ (bias * bias)
        loss = sum_y2 - np.einsum("nd,nd->", w, b) + penalty_other
        return w, float(loss)


def fit_als(ratings: Ratings, *, k: int = 3, reg: float = 0.01, seed=0, tol: float = 1e-10,
            max_iter: int = 2000, memory: int = 10, compiled: bool = True) -> FitResult:
    """Alternating exact ridge solves (all users at once, then all pairs), with Anderson acceleration.

    One sweep maps the pair parameters z = [b_i, s_i] to new ones, g(z) = pairs(users(z)); every half
    sweep is the exact minimiser of the objective over one side, so plain sweeps never raise the
    loss. Anderson acceleration extrapolates from the last `memory` sweeps; a step that would raise
    the loss is replaced by the plain sweep (so the loss still falls monotonically). Stops when a
    step lowers the loss by less than `tol` relative, or after `max_iter` sweeps (converged=False).
    With `compiled` (default) and K = 3 the half-steps run in a numba kernel, otherwise in numpy;
    both compute the same solves.
    """
    with single_threaded_blas():
        return _fit_als(ratings, k, reg, seed, tol, max_iter, memory, compiled)


def anderson_sweeps(sweep, z: np.ndarray, *, tol: float, max_iter: int, memory: int) -> tuple[np.ndarray, int, bool]:
    """Anderson-accelerated fixed-point sweeps from z; returns (g(z) at the end, steps, converged).

    `sweep(z, bound=inf)` returns (g(z), loss at g(z)), or None once the loss after its user half is
    above `bound`. Shared by the alternating engines (local and Spark), so that they take the same steps.
    """
    gz, loss = sweep(z)
    hist_g: list[np.ndarray] = []
    hist_f: list[np.ndarray] = []
    converged = False
    it = 0
    for it in range(1, max_iter + 1):
        hist_g.append(gz.ravel())
        hist_f.append((gz - z).ravel())
        if len(hist_f) > memory + 1:
            hist_g.pop(0)
            hist_f.pop(0)
        result = None
        if len(hist_f) > 1:
            d_f = np.diff(np.array(hist_f), axis=0).T
            d_g = np.diff(np.array(hist_g), axis=0).T
            gamma = np.linalg.lstsq(d_f, hist_f[-1], rcond=None)[0]
            z_new = (gz.ravel() - d_g @ gamma).reshape(gz.shape)
            # The extrapolated point must not be worse than the plain sweep's start (checked after the
            # user half-step already; the pair half can only lower the loss further).
            result = sweep(z_new, bound=loss)
        if result is None:
            if len(hist_f) > 1:
                hist_g.clear()
                hist_f.clear()
            z_new = gz
            result = sweep(z_new)
        gz_new, loss_new = result
        decrease = loss - loss_new
        z, gz, loss = z_new, gz_new, loss_new
        if decrease <= tol * max(loss, 1e-300):
            converged = True
            break
    return gz, it, converged


def _fit_als(ratings: Ratings, k: int, reg: float, seed, tol: float, max_iter: int, memory: int,
             compiled: bool) -> FitResult:
    start = initial_arrays(ratings, k, reg, seed)
    m, n = ratings.shape
    centred = ratings.values - start.mu
    users = _Side(ratings.cols, ratings.rows, n, m, centred)
    pairs = _Side(ratings.rows, ratings.cols, m, n, centred)
    users.partner, pairs.partner = pairs, users
    lam_half = 0.5 * reg

    def sweep(z, bound=math.inf):
        """g(z) and the loss there; None as soon as the loss is above `bound` (after the user half)."""
        wu, loss_users = users.solve(z, lam_half, compiled)
        if not loss_users <= bound:
            return None
        return pairs.solve(wu, lam_half, compiled)

    z = np.zeros((m, k + 1))
    z[:, 1:] = start.pair_factors
    gz, it, converged = anderson_sweeps(sweep, z, tol=tol, max_iter=max_iter, memory=memory)
    # Users for the final pair parameters (one more exact half-step: the loss only falls).
    wu, loss = users.solve(gz, lam_half, compiled)
    arrays = ModelArrays(tuple(ratings.pairs), tuple(ratings.users), start.mu,
                         np.ascontiguousarray(gz[:, 0]), np.ascontiguousarray(wu[:, 0]),
                         np.ascontiguousarray(gz[:, 1:]), np.ascontiguousarray(wu[:, 1:]), float(reg))
    return FitResult(arrays, it, converged, loss)


def loss_and_gradient(theta: np.ndarray, ratings: Ratings, mu: float, k: int, reg: float,
                      n_pair: np.ndarray, n_user: np.ndarray) -> tuple[float, np.ndarray]:
    """The objective and its exact gradient in the flat parameters [b_pairs, b_users, S, T]."""
    m, n = len(n_pair), len(n_user)
    bp, bu = theta[:m], theta[m:m + n]
    s = theta[m + n:m + n + m * k].reshape(m, k)
    t = theta[m + n + m * k:].reshape(n, k)
    rows, cols = ratings.rows, ratings.cols
    err = ratings.values - (mu + bp[rows] + bu[cols] + np.einsum("rk,rk->r", s[rows], t[cols]))
    loss = err @ err + 0.5 * reg * (n_pair @ (bp ** 2 + np.einsum("ik,ik->i", s, s))
                                    + n_user @ (bu ** 2 + np.einsum("jk,jk->j", t, t)))
    grad = np.empty_like(theta)
    grad[:m] = -2.0 * np.bincount(rows, err, minlength=m) + reg * n_pair * bp
    grad[m:m + n] = -2.0 * np.bincount(cols, err, minlength=n) + reg * n_user * bu
    es = err[:, None] * s[rows]
    et = err[:, None] * t[cols]
    gs = np.stack([np.bincount(rows, et[:, q], minlength=m) for q in range(k)], axis=1)
    gt = np.stack([np.bincount(cols, es[:, q], minlength=n) for q in range(k)], axis=1)
    grad[m + n:m + n + m * k] = (-2.0 * gs + reg * n_pair[:, None] * s).ravel()
    grad[m + n + m * k:] = (-2.0 * gt + reg * n_user[:, None] * t).ravel()
    return float(loss), grad


def fit_lbfgs(ratings: Ratings, *, k: int = 3, reg: float = 0.01, seed=0, tol: float = 1e-10,
              max_iter: int = 2000) -> FitResult:
    """The paper's optimiser: L-BFGS (scipy) on all parameters jointly from the random start."""
    from scipy.optimize import minimize

    start = initial_arrays(ratings, k, reg, seed)
    m, n = ratings.shape
    n_pair = np.bincount(ratings.rows, minlength=m).astype(np.float64)
    n_user = np.bincount(ratings.cols, minlength=n).astype(np.float64)
    theta0 = np.concatenate([start.pair_bias, start.user_bias, start.pair_factors.ravel(),
                             start.user_factors.ravel()])
    with single_threaded_blas():
        res = minimize(loss_and_gradient, theta0, args=(ratings, start.mu, k, reg, n_pair, n_user), jac=True,
                       method="L-BFGS-B", options={"maxiter": max_iter, "maxfun": 4 * max_iter, "ftol": tol,
                                                   "gtol": 1e-9, "maxcor": 20})
    th = res.x
    arrays = ModelArrays(tuple(ratings.pairs), tuple(ratings.users), start.mu, th[:m].copy(), th[m:m + n].copy(),
                         th[m + n:m + n + m * k].reshape(m, k).copy(), th[m + n + m * k:].reshape(n, k).copy(),
                         float(reg))
    return FitResult(arrays, int(res.nit), bool(res.success), float(res.fun))


def fit_spark(ratings, **options) -> FitResult:
    """The Spark engine (tidyplan.spark.engine.fit_spark; needs the tidyplan[spark] extra)."""
    from tidyplan.spark.engine import fit_spark as fit

    return fit(ratings, **options)


Engine = Callable[..., FitResult]

# name -> engine(ratings, *, k, reg, seed, tol, max_iter) -> FitResult. Every engine minimises
# `tidyplan.preferences.model.objective`.
ENGINES: dict[str, Engine] = {
    "local": fit_als,
    "lbfgs": fit_lbfgs,
    "spark": fit_spark,
}


def register_engine(name: str, engine: Engine) -> None:
    """Add (or replace) a fit engine under `name`."""
    ENGINES[name] = engine


def get_engine(name: str) -> Engine:
    """The engine registered as `name`; EngineError lists the known names otherwise."""
    try:
        return ENGINES[name]
    except KeyError:
        raise EngineError(f"unknown fit engine {name!r} (known: {', '.join(sorted(ENGINES))})") from None


__all__ = ["ENGINES", "EngineError", "FitResult", "anderson_sweeps", "fit_als", "fit_lbfgs", "get_engine", "initial_arrays",
           "loss_and_gradient", "objective", "register_engine"]
