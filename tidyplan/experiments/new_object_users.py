"""How predictions for a new object improve as more users rate pairs with it (paper sec. VI-B)."""

from __future__ import annotations

import numpy as np

from tidyplan.experiments.metrics import class_scores, round_to_classes
from tidyplan.experiments.report import Plot, Progress, Result, Table

DEFAULT_RUNS = 2  # --protocol ours
PAPER_RUNS = 20
PAPER_OBJECTS = 20  # the paper: 20 objects, those with at least 300 user ratings
PAPER_MIN_RATERS = 300
PAPER_STEPS = tuple(range(0, 301, 25))  # training users added in increments of 25
OUR_STEPS = (0, 25, 50, 100, 200)
OUR_OBJECTS = 3
PAPER_NOTE = ("paper (real data): CF's mean F-score rises steadily with the number of training users who rated "
              "the object (increments of 25), while the mean-rating baseline stays flat")


def _f(truth, pred, classes) -> float:
    if not len(truth):
        return float("nan")
    return class_scores(np.array(truth), round_to_classes(np.array(pred), classes), classes)["mean"]["f"]


def run(scenario=None, *, runs: int | None = None, seed: int = 0, quiet: bool = False,
        objects=None, steps=None, test_users: int = 10, k: int = 3, reg: float = 0.01,
        protocol: str = "paper") -> Result:
    """For each object: drop every column that rated it, hold out `test_users` of them (their other
    ratings stay, their ratings with the object are hidden), then add back n of the other raters'
    full columns for n in `steps` and predict the hidden ratings with CF (a fitted PreferenceModel)
    and with the mean over training users. At n = 0 CF knows no pair with the object, so the
    mixture of experts (the scenario's expert set) stands in: the cold start the experts cover.

    protocol "paper": the 20 most-rated objects among those with at least 300 raters, n = 0, 25, ...,
    300, 20 runs. protocol "ours": the 3 most-rated objects, n = 0, 25, 50, 100, 200, 2 runs, our engine.
    """
    from tidyplan.experiments.new_objects import _experts_for
    from tidyplan.experiments.protocol import classify, fit, run_count
    from tidyplan.preferences.experts.mixture import MixtureOfExperts
    from tidyplan.scenarios import load_scenario

    scenario = scenario if scenario is not None else load_scenario("groceries", seed)
    runs = run_count(runs, protocol, PAPER_RUNS, DEFAULT_RUNS)
    paper = protocol == "paper"
    steps = (PAPER_STEPS if paper else OUR_STEPS) if steps is None else tuple(steps)
    ratings = scenario.ratings
    classes = tuple(sorted({float(v) for v in np.unique(ratings.values)}))
    experts = _experts_for(scenario.name)
    columns = {u: ratings.user_ratings(u) for u in ratings.users}
    raters = {o: [u for u, c in columns.items() if any(o in p for p in c)] for o in ratings.objects}
    if objects is None:  # the most-rated objects (paper: 20 of those with >= 300 raters; ours: 3)
        ranked = sorted(raters, key=lambda o: (-len(raters[o]), o))
        if paper:
            ranked = [o for o in ranked if len(raters[o]) >= PAPER_MIN_RATERS] or ranked
        objects = ranked[:PAPER_OBJECTS if paper else OUR_OBJECTS]
    steps = [n for n in steps if n <= max(len(raters[o]) for o in objects) - test_users]
    rng = np.random.default_rng(seed)
    f = {m: {o: {n: [] for n in steps} for o in objects} for m in ("CF", "mean rating", "experts E*")}
    progress = Progress("new-object-users", runs * len(objects) * len(steps), quiet)
    for r in range(runs):
        for o in objects:
            pool = list(raters[o])
            order = [pool[i] for i in rng.permutation(len(pool))]
            tests, train = order[:test_users], order[test_users:]
            others = [u for u in ratings.users if u not in set(pool)]
            base = ratings.subset_users(others)
            for t in tests:
                probes = {p: v for p, v in columns[t].items() if o not in p}
                if probes:
                    base = base.with_user("test:" + t, probes)
            hidden = {t: {p: v for p, v in columns[t].items() if o in p} for t in tests}
            for n in steps:
                matrix = base
                for u in train[:n]:
                    matrix = matrix.with_user(u, columns[u])
                truth, cf, mean_pred, ex_truth, ex_pred = [], [], [], [], []
                if n > 0:
                    model = fit(matrix, k, reg, seed + r, protocol=protocol)
                    sums: dict = {}
                    for u in train[:n]:
                        for p, v in columns[u].items():
                            if o in p:
                                s = sums.setdefault(p, [0.0, 0])
                                s[0] += v
                                s[1] += 1
                    for t in tests:
                        if "test:" + t not in matrix.user_index:
                            continue
                        pairs = [p for p in hidden[t] if model.knows(p) and p in sums]
                        if pairs:
                            truth += [hidden[t][p] for p in pairs]
                            cf += model.predict("test:" + t, pairs).tolist()
                            mean_pred += [sums[p][0] / sums[p][1] for p in pairs]
                for t in tests:
                    probes = {p: v for p, v in columns[t].items() if o not in p}
                    if not probes:
                        continue
                    pairs = list(hidden[t])
                    pred = MixtureOfExperts(experts).fit(probes, ratings.objects).predict(pairs)
                    ok = ~np.isnan(pred)
                    ex_truth += [hidden[t][p] for p, g in zip(pairs, ok) if g]
                    ex_pred += pred[ok].tolist()
                f["CF"][o][n].append(_f(truth, classify(model, cf, classes) if cf else cf, classes))
                f["mean rating"][o][n].append(_f(truth, mean_pred, classes))
                f["experts E*"][o][n].append(_f(ex_truth, ex_pred, classes))
                progress.step(f"run {r + 1}: {o} n={n}")
    mean = {m: {o: [float(np.nanmean(f[m][o][n])) if not np.all(np.isnan(f[m][o][n])) else float("nan")
                    for n in steps] for o in objects} for m in f}
    overall = {m: [float(np.nanmean([mean[m][o][i] for o in objects])) if not all(np.isnan(mean[m][o][i]) for o in objects)
                   else float("nan") for i in range(len(steps))] for m in f}
    series = {f"{m} (mean of objects)": overall[m] for m in f}
    shown = objects[:3]  # a few objects individually, as the paper shows two; all are in the JSON data
    series.update({f"CF {o}": mean["CF"][o] for o in shown})
    tables = [Table(f"{scenario.name} (--protocol {protocol}): F-score for a new object vs training users who rated "
                    "it (synthetic)",
                    ["training users"] + [f"{m}" for m in f] + [f"CF {o}" for o in shown],
                    [[n] + [overall[m][i] for m in f] + [mean["CF"][o][i] for o in shown]
                     for i, n in enumerate(steps)],
                    note=f"{runs} runs (paper: {PAPER_RUNS}) x {test_users} test users per object, {len(objects)} "
                         "objects; at 0 users only the experts predict. "
                         + PAPER_NOTE)]
    plots = [Plot("users", f"{scenario.name}: new-object F-score vs users who rated it", "training users",
                  "mean F-score", list(steps), series, ylim=(0, 1.02))]
    config = {"scenario": scenario.name, "synthetic": scenario.synthetic, "protocol": protocol, "runs": runs,
              "paper_runs": PAPER_RUNS, "seed": seed,
              "objects": list(objects), "steps": list(steps), "test_users": test_users, "K": k, "lambda": reg}
    return Result("new-object-users", config, {"f": mean, "overall": overall, "paper": PAPER_NOTE}, tables, plots,
                  synthetic=scenario.synthetic)
