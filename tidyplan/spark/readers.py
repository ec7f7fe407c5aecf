"""Survey CSV and Parquet ratings read by Spark and checked by the local readers' rules, never via the driver."""

from __future__ import annotations

import csv
import os
import sys
from dataclasses import dataclass
from urllib.parse import unquote, urlparse

import numpy as np

from tidyplan.errors import InputError
from tidyplan.preferences.ratings import CSV_HEADER, Pair, Ratings, _format_rating, pair_key, parse_rating

# Python's str.strip() removes exactly the characters for which str.isspace() is true; the same set as
# a Java regex class lets Spark trim names on the executors the way the local reader does.
_SPACE = "".join(f"\\u{ord(c):04x}" for c in map(chr, range(sys.maxunicode + 1)) if c.isspace())
_STRIP_PATTERN = f"^[{_SPACE}]+|[{_SPACE}]+$"

# At most this many distinct raw rating spellings are fetched to the driver to be checked by
# parse_rating; valid spellings are few, so past that an invalid one is certainly among them.
_MAX_RATING_SPELLINGS = 10_000

# Local files up to this size are re-read by the local reader when Spark finds an error, so that the
# message carries the same line number the local reader would give.
_LOCAL_RECHECK_BYTES = 256 * 2**20


@dataclass(frozen=True)
class SparkRatings:
    """Known ratings as a Spark DataFrame `data` (i int, j long, r double), hash-partitioned by j and cached.

    `pairs[i]` is the pair of row i (ordered by first appearance, as the local reader orders them);
    `users` is a DataFrame (j, user) whose j orders users by first appearance; `mu` is the mean rating.
    """

    data: object
    pairs: tuple[Pair, ...]
    users: object
    n_ratings: int
    n_users: int
    mu: float
    source: str
    partitions: int

    def unpersist(self) -> None:
        """Release the cached DataFrames."""
        self.data.unpersist()
        self.users.unpersist()


def _strip(col):
    from pyspark.sql import functions as F

    return F.regexp_replace(F.coalesce(col, F.lit("")), _STRIP_PATTERN, "")


def _local_path(uri: str | None, fallback: str) -> str:
    """A file name for messages: file: URIs become plain paths, other URIs stay as they are."""
    if not uri:
        return fallback
    parsed = urlparse(uri)
    return unquote(parsed.path) if parsed.scheme in ("", "file") else uri


def _recheck_locally(path: str, fmt: str) -> None:
    """For a local CSV of modest size, let the local reader raise its own message (it knows line numbers)."""
    if fmt != "csv" or not os.path.isfile(path) or os.path.getsize(path) > _LOCAL_RECHECK_BYTES:
        return
    Ratings.from_csv(path)


def _fail(message: str, *, path: str, source: str, fmt: str) -> InputError:
    _recheck_locally(source, fmt)
    return InputError(message, path=path)


def _read_csv(spark, path: str):
    """Rows of a survey CSV file (or a folder of them): strings plus `_bad` (a row with != 4 fields)."""
    from pyspark.sql import functions as F
    from pyspark.sql import types as T

    schema = T.StructType([T.StructField(c, T.StringType()) for c in CSV_HEADER]
                          + [T.StructField("_bad", T.StringType())])
    # escape='"' makes quoting RFC 4180 (doubled quotes), as Python's csv module reads it.
    df = (spark.read.schema(schema)
          .option("header", "false").option("mode", "PERMISSIVE").option("escape", '"')
          .option("columnNameOfCorruptRecord", "_bad").option("encoding", "UTF-8")
          .csv(path))
    df = df.withColumn("_id", F.monotonically_increasing_id()).withColumn("_file", F.input_file_name())
    blank = F.lit(True)
    for c in CSV_HEADER:
        blank = blank & (_strip(F.col(c)) == "")
    nonblank = df.filter(~blank | F.col("_bad").isNotNull())  # blank lines carry no rating

    # Each file's first row must be the header (Spark's own header option would drop it unchecked).
    firsts = (nonblank.groupBy("_file")
              .agg(F.min(F.struct("_id", *CSV_HEADER, "_bad")).alias("first")).collect())
    if not firsts:
        raise _fail("empty file (expected the header user,object_a,object_b,rating)",
                    path=path, source=path, fmt="csv")
    header_ids = []
    for row in firsts:
        first = row["first"]
        cells = next(csv.reader([first["_bad"]])) if first["_bad"] is not None else [
            "" if first[c] is None else first[c] for c in CSV_HEADER]
        if tuple(cell.strip().lower() for cell in cells) != CSV_HEADER:
            raise _fail(f"expected the header user,object_a,object_b,rating, got {','.join(cells)!r}",
                        path=_local_path(row["_file"], path), source=path, fmt="csv")
        header_ids.append(first["_id"])
    return nonblank.filter(~F.col("_id").isin(header_ids))


