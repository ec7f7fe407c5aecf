"""The "spark" fit engine: in-memory Ratings or a CSV/Parquet path in, an ordinary fitted PreferenceModel out."""

from __future__ import annotations

import os
import sys
import time
from dataclasses import dataclass

from tidyplan.preferences.engines import FitResult
from tidyplan.preferences.model import PreferenceModel
from tidyplan.preferences.ratings import Ratings


@dataclass(frozen=True)
class SparkFit:
    """A Spark fit with its costs: the model, the engine result and the seconds spent per stage."""

    model: PreferenceModel
    result: FitResult
    n_ratings: int
    startup_s: float
    read_s: float
    fit_s: float
    master: str


def fit_spark(ratings, *, k: int = 3, reg: float = 0.01, seed=0, tol: float = 1e-10, max_iter: int = 2000,
              master: str | None = None, partitions: int | None = None, conf: dict[str, str] | None = None,
              fmt: str | None = None, progress: bool = False) -> FitResult:
    """The registry entry: fit `ratings` (a Ratings, or a CSV/Parquet path read by Spark) on Spark.

    Same signature and result as the local engine; `master`, `partitions`, `conf` reach the Spark
    session (all optional: the usual Spark configuration decides otherwise). Bad input raises the
    local readers' InputError; Spark that cannot start raises SparkEngineError.
    """
    return fit_model(ratings, k=k, reg=reg, seed=seed, tol=tol, max_iter=max_iter, master=master,
                     partitions=partitions, conf=conf, fmt=fmt, progress=progress).result


def fit_model(ratings, *, k: int = 3, reg: float = 0.01, seed=0, tol: float = 1e-10, max_iter: int = 2000,
              master: str | None = None, partitions: int | None = None, conf: dict[str, str] | None = None,
              fmt: str | None = None, progress: bool = False) -> SparkFit:
    """Like `fit_spark`, but returns the fitted PreferenceModel and the time of each stage."""
    from tidyplan.spark.als import fit_als_spark
    from tidyplan.spark.readers import from_ratings, read_ratings
    from tidyplan.spark.session import spark_session

    settings = {"spark.ui.showConsoleProgress": "false"}
    settings.update(conf or {})
    spark, startup = spark_session(master, partitions, conf=settings)
    started = time.perf_counter()
    if isinstance(ratings, Ratings):
        table = from_ratings(spark, ratings, partitions=partitions)
    elif isinstance(ratings, (str, os.PathLike)):
        table = read_ratings(spark, ratings, fmt=fmt, partitions=partitions)
    else:
        raise TypeError(f"expected Ratings or a path, got {type(ratings).__name__}")
    read_s = time.perf_counter() - started
    if progress:
        print(f"spark: {table.n_ratings} ratings ({len(table.pairs)} pairs x {table.n_users} users) from "
              f"{table.source} in {read_s:.1f} s", file=sys.stderr)
    started = time.perf_counter()
    try:
        result = fit_als_spark(table, k=k, reg=reg, seed=seed, tol=tol, max_iter=max_iter, progress=progress)
    finally:
        table.unpersist()
    fit_s = time.perf_counter() - started
    a = result.arrays
    model = PreferenceModel.from_arrays(pairs=a.pairs, users=a.users, mu=a.mu, pair_bias=a.pair_bias,
                                        user_bias=a.user_bias, pair_factors=a.pair_factors,
                                        user_factors=a.user_factors, reg=a.reg, seed=seed, engine="spark")
    model.n_iter_, model.converged_, model.loss_ = result.n_iter, result.converged, result.loss
    return SparkFit(model, result, table.n_ratings, startup, read_s, fit_s, spark.sparkContext.master)
