"""Alternating exact ridge solves of the paper's objective, each half-step one grouped Spark computation."""

from __future__ import annotations

import inspect
import math
import sys
import time
from functools import partial

import numpy as np

from tidyplan.preferences.engines import FitResult, anderson_sweeps, fit_als
from tidyplan.preferences.model import ModelArrays
from tidyplan.spark import kernels
from tidyplan.spark.readers import SparkRatings


def _ship_kernels_by_value() -> None:
    """Executors need only numpy and pandas: the kernel module travels with the job, not as an install."""
    from pyspark import cloudpickle

    cloudpickle.register_pickle_by_value(kernels)


def _half_step(joined, key: str, k: int, lam_half: float, mu: float):
    """Solve every `key` (users or pairs) exactly with the other side fixed.

    `joined` holds one row per known rating: r, the fixed side's bias `b` and factors f0..f{K-1}.
    Spark sums the normal equations per key (K+1 design columns x = [1, factors], target
    y = r - mu - b), then the Python workers solve one small system per key.
    """
    from pyspark.sql import functions as F

    xx, xy = kernels.stat_names(k)
    x = [F.lit(1.0)] + [F.col(f"f{q}") for q in range(k)]
    y = F.col("r") - F.lit(mu) - F.col("b")
    sums = [F.count(F.lit(1)).cast("double").alias("n")]
    sums += [F.sum(x[a] * x[b]).alias(name) for a, b, name in xx]
    sums += [F.sum(x[a] * y).alias(name) for a, name in xy]
    sums.append(F.sum(y * y).alias("yy"))
    fixed_sq = F.col("b") * F.col("b")
    for q in range(k):
        fixed_sq = fixed_sq + F.col(f"f{q}") * F.col(f"f{q}")
    sums.append(F.sum(F.lit(lam_half) * fixed_sq).alias("opp"))
    schema = (f"{key} long, b double, " + ", ".join(f"f{q} double" for q in range(k))
              + ", loss double, penalty double, opp double")
    return (joined.groupBy(key).agg(*sums)
            .mapInPandas(partial(kernels.ridge_solve_batches, k=k, lam_half=lam_half, key=key), schema))


def initial_pair_arrays(n_pairs: int, k: int, seed) -> np.ndarray:
    """The local engine's start z = [b_i, s_i] for the pairs: zero biases, N(0, 0.1^2) factors drawn first.

    The user start the local engine draws next is never used: both engines solve the users first.
    """
    rng = np.random.default_rng(seed)
    z = np.zeros((n_pairs, k + 1))
    z[:, 1:] = rng.normal(0.0, 0.1, (n_pairs, k))
    return z


class _SparkSweeps:
    """One sweep z -> (pairs(users(z)), loss) as a single Spark job; only z and the pair table cross over."""

    def __init__(self, ratings: SparkRatings, k: int, reg: float, progress: bool):
        self.ratings = ratings
        self.k = k
        self.lam_half = 0.5 * float(reg)
        self.progress = progress
        self.count = 0

    def solve_users(self, z: np.ndarray):
        """The user table (j, b, f.., loss, penalty, opp) for the pair parameters z, as a lazy DataFrame.

        Its lineage is the cached ratings and a pair table made fresh from z, so it does not grow
        with the sweeps (no checkpoint needed).
        """
        import pandas as pd
        from pyspark.sql import functions as F

        spark = self.ratings.data.sparkSession
        table = pd.DataFrame({"i": np.arange(len(z), dtype=np.int32), "b": z[:, 0],
                              **{f"f{q}": z[:, q + 1] for q in range(self.k)}})
        pair_table = spark.createDataFrame(table)
        return _half_step(self.ratings.data.join(F.broadcast(pair_table), "i"), "j", self.k, self.lam_half,
                          self.ratings.mu)

    def __call__(self, z: np.ndarray, bound: float = math.inf) -> tuple[np.ndarray, float] | None:
        """(g(z), loss there), or None when the loss after the user half is above `bound` (as the local sweep)."""
        from pyspark.sql import functions as F
        from pyspark.storagelevel import StorageLevel

        started = time.perf_counter()
        users = self.solve_users(z)
        if math.isfinite(bound):
            users = users.persist(StorageLevel.MEMORY_AND_DISK)
            half = users.agg(F.sum(F.col("loss") + F.col("penalty") + F.col("opp")).alias("l")).collect()[0]["l"]
            if not half <= bound:
                users.unpersist()
                self._report(f"extrapolation rejected (loss {half:.10g})", started)
                return None
        try:
            fixed = users.select("j", "b", *[f"f{q}" for q in range(self.k)])
            solved = _half_step(self.ratings.data.join(fixed, "j"), "i", self.k, self.lam_half, self.ratings.mu)
            result = solved.toPandas().sort_values("i")
        finally:
            users.unpersist()
        if len(result) != len(z):
            raise RuntimeError(f"the pair step returned {len(result)} of {len(z)} pairs")
        zp = result[["b"] + [f"f{q}" for q in range(self.k)]].to_numpy(dtype=np.float64)
        loss = float(result["loss"].sum() + result["penalty"].sum() + result["opp"].sum())
        self._report(f"loss {loss:.10g}", started)
        return zp, loss

    def _report(self, what: str, started: float) -> None:
        self.count += 1
        if self.progress:
            print(f"spark sweep {self.count}: {what} ({time.perf_counter() - started:.1f} s)", file=sys.stderr)


def fit_als_spark(ratings: SparkRatings, *, k: int = 3, reg: float = 0.01, seed=0, tol: float = 1e-10,
                  max_iter: int = 2000, memory: int | None = None, progress: bool = False) -> FitResult:
    """Minimise the objective by alternating exact solves on Spark, taking the local engine's steps.

    A sweep solves all users (ratings joined with the broadcast pair table: no shuffle of the
    ratings), then all pairs (ratings joined with the user table); the local engine's Anderson
    acceleration runs on the driver over the pair parameters (M x (K+1)), which are all that comes
    back per sweep. The user table (N rows) comes to the driver once, at the end.
    """
    if memory is None:  # the local engine's default, so that both take the same steps
        memory = inspect.signature(fit_als).parameters["memory"].default
    _ship_kernels_by_value()
    sweeps = _SparkSweeps(ratings, int(k), reg, progress)
    z0 = initial_pair_arrays(len(ratings.pairs), int(k), seed)
    gz, it, converged = anderson_sweeps(sweeps, z0, tol=tol, max_iter=int(max_iter), memory=memory)
    # Users for the final pair parameters (one more exact half-step, as the local engine ends).
    final = sweeps.solve_users(gz).join(ratings.users, "j").orderBy("j").toPandas()
    if len(final) != ratings.n_users:
        raise RuntimeError(f"the user table has {len(final)} of {ratings.n_users} users")
    loss = float(final["loss"].sum() + final["penalty"].sum() + final["opp"].sum())
    factors = [f"f{q}" for q in range(k)]
    arrays = ModelArrays(ratings.pairs, tuple(final["user"]), ratings.mu, np.ascontiguousarray(gz[:, 0]),
                         final["b"].to_numpy(dtype=np.float64), np.ascontiguousarray(gz[:, 1:]),
                         np.ascontiguousarray(final[factors].to_numpy(dtype=np.float64)), float(reg))
    return FitResult(arrays, it, converged, loss)