def _read_parquet(spark, path: str):
    """Rows of a Parquet ratings table with columns user, object_a, object_b, rating (others ignored)."""
    from pyspark.sql import functions as F

    try:
        df = spark.read.parquet(path)
    except Exception as exc:  # AnalysisException: no such path, or not Parquet
        text = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise InputError(f"cannot read as Parquet: {text}", path=path) from None
    missing = [c for c in CSV_HEADER if c not in df.columns]
    if missing:
        raise InputError(f"missing column(s) {', '.join(missing)} (a ratings table has columns "
                         f"user, object_a, object_b, rating; found {', '.join(df.columns) or 'none'})",
                         path=path)
    return df.select(F.col("user").cast("string"), F.col("object_a").cast("string"),
                     F.col("object_b").cast("string"), F.col("rating"), F.lit(None).cast("string").alias("_bad"),
                     F.monotonically_increasing_id().alias("_id"), F.input_file_name().alias("_file"))


def _check_rows(raw, source: str, fmt: str) -> None:
    """The first row (in file order) with a wrong field count, empty user, empty name or self-pair raises."""
    from pyspark.sql import functions as F

    user, a, b = _strip(F.col("user")), _strip(F.col("object_a")), _strip(F.col("object_b"))
    bad = raw.filter(F.col("_bad").isNotNull() | (user == "") | (a == "") | (b == "") | (a == b))
    rows = bad.orderBy("_id").limit(1).collect()
    if not rows:
        return
    row = rows[0]
    where = _local_path(row["_file"], source)
    if row["_bad"] is not None:
        cells = next(csv.reader([row["_bad"]]))
        raise _fail(f"expected 4 fields user,object_a,object_b,rating, got {len(cells)}: {','.join(cells)!r}",
                    path=where, source=source, fmt=fmt)
    if not (row["user"] or "").strip():
        raise _fail("empty user id", path=where, source=source, fmt=fmt)
    try:
        pair_key(row["object_a"] or "", row["object_b"] or "")
    except InputError as exc:
        raise _fail(str(exc), path=where, source=source, fmt=fmt) from None
    raise AssertionError(f"Spark flagged a row the local rules accept: {row!r}")  # the two rule sets disagree


def _rating_table(spark, raw, source: str, fmt: str):
    """A small DataFrame (rating, r) mapping every raw rating spelling present to 0/0.5/1 via parse_rating."""
    from pyspark.sql import functions as F
    from pyspark.sql import types as T

    spellings = [row["rating"] for row in raw.select("rating").distinct().limit(_MAX_RATING_SPELLINGS + 1).collect()]
    mapping = []
    for spelling in sorted(spellings, key=lambda v: (v is None, str(v))):
        try:
            mapping.append((spelling, parse_rating(spelling)))
        except InputError as exc:
            first = raw.filter(F.col("rating").eqNullSafe(spelling)).orderBy("_id").select("_file").limit(1).collect()
            where = _local_path(first[0]["_file"] if first else None, source)
            message = "missing rating" if spelling is None else str(exc)
            raise _fail(message, path=where, source=source, fmt=fmt) from None
    schema = T.StructType([T.StructField("rating", raw.schema["rating"].dataType),
                           T.StructField("r", T.DoubleType())])
    return spark.createDataFrame(mapping, schema)


