"""Scaling of the Spark fit engine beside the local fit and Spark MLlib's ALS, on synthetic crowds.

Synthetic data (not the paper's): users each rate ~30 of 3,160 pairs (80 objects), grouping them by
one of six random tastes, with 5% "maybe" and 5% flipped answers; 5% of ratings are held out. For
each size and engine a fresh child process fits the training ratings and reports wall time (Spark
start-up apart), the peak memory of its whole process tree (Python, JVM and Spark's Python workers)
and the held-out macro-F of predictions rounded to 0/0.5/1. Engines run the same number of sweeps
(`--sweeps`, tol 0) so that times compare like for like; MLlib ALS runs as many iterations.

    python bench/bench_spark.py                      # 1e5, 1e6 and 1e7 ratings
    python bench/bench_spark.py --sizes 1e5 1e6      # what fits in the time you have
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

ENGINES = ("local", "spark", "mllib-als")
CLASSES = (0.0, 0.5, 1.0)


# -- memory of a process tree -----------------------------------------------------------------------
def _tree_rss(pid: int) -> int:
    """Resident bytes of `pid` and all its descendants (Linux /proc)."""
    total = 0
    stack = [pid]
    while stack:
        p = stack.pop()
        try:
            with open(f"/proc/{p}/status") as fh:
                for line in fh:
                    if line.startswith("VmRSS:"):
                        total += int(line.split()[1]) * 1024
                        break
            for task in os.listdir(f"/proc/{p}/task"):
                with open(f"/proc/{p}/task/{task}/children") as fh:
                    stack.extend(int(c) for c in fh.read().split())
        except (FileNotFoundError, ProcessLookupError, PermissionError):
            continue
    return total


class PeakMemory:
    """Samples the tree RSS of this process every 50 ms between start() and stop(); `peak` in bytes."""

    def __init__(self):
        self.peak = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self):
        while not self._stop.is_set():
            self.peak = max(self.peak, _tree_rss(os.getpid()))
            self._stop.wait(0.05)

    def start(self):
        self._thread.start()
        return self

    def stop(self) -> int:
        self._stop.set()
        self._thread.join()
        self.peak = max(self.peak, _tree_rss(os.getpid()))
        return self.peak


# -- one measurement (child process) -----------------------------------------------------------------
def macro_f(truth: np.ndarray, predicted: np.ndarray) -> float:
    """Mean F-score over the classes 0/0.5/1 of predictions rounded to the nearest class."""
    from tidyplan.experiments.metrics import class_scores, round_to_classes

    return class_scores(truth, round_to_classes(predicted, CLASSES), CLASSES)["mean"]["f"]


def _model_predictions(arrays, crowd, held: np.ndarray) -> np.ndarray:
    """Predictions (clipped to [0, 1]) of fitted arrays for the held-out (pair, user) cells of `crowd`."""
    pair_index = {p: i for i, p in enumerate(arrays.pairs)}
    user_index = {u: j for j, u in enumerate(arrays.users)}
    rows = np.array([pair_index[p] for p in crowd.pairs])[crowd.rows[held]]
    user_map = np.array([user_index.get(u, -1) for u in crowd.users])
    cols = user_map[crowd.cols[held]]
    pred = (arrays.mu + arrays.pair_bias[rows] + arrays.user_bias[cols]
            + np.einsum("rk,rk->r", arrays.pair_factors[rows], arrays.user_factors[cols]))
    return np.clip(pred, 0.0, 1.0)


def _spark_conf(args) -> dict[str, str]:
    return {"spark.driver.memory": args.driver_memory, "spark.ui.showConsoleProgress": "false"}


def run_child(args) -> dict:
    from tidyplan.spark.crowd import make_crowd

    crowd = make_crowd(args.size, seed=args.seed)
    held = ~crowd.train
    parquet = Path(args.data) / f"crowd-{args.size}-{args.seed}.parquet"
    out = {"engine": args.engine, "size": args.size, "ratings": int(crowd.train.sum()),
           "users": len(crowd.users), "pairs": len(crowd.pairs), "held_out": int(held.sum())}
    if args.engine == "local":
        from tidyplan.preferences.engines import fit_als

        ratings = crowd.ratings()
        memory = PeakMemory().start()
        started = time.perf_counter()
        result = fit_als(ratings, tol=0.0, max_iter=args.sweeps)
        out.update(fit_s=time.perf_counter() - started, startup_s=0.0, read_s=0.0, peak=memory.stop(),
                   sweeps=result.n_iter, loss=result.loss)
        out["macro_f"] = macro_f(crowd.values[held], _model_predictions(result.arrays, crowd, held))
        return out
    from tidyplan.spark.session import spark_session

    memory = PeakMemory().start()
    spark, out["startup_s"] = spark_session(args.master, args.partitions, conf=_spark_conf(args))
    if args.engine == "spark":
        from tidyplan.spark.als import fit_als_spark
        from tidyplan.spark.readers import read_ratings

        started = time.perf_counter()
        table = read_ratings(spark, str(parquet))
        out["read_s"] = time.perf_counter() - started
        started = time.perf_counter()
        result = fit_als_spark(table, tol=0.0, max_iter=args.sweeps, progress=args.progress)
        out.update(fit_s=time.perf_counter() - started, peak=memory.stop(), sweeps=result.n_iter, loss=result.loss)
        out["macro_f"] = macro_f(crowd.values[held], _model_predictions(result.arrays, crowd, held))
        return out
    # Spark MLlib's ALS: its own model (no biases, lambda scaled by each row's count), same data and rank.
    import pandas as pd
    from pyspark.ml.feature import StringIndexer
    from pyspark.ml.recommendation import ALS
    from pyspark.sql import functions as F

    started = time.perf_counter()
    df = (spark.read.parquet(str(parquet))
          .select("user", F.concat_ws("|", "object_a", "object_b").alias("pair"), F.col("rating").cast("double")))
    users = StringIndexer(inputCol="user", outputCol="u").fit(df)
    pairs = StringIndexer(inputCol="pair", outputCol="p").fit(df)
    train = pairs.transform(users.transform(df)).select(F.col("u").cast("int"), F.col("p").cast("int"), "rating")
    train = train.repartition(args.partitions or 4).cache()
    train.count()
    out["read_s"] = time.perf_counter() - started
    started = time.perf_counter()
    als = ALS(rank=3, regParam=0.01, maxIter=args.sweeps, userCol="u", itemCol="p", ratingCol="rating",
              seed=args.seed, coldStartStrategy="nan")
    model = als.fit(train)
    model.userFactors.count()
    out["fit_s"] = time.perf_counter() - started
    test = pd.DataFrame({"user": np.array(crowd.users, dtype=object)[crowd.cols[held]],
                         "pair": np.array(["|".join(p) for p in crowd.pairs], dtype=object)[crowd.rows[held]],
                         "rating": crowd.values[held]})
    scored = model.transform(pairs.transform(users.transform(spark.createDataFrame(test)))).toPandas()
    out.update(peak=memory.stop(), sweeps=args.sweeps, loss=float("nan"))
    pred = np.clip(np.nan_to_num(scored["prediction"].to_numpy(dtype=np.float64), nan=crowd.values.mean()), 0, 1)
    out["macro_f"] = macro_f(scored["rating"].to_numpy(), pred)
    return out


# -- the table ---------------------------------------------------------------------------------------
def _load() -> str:
    try:
        return " ".join(open("/proc/loadavg").read().split()[:3])
    except OSError:
        return "?"


def format_table(rows: list[dict]) -> str:
    lines = ["| ratings | engine | sweeps | start-up s | read s | fit s | fit s/sweep | peak MB | held-out macro-F "
             "| fit vs local | load (1/5/15 min) |",
             "|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    local = {r["size"]: r for r in rows if r["engine"] == "local" and "fit_s" in r}
    for r in rows:
        if "error" in r:
            lines.append(f"| {r['size']:.0e} | {r['engine']} | failed: {r['error']} | | | | | | | | {r['load']} |")
            continue
        ratio = r["fit_s"] / local[r["size"]]["fit_s"] if r["size"] in local else float("nan")
        lines.append(f"| {r['ratings']:,} | {r['engine']} | {r['sweeps']} | {r['startup_s']:.1f} | {r['read_s']:.1f} "
                     f"| {r['fit_s']:.1f} | {r['fit_s'] / max(r['sweeps'], 1):.2f} | {r['peak'] / 2**20:,.0f} "
                     f"| {r['macro_f']:.3f} | {ratio:.1f}x | {r['load']} |")
    return "\n".join(lines)


def growth(rows: list[dict]) -> str:
    """Per engine, the exponent a in time ~ ratings^a between successive sizes (1 = linear)."""
    out = []
    for engine in ENGINES:
        rs = sorted((r for r in rows if r["engine"] == engine and "fit_s" in r), key=lambda r: r["ratings"])
        steps = []
        for a, b in zip(rs, rs[1:]):
            ta, tb = (a["fit_s"] + a["read_s"]) / a["sweeps"], (b["fit_s"] + b["read_s"]) / b["sweeps"]
            steps.append(f"{a['ratings']:.0e}->{b['ratings']:.0e}: {math.log(tb / ta) / math.log(b['ratings'] / a['ratings']):.2f}")
        if steps:
            out.append(f"{engine}: " + ", ".join(steps))
    return "\n".join(out)


def plot(rows: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for engine in ENGINES:
        rs = sorted((r for r in rows if r["engine"] == engine and "fit_s" in r), key=lambda r: r["ratings"])
        if not rs:
            continue
        n = [r["ratings"] for r in rs]
        ax1.loglog(n, [r["read_s"] + r["fit_s"] for r in rs], "o-", label=engine)
        ax2.loglog(n, [r["peak"] / 2**20 for r in rs], "o-", label=engine)
    if rows:
        n = np.array(sorted({r["ratings"] for r in rows if "ratings" in r}), dtype=float)
        if len(n):
            ax1.loglog(n, n / n[0] * min(r["read_s"] + r["fit_s"] for r in rows if "fit_s" in r), "k:", label="linear")
    ax1.set(xlabel="ratings", ylabel="read + fit seconds", title="wall time (start-up apart)")
    ax2.set(xlabel="ratings", ylabel="peak MB (process tree)", title="memory")
    for ax in (ax1, ax2):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.suptitle("tidyplan Spark engine on synthetic crowds (local[2], 2 shared cores)")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", nargs="+", type=float, default=[1e5, 1e6, 1e7])
    parser.add_argument("--engines", nargs="+", choices=ENGINES, default=list(ENGINES))
    parser.add_argument("--sweeps", type=int, default=10, help="sweeps (ALS iterations) per fit (default 10)")
    parser.add_argument("--master", default="local[2]")
    parser.add_argument("--partitions", type=int, default=4)
    parser.add_argument("--driver-memory", default="6g")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", default="bench/results", help="folder for spark_scaling.md/.json/.png")
    parser.add_argument("--timeout", type=float, default=3600, help="seconds allowed per child")
    parser.add_argument("--progress", action="store_true")
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--engine", help=argparse.SUPPRESS)
    parser.add_argument("--size", type=int, help=argparse.SUPPRESS)
    parser.add_argument("--data", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        print(json.dumps(run_child(args)))
        return 0

    from tidyplan.spark.crowd import make_crowd

    out_dir = Path(args.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory(prefix="tidyplan-bench-spark-") as data:
        for size in (int(s) for s in args.sizes):
            started = time.perf_counter()
            crowd = make_crowd(size, seed=args.seed)
            crowd.write_parquet(Path(data) / f"crowd-{size}-{args.seed}.parquet")
            print(f"{size:.0e}: {int(crowd.train.sum()):,} training ratings, {len(crowd.users):,} users, "
                  f"{len(crowd.pairs):,} pairs (made in {time.perf_counter() - started:.1f} s)", file=sys.stderr)
            del crowd
            for engine in args.engines:
                load = _load()
                cmd = [sys.executable, __file__, "--child", "--engine", engine, "--size", str(size), "--data", data,
                       "--sweeps", str(args.sweeps), "--master", args.master, "--partitions", str(args.partitions),
                       "--driver-memory", args.driver_memory, "--seed", str(args.seed)]
                if args.progress:
                    cmd.append("--progress")
                started = time.perf_counter()
                try:
                    done = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout)
                except subprocess.TimeoutExpired:
                    rows.append({"engine": engine, "size": size, "error": f"over {args.timeout:.0f} s", "load": load})
                    print(f"  {engine}: timed out", file=sys.stderr)
                    continue
                if done.returncode != 0:
                    tail = done.stderr.strip().splitlines()[-1:] or ["?"]
                    rows.append({"engine": engine, "size": size, "error": tail[0][:80], "load": load})
                    print(f"  {engine}: failed\n{done.stderr[-2000:]}", file=sys.stderr)
                    continue
                row = json.loads(done.stdout.strip().splitlines()[-1])
                row["load"] = load
                rows.append(row)
                print(f"  {engine}: read {row['read_s']:.1f} s + fit {row['fit_s']:.1f} s (start-up "
                      f"{row['startup_s']:.1f} s), peak {row['peak'] / 2**20:,.0f} MB, macro-F {row['macro_f']:.3f} "
                      f"[{time.perf_counter() - started:.0f} s in all]", file=sys.stderr)
                (out_dir / "spark_scaling.json").write_text(json.dumps(rows, indent=1))
    table = format_table(rows)
    report = (f"{table}\n\nGrowth exponent of (read + fit) time per sweep, time ~ ratings^a (1 = linear):\n"
              f"{growth(rows)}\n\nSynthetic crowds (not the paper's data); {args.sweeps} sweeps each; "
              f"Spark {args.master}, {args.partitions} partitions, driver memory {args.driver_memory}.")
    print(report)
    from tidyplan.atomic import atomic_write_text

    atomic_write_text(out_dir / "spark_scaling.md", report + "\n")
    plot(rows, out_dir / "spark_scaling.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
