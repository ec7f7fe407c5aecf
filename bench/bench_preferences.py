"""Benchmark of the preference engine: batch fit, new-user inference, cost growth, scikit-surprise beside us.

Prints one table with our figures beside anchors measured in the same run (and the paper's), plus the
machine load. Groceries-sized data is tidyplan's synthetic groceries survey (179 x 1,284, ~37,600
ratings; not the paper's data); the growth runs use planted low-rank data generated here.

    python bench/bench_preferences.py [--quick] [--max-ratings 1e7] [--repeats 15]
"""

from __future__ import annotations

import argparse
import gc
import os
import statistics
import subprocess
import sys
import time
import tracemalloc

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from tidyplan.preferences import PreferenceModel, Ratings, objective  # noqa: E402
from tidyplan.preferences.engines import fit_lbfgs  # noqa: E402
from tidyplan.preferences.selection import macro_f, round_to_classes  # noqa: E402
from tidyplan.preferences.synthetic import planted_ratings  # noqa: E402
from tidyplan.preferences.tuned import TunedPreferenceModel  # noqa: E402


def load() -> str:
    try:
        return subprocess.run(["uptime"], capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "load: " + " ".join(f"{x:.2f}" for x in os.getloadavg())


def log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def groceries() -> tuple[Ratings, str]:
    try:
        from tidyplan.scenarios import load_scenario

        return load_scenario("groceries", seed=0).ratings, "synthetic groceries scenario"
    except Exception as exc:  # the scenarios package is another engineer's; fall back to planted data
        log(f"groceries scenario unavailable ({exc}); using planted data of the same size")
        return planted_ratings(seed=0).ratings, "planted low-rank data"


def median_time(fn, repeats: int) -> tuple[float, object]:
    """Median wall seconds of `fn()` over `repeats` runs (and its last result); CPU medians in CPU_TIMES."""
    times, cpu, out = [], [], None
    for _ in range(repeats):
        gc.collect()
        c = time.process_time()
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    CPU_TIMES.append(statistics.median(cpu))
    return statistics.median(times), out


CPU_TIMES: list[float] = []  # CPU seconds (this process) of each median_time call, in call order
SURPRISE_CPU: list[float] = []


def held_out_split(ratings: Ratings, fraction: float = 0.1, seed: int = 0):
    """Train/test split of known ratings (a tenth held out); only users and pairs left in train are tested."""
    held = np.random.default_rng(seed).random(len(ratings)) < fraction
    train_rows, train_cols = ratings.rows[~held], ratings.cols[~held]
    ok = np.isin(ratings.rows, train_rows) & np.isin(ratings.cols, train_cols) & held
    keep_pairs, rows = np.unique(train_rows, return_inverse=True)
    keep_users, cols = np.unique(train_cols, return_inverse=True)
    train = Ratings([ratings.pairs[i] for i in keep_pairs], [ratings.users[j] for j in keep_users], rows, cols,
                    ratings.values[~held])
    test = [(ratings.users[j], ratings.pairs[i], v) for i, j, v in
            zip(ratings.rows[ok], ratings.cols[ok], ratings.values[ok])]
    return train, test


def ours_heldout_f(train: Ratings, test) -> float:
    model = PreferenceModel().fit(train)
    pred = np.array([model.predict(u, [p])[0] for u, p, _ in test])
    truth = np.array([v for _, _, v in test])
    return macro_f(truth, round_to_classes(pred))


def surprise_runs(ratings: Ratings, train: Ratings, test, repeats: int):
    """(median fit seconds, held-out macro-F, version) of surprise's SVD (SGD, 20 epochs, K=3), or a reason."""
    try:
        import surprise
        from surprise import SVD, Dataset, Reader
    except ImportError as exc:
        return None, None, f"scikit-surprise not installed ({exc}); `pip install -e '.[bench]'`"
    import tempfile

    def trainset(r: Ratings):
        with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as fh:
            for user, a, b, v in r.records():
                fh.write(f"{user}\t{a}|{b}\t{v}\n")
            path = fh.name
        try:
            data = Dataset.load_from_file(path, Reader(line_format="user item rating", sep="\t",
                                                       rating_scale=(0, 1)))
            return data.build_full_trainset()
        finally:
            os.unlink(path)

    full = trainset(ratings)
    seconds, _ = median_time(lambda: SVD(n_factors=3, n_epochs=20, random_state=0).fit(full), repeats)
    SURPRISE_CPU.append(CPU_TIMES[-1])
    algo = SVD(n_factors=3, n_epochs=20, random_state=0).fit(trainset(train))
    pred = np.array([algo.predict(u, f"{p[0]}|{p[1]}").est for u, p, _ in test])
    truth = np.array([v for _, _, v in test])
    return seconds, macro_f(truth, round_to_classes(pred)), f"scikit-surprise {surprise.__version__}"


def growth_point(n_ratings: int) -> dict:
    """Fit time and peak traced memory at about `n_ratings` planted ratings (~30 per user, 1,000 pairs)."""
    n_pairs = 1000
    n_users = max(10, n_ratings // 30)
    data = planted_ratings(n_pairs=n_pairs, n_users=n_users, per_user=(25, 35), k=3, noise=0.1, seed=1)
    ratings = data.ratings
    gc.collect()
    tracemalloc.start()
    c = time.process_time()
    t = time.perf_counter()
    model = PreferenceModel().fit(ratings)
    seconds = time.perf_counter() - t
    cpu = time.process_time() - c
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return {"ratings": len(ratings), "pairs": len(ratings.pairs), "users": len(ratings.users), "seconds": seconds, "cpu": cpu,
            "peak_mb": peak / 2 ** 20, "iterations": model.n_iter_, "converged": model.converged_,
            "data_mb": (ratings.rows.nbytes + ratings.cols.nbytes + ratings.values.nbytes) / 2 ** 20}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=15, help="repeats per median (default 15)")
    ap.add_argument("--max-ratings", type=float, default=1e7, help="largest growth point (default 1e7)")
    ap.add_argument("--quick", action="store_true", help="few repeats, growth up to 1e5, no converged L-BFGS")
    ap.add_argument("--plot", default="out/bench_preferences_growth.png", help="PNG of the cost growth ('' for none)")
    args = ap.parse_args()
    repeats = 3 if args.quick else args.repeats
    max_ratings = 1e5 if args.quick else args.max_ratings
    load_before = load()
    ratings, source = groceries()
    log(f"data: {source}, {ratings}")

    log("batch fit (ours) ...")
    PreferenceModel().fit(ratings)  # warm imports and caches
    fit_s, model = median_time(lambda: PreferenceModel().fit(ratings), repeats)
    fit_cpu = CPU_TIMES[-1]
    our_loss = objective(model, ratings)

    log("batch fit, our tuned engine (the same fit + cut-offs learned from simulated new users) ...")
    TunedPreferenceModel().fit(ratings)
    tuned_s, tuned = median_time(lambda: TunedPreferenceModel().fit(ratings), repeats)
    tuned_cpu = CPU_TIMES[-1]

    log("L-BFGS (the paper's optimiser, scipy, numpy gradient) ...")
    t = time.perf_counter()
    lb = fit_lbfgs(ratings, tol=1e-10, max_iter=20000)
    lbfgs_s = time.perf_counter() - t
    lbfgs_loss = objective(lb.arrays, ratings)
    if args.quick:
        ref_loss, ref_s, ref_iter = float("nan"), float("nan"), 0
    else:
        log("fully converged L-BFGS (ftol 0, gtol 1e-9) ...")
        t = time.perf_counter()
        ref = fit_lbfgs(ratings, tol=0.0, max_iter=50000)
        ref_s, ref_loss, ref_iter = time.perf_counter() - t, objective(ref.arrays, ratings), ref.n_iter

    log("new user from 12 probes ...")
    rng = np.random.default_rng(0)
    probe_sets = []
    for _ in range(200):
        rows = rng.choice(len(model.pairs_), 12, replace=False)
        probe_sets.append({model.pairs_[i]: float(rng.choice([0.0, 0.5, 1.0])) for i in rows})
    pairs = list(model.pairs_)

    def new_users():
        for probes in probe_sets:
            model.fit_new_user(probes)

    def new_users_predict():
        for probes in probe_sets:
            model.predict_new_user(probes, pairs)

    new_s, _ = median_time(new_users, max(5, repeats))
    new_s /= len(probe_sets)

    def tuned_new_users():
        for probes in probe_sets:
            tuned.fit_new_user(probes)

    tuned_new_s, _ = median_time(tuned_new_users, max(5, repeats))
    tuned_new_s /= len(probe_sets)
    new_pred_s, _ = median_time(new_users_predict, max(5, repeats))
    new_pred_s /= len(probe_sets)

    log("held-out macro-F and scikit-surprise ...")
    train, test = held_out_split(ratings)
    our_f = ours_heldout_f(train, test)
    sp_s, sp_f, sp_note = surprise_runs(ratings, train, test, repeats)

    growth = []
    n = 1e4
    while n <= max_ratings * 1.0001:
        log(f"growth: {int(n):,} ratings ...")
        growth.append(growth_point(int(n)))
        n *= 10
    load_after = load()

    w = 34
    print("tidyplan preference engine benchmark (synthetic data; not the paper's data)")
    print(f"machine load before: {load_before}")
    print(f"machine load after:  {load_after}")
    print(f"data: {source}: {len(ratings.pairs)} pairs x {len(ratings.users)} users, {len(ratings)} ratings, K=3, "
          f"lambda=0.01; medians of {repeats} runs in process")
    print()
    print(f"{'measure':<{w}} {'ours':>12} {'anchor (same run)':>20} {'ratio':>8}   goal / paper")
    print("-" * 100)
    print(f"{'batch fit to the minimum':<{w}} {fit_s * 1e3:>10.1f}ms {lbfgs_s * 1e3:>18.0f}ms "
          f"{fit_s / lbfgs_s:>8.3f}   goal <= 50 ms; anchor: numpy L-BFGS (issue: ~4.8 s), paper ~4 s")
    print(f"{'  same, CPU time of this process':<{w}} {fit_cpu * 1e3:>10.1f}ms {'':>20} {'':>8}   "
          "(what the wall time would be on an idle core)")
    print(f"{'batch fit, our tuned engine':<{w}} {tuned_s * 1e3:>10.1f}ms {lbfgs_s * 1e3:>18.0f}ms "
          f"{tuned_s / lbfgs_s:>8.3f}   goal <= 50 ms; the fit above + cut-offs (CPU {tuned_cpu * 1e3:.1f} ms)")
    if sp_s is not None:
        print(f"{'batch fit vs scikit-surprise SVD':<{w}} {fit_s * 1e3:>10.1f}ms {sp_s * 1e3:>18.1f}ms "
              f"{fit_s / sp_s:>8.2f}   surprise SGD 20 epochs K=3 (issue: ~55 ms); {sp_note}")
        print(f"{'  same, CPU time':<{w}} {fit_cpu * 1e3:>10.1f}ms {SURPRISE_CPU[-1] * 1e3:>18.1f}ms "
              f"{fit_cpu / SURPRISE_CPU[-1]:>8.2f}")
    else:
        print(f"{'batch fit vs scikit-surprise SVD':<{w}} {fit_s * 1e3:>10.1f}ms {'n/a':>20} {'':>8}   {sp_note}")
    print(f"{'new user, 12 probes (solve)':<{w}} {new_s * 1e3:>10.4f}ms {'':>20} {'':>8}   goal <= 0.2 ms; paper 10-20 ms")
    print(f"{'new user, 12 probes, tuned engine':<{w}} {tuned_new_s * 1e3:>10.4f}ms {new_s * 1e3:>18.4f}ms "
          f"{tuned_new_s / new_s:>8.2f}   goal <= 0.2 ms; anchor: the paper's solve above")
    print(f"{'new user + predict all pairs':<{w}} {new_pred_s * 1e3:>10.4f}ms {'':>20} {'':>8}   "
          f"({len(pairs)} pairs)")
    print()
    print(f"{'loss at the end of the fit':<{w}} {our_loss:>12.6f}")
    print(f"{'  L-BFGS (ftol 1e-10)':<{w}} {lbfgs_loss:>12.6f}   ({lb.n_iter} iterations, {lbfgs_s:.2f} s)")
    if not args.quick:
        print(f"{'  L-BFGS fully converged':<{w}} {ref_loss:>12.6f}   ({ref_iter} iterations, {ref_s:.2f} s); "
              f"ours - converged = {our_loss - ref_loss:+.2e} ({(our_loss - ref_loss) / ref_loss:+.1e} relative)")
    print(f"{'held-out macro-F (10% of ratings)':<{w}} {our_f:>12.3f}   surprise: "
          f"{'n/a' if sp_f is None else f'{sp_f:.3f}'} (issue: surprise ~0.1 lower)")
    print()
    print("cost growth (planted rank-3 data, 1,000 pairs, ~30 ratings per user; peak = traced numpy/Python "
          "memory during the fit)")
    print(f"{'ratings':>12} {'users':>9} {'fit s':>9} {'cpu s':>9} {'s per 1e6':>10} {'peak MB':>9} "
          f"{'MB per 1e6':>11} {'iters':>6}")
    for g in growth:
        print(f"{g['ratings']:>12,} {g['users']:>9,} {g['seconds']:>9.3f} {g['cpu']:>9.3f} "
              f"{g['seconds'] / g['ratings'] * 1e6:>10.3f} "
              f"{g['peak_mb']:>9.1f} {g['peak_mb'] / g['ratings'] * 1e6:>11.1f} {g['iterations']:>6}"
              f"{'' if g['converged'] else '  (not converged)'}")
    print("goal: linear growth, 1e7 ratings in under a minute and a few GB at most")
    if args.plot:
        plot_growth(growth, args.plot, load_after)
        print(f"plot: {args.plot}")
    return 0


def plot_growth(growth: list[dict], path: str, load_text: str) -> None:
    """Log-log plot of fit time (wall and CPU) and peak memory against the number of ratings."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from tidyplan.atomic import atomic_write_bytes

    n = np.array([g["ratings"] for g in growth], dtype=float)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    ax1.loglog(n, [g["seconds"] for g in growth], "o-", label="wall (shared machine)")
    ax1.loglog(n, [g["cpu"] for g in growth], "s-", label="CPU")
    ax1.loglog(n, n / n[-1] * growth[-1]["cpu"], "k:", label="linear")
    ax1.axhline(60, color="r", lw=0.8, ls="--", label="goal at 1e7: < 60 s")
    ax1.set_xlabel("known ratings")
    ax1.set_ylabel("fit time to the minimum [s]")
    ax1.legend(fontsize=8)
    ax2.loglog(n, [g["peak_mb"] for g in growth], "o-", label="peak traced memory in the fit")
    ax2.loglog(n, n / n[-1] * growth[-1]["peak_mb"], "k:", label="linear")
    ax2.set_xlabel("known ratings")
    ax2.set_ylabel("MB")
    ax2.legend(fontsize=8)
    fig.suptitle("tidyplan fit (K=3, planted synthetic data, 1,000 pairs): cost growth\n" + load_text, fontsize=9)
    fig.tight_layout()
    import io

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    atomic_write_bytes(path, buf.getvalue())


if __name__ == "__main__":
    sys.exit(main())