def read_ratings(spark, path: str | os.PathLike, *, fmt: str | None = None,
                 partitions: int | None = None) -> SparkRatings:
    """Read and check ratings with Spark: a survey CSV (header user,object_a,object_b,rating) or Parquet.

    `fmt` is "csv" or "parquet" (default: from the extension; a folder is Parquet). The rules are the
    local reader's: names trimmed, no self-pairs, ratings 0/0.5/1/no/maybe/yes, a repeated rating with
    the same value kept once and with two values an error. Any violation raises InputError naming the
    file and value (and, for a local CSV, the line). The ratings themselves never come to the driver.
    """
    from pyspark.sql import functions as F
    from pyspark.storagelevel import StorageLevel

    source = os.fspath(path)
    if fmt is None:
        fmt = "csv" if source.lower().endswith((".csv", ".csv.gz", ".txt")) else "parquet"
    if fmt not in ("csv", "parquet"):
        raise InputError(f"unknown ratings format {fmt!r} (csv or parquet)", path=source)
    if fmt == "csv":
        if "://" not in source and not os.path.exists(source):
            raise InputError("no such file", path=source)
        raw = _read_csv(spark, source)
    else:
        raw = _read_parquet(spark, source)
    _check_rows(raw, source, fmt)
    ratings_of = _rating_table(spark, raw, source, fmt)
    width = int(partitions or spark.conf.get("spark.sql.shuffle.partitions"))

    user, a, b = _strip(F.col("user")), _strip(F.col("object_a")), _strip(F.col("object_b"))
    rows = (raw.join(F.broadcast(ratings_of), raw["rating"].eqNullSafe(ratings_of["rating"]))
            .select(user.alias("user"), F.least(a, b).alias("a"), F.greatest(a, b).alias("b"), "r", "_id"))
    # One value per (user, pair); partitioning by user makes the per-user index below shuffle-free.
    unique = (rows.repartition(width, "user").groupBy("user", "a", "b")
              .agg(F.min("r").alias("r"), F.max("r").alias("r_hi"), F.min("_id").alias("_id"))
              .persist(StorageLevel.MEMORY_AND_DISK))
    try:
        clash = unique.filter(F.col("r") != F.col("r_hi")).orderBy("_id").limit(1).collect()
        if clash:
            c = clash[0]
            raise _fail(f"user {c['user']!r} rates pair {(c['a'], c['b'])} twice with two values: "
                        f"{_format_rating(c['r'])} and {_format_rating(c['r_hi'])}",
                        path=source, source=source, fmt=fmt)
        pair_rows = unique.groupBy("a", "b").agg(F.min("_id").alias("_id")).orderBy("_id").collect()
        if not pair_rows:
            raise InputError("no ratings", path=source)
        pairs = tuple((row["a"], row["b"]) for row in pair_rows)
        pair_ids = spark.createDataFrame([(p[0], p[1], i) for i, p in enumerate(pairs)], "a string, b string, i int")
        users = unique.groupBy("user").agg(F.min("_id").alias("j")).persist(StorageLevel.MEMORY_AND_DISK)
        data = (unique.join(users, "user").join(F.broadcast(pair_ids), ["a", "b"])
                .select("i", "j", "r").repartition(width, "j").persist(StorageLevel.MEMORY_AND_DISK))
        stats = data.agg(F.count("r").alias("n"), F.sum("r").alias("total")).collect()[0]
        n_users = users.count()
    finally:
        unique.unpersist()
    return SparkRatings(data, pairs, users, int(stats["n"]), int(n_users),
                        float(stats["total"]) / int(stats["n"]), source, width)


def from_ratings(spark, ratings: Ratings, *, partitions: int | None = None) -> SparkRatings:
    """An in-memory Ratings handed to Spark (for the engine registry and the equivalence tests)."""
    import pandas as pd
    from pyspark.storagelevel import StorageLevel

    width = int(partitions or spark.conf.get("spark.sql.shuffle.partitions"))
    frame = pd.DataFrame({"i": ratings.rows.astype(np.int32), "j": ratings.cols.astype(np.int64),
                          "r": ratings.values.astype(np.float64)})
    data = (spark.createDataFrame(frame).repartition(width, "j").persist(StorageLevel.MEMORY_AND_DISK))
    users = spark.createDataFrame(pd.DataFrame({"j": np.arange(len(ratings.users), dtype=np.int64),
                                                "user": list(ratings.users)}))
    return SparkRatings(data, tuple(ratings.pairs), users, len(ratings), len(ratings.users),
                        float(ratings.values.mean()), "<Ratings>", width)
