"""Start (or join) a Spark session whose master and settings come from the usual Spark configuration."""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

from tidyplan.errors import TidyplanError


class SparkEngineError(TidyplanError):
    """Spark is missing or failed to start; preference engines exit with 40-49."""

    exit_code = 41


def _configured_master() -> str | None:
    """spark.master from $SPARK_CONF_DIR/spark-defaults.conf (or $SPARK_HOME/conf), if set there."""
    conf_dir = os.environ.get("SPARK_CONF_DIR") or (
        os.path.join(os.environ["SPARK_HOME"], "conf") if os.environ.get("SPARK_HOME") else None)
    if not conf_dir:
        return None
    defaults = Path(conf_dir) / "spark-defaults.conf"
    if not defaults.is_file():
        return None
    for line in defaults.read_text(encoding="utf-8", errors="replace").splitlines():
        parts = line.strip().split(None, 1)
        if len(parts) == 2 and parts[0] == "spark.master":
            return parts[1].strip()
    return None


def spark_session(master: str | None = None, partitions: int | None = None, app_name: str = "tidyplan",
                  conf: dict[str, str] | None = None):
    """A SparkSession (the running one if there is one, e.g. under spark-submit); SparkEngineError otherwise.

    `master` overrides the configured master (spark-submit --master, spark-defaults.conf in
    SPARK_CONF_DIR, or local[*] when nothing is configured); `partitions` sets the shuffle width.
    Returns (session, start-up seconds).
    """
    try:
        from pyspark.sql import SparkSession
    except ImportError:
        raise SparkEngineError("the Spark engine needs pyspark: pip install 'tidyplan[spark]'") from None
    active = SparkSession.getActiveSession()
    if active is not None and master is None:
        if partitions:
            active.conf.set("spark.sql.shuffle.partitions", str(int(partitions)))
        return active, 0.0
    resolved = master or _configured_master() or "local[*]"
    if resolved.startswith("local") and not os.environ.get("PYSPARK_PYTHON"):
        # Local workers must run this interpreter (it has numpy and pandas); on a cluster the
        # executors' Python comes from PYSPARK_PYTHON / spark.pyspark.python as usual.
        os.environ["PYSPARK_PYTHON"] = sys.executable
    builder = SparkSession.builder.appName(app_name)
    if master:
        builder = builder.master(master)
    # Quiet, local-friendly defaults that any spark-defaults.conf or --conf still overrides.
    if resolved.startswith("local"):
        builder = builder.config("spark.ui.enabled", os.environ.get("TIDYPLAN_SPARK_UI", "false"))
    if partitions:
        builder = builder.config("spark.sql.shuffle.partitions", str(int(partitions)))
    builder = builder.config("spark.sql.execution.arrow.pyspark.enabled", "true")
    for key, value in (conf or {}).items():
        builder = builder.config(key, value)
    started = time.perf_counter()
    try:
        session = builder.getOrCreate()
    except Exception as exc:  # py4j / Java start-up errors come in many types
        raise SparkEngineError(f"could not start Spark (master {resolved}): {exc}") from exc
    session.sparkContext.setLogLevel(os.environ.get("TIDYPLAN_SPARK_LOG_LEVEL", "ERROR"))
    if not partitions and "spark.sql.shuffle.partitions" not in (conf or {}):
        configured = session.sparkContext.getConf().get("spark.sql.shuffle.partitions")
        if configured is None:
            session.conf.set("spark.sql.shuffle.partitions", str(default_partitions(session)))
    return session, time.perf_counter() - started


def default_partitions(session) -> int:
    """Two partitions per core the cluster offers (Spark's own 200 is far too many for one machine)."""
    return max(2, 2 * int(session.sparkContext.defaultParallelism))
