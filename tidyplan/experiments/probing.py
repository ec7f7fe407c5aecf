"""Groceries: F-score and error vs number of probes P for CF, CF-rand, Baseline-I/II; detail at P=12."""

from __future__ import annotations

import numpy as np

from tidyplan.experiments import anchors
from tidyplan.experiments.metrics import class_scores, error_distribution, round_to_classes
from tidyplan.experiments.protocol import (check_protocol, choose_users, classify, engine_name, factor_probes,
                                           fit, pair_means, predict_batch, predict_means, random_probes, run_count,
                                           split_user, with_users)
from tidyplan.experiments.report import Plot, Progress, Result, Table

METHODS = ("CF", "CF-rand", "Baseline-I", "Baseline-II")
DEFAULT_RUNS = 5  # --protocol ours
PAPER_RUNS = 50


def run(scenario=None, *, runs: int | None = None, seed: int = 0, quiet: bool = False,
        probes=(4, 8, 12, 16, 20), test_users: int = 50, k: int = 3, reg: float = 0.01,
        detail_p: int = 12, protocol: str = "paper") -> Result:
    """The paper's groceries probing protocol (section VI-B1) on `scenario` (default: groceries).

    Each run draws `test_users` random users, gives each method P of their known ratings as probes,
    hides the rest, and scores the predictions rounded to the nearest rating class. CF and CF-rand
    learn the test columns in batch with all other users; CF and Baseline-I probe by k-means over the
    pair factors of a model fitted to the other users. The protocols differ only in the run count
    and the engine (`protocol.fit`): "paper" the paper's model and rounding, "ours" our engine.
    """
    from tidyplan.scenarios import load_scenario

    check_protocol(protocol)
    scenario = scenario if scenario is not None else load_scenario("groceries", seed)
    runs = run_count(runs, protocol, PAPER_RUNS, DEFAULT_RUNS)
    ratings = scenario.ratings
    classes = sorted(set(ratings.values.tolist()))
    rng = np.random.default_rng(seed)
    progress = Progress("groceries", runs * (1 + 2 * len(probes)), quiet)
    per_run = {m: {p: [] for p in probes} for m in METHODS}  # list of (mean F, mean error) per run
    pooled = {m: ([], []) for m in METHODS}  # truth, rounded prediction at P = detail_p
    for r in range(runs):
        tests = choose_users(ratings, test_users, max(probes), rng)
        train = ratings.subset_users([u for u in ratings.users if u not in set(tests)])
        probe_model = fit(train, k, reg, seed + r, protocol=protocol)
        progress.step(f"run {r + 1}: probe model")
        known = {u: ratings.user_ratings(u) for u in tests}
        for p in probes:
            for strategy, cf_name, base_name in (("factor", "CF", "Baseline-I"), ("random", "CF-rand", "Baseline-II")):
                choose = (lambda kn: factor_probes(probe_model, kn, p, rng)) if strategy == "factor" else \
                    (lambda kn: random_probes(kn, p, rng))
                users = [split_user(known[u], choose(known[u]), u) for u in tests]
                matrix = with_users(train, users)
                model = fit(matrix, k, reg, seed + r, protocol=protocol)
                means = pair_means(matrix)
                for name, predict in ((cf_name, lambda t: predict_batch(model, t)),
                                      (base_name, lambda t: predict_means(means, t))):
                    truth, pred = [], []
                    for t in users:
                        pairs, values = predict(t)
                        truth += [t.hidden[q] for q in pairs]
                        pred += list(values)
                    truth = np.array(truth)
                    rounded = (classify(model, np.array(pred), classes, p) if name == cf_name
                               else round_to_classes(np.array(pred), classes))
                    per_run[name][p].append((class_scores(truth, rounded, classes)["mean"]["f"],
                                             float(np.mean(np.abs(truth - rounded)))))
                    if p == detail_p:
                        pooled[name][0].append(truth)
                        pooled[name][1].append(rounded)
                progress.step(f"run {r + 1}: P={p} {strategy}")
    return _result(scenario, runs, seed, probes, test_users, k, reg, detail_p, classes, per_run, pooled, protocol)


def _result(scenario, runs, seed, probes, test_users, k, reg, detail_p, classes, per_run, pooled,
            protocol) -> Result:
    f_mean = {m: [float(np.mean([x[0] for x in per_run[m][p]])) for p in probes] for m in METHODS}
    f_sd = {m: [float(np.std([x[0] for x in per_run[m][p]])) for p in probes] for m in METHODS}
    err = {m: [float(np.mean([x[1] for x in per_run[m][p]])) for p in probes] for m in METHODS}
    detail = {}
    if detail_p in probes:
        for m in METHODS:
            truth, pred = np.concatenate(pooled[m][0]), np.concatenate(pooled[m][1])
            detail[m] = {"classes": class_scores(truth, pred, classes), "errors": error_distribution(truth, pred)}
    config = {"scenario": scenario.name, "synthetic": scenario.synthetic, "protocol": protocol, "runs": runs,
              "paper_runs": PAPER_RUNS, "seed": seed, "test_users": test_users, "P": list(probes), "K": k,
              "lambda": reg, "engine": engine_name(protocol)}

    def paper(table, m, p):
        v = table.get(m, {}).get(p)
        return "" if v is None else v

    tables = [
        Table(f"Groceries (--protocol {protocol}): mean F-score (no/maybe/yes) vs P, ours (synthetic) with the "
              "paper's stated values",
              ["P"] + [f"{m}" for m in METHODS] + [f"paper {m}" for m in METHODS],
              [[p] + [f"{f_mean[m][i]:.3f}±{f_sd[m][i]:.3f}" for m in METHODS]
               + [paper(anchors.GROCERIES_F, m, p) for m in METHODS] for i, p in enumerate(probes)],
              note=f"± is the standard deviation over {runs} runs (paper: {PAPER_RUNS}) of {test_users} test users; "
                   f"--protocol {protocol}, engine: {engine_name(protocol)}."),
        Table("Mean absolute prediction error of rounded ratings vs P (synthetic) with the paper's values",
              ["P"] + list(METHODS) + [f"paper {m}" for m in METHODS],
              [[p] + [err[m][i] for m in METHODS] + [paper(anchors.GROCERIES_ERROR, m, p) for m in METHODS]
               for i, p in enumerate(probes)]),
    ]
    plots = [
        Plot("fscore", f"Groceries: mean F-score vs probes ({runs} runs)", "number of probes P",
             "mean F-score (no/maybe/yes)", list(probes), f_mean,
             anchors={m: (sorted(v), [v[x] for x in sorted(v)]) for m, v in anchors.GROCERIES_F.items()}),
        Plot("error", f"Groceries: mean prediction error vs probes ({runs} runs)", "number of probes P",
             "mean |r - round(r_hat)|", list(probes), err,
             anchors={m: (sorted(v), [v[x] for x in sorted(v)]) for m, v in anchors.GROCERIES_ERROR.items()}),
    ]
    if detail:
        rows = []
        for m in ("Baseline-I", "CF"):
            for metric, idx in (("precision", 0), ("recall", 1), ("F-score", 2)):
                key = "f" if metric == "F-score" else metric
                ours = [detail[m]["classes"].get(c, {}).get(key, float("nan")) for c in ("no", "maybe", "yes")]
                theirs = [anchors.GROCERIES_P12_CLASSES[m][c][idx] for c in ("no", "maybe", "yes")]
                rows.append([m, metric] + ours + theirs)
        tables.append(Table(f"Per-class scores at P={detail_p} (synthetic) and the paper's table",
                            ["method", "measure", "no", "maybe", "yes", "paper no", "paper maybe", "paper yes"],
                            rows))
        levels = ["0", "0.5", "1"]
        tables.append(Table(f"Distribution of absolute errors at P={detail_p} (share of predictions)",
                            ["method"] + [f"error {e}" for e in levels] + [f"paper error {e}" for e in levels],
                            [[m] + [detail[m]["errors"][e] for e in levels]
                             + [anchors.GROCERIES_P12_ERRORS.get(m, {}).get(e, "") for e in levels]
                             for m in METHODS]))
        plots.append(Plot("errors_p12", f"Groceries: error distribution at P={detail_p}", "absolute error",
                          "share of predictions", levels,
                          {m: [detail[m]["errors"][e] for e in levels] for m in ("CF", "Baseline-I")},
                          anchors={m: (levels, [anchors.GROCERIES_P12_ERRORS[m][e] for e in levels])
                                   for m in ("CF", "Baseline-I")}, kind="bar"))
    data = {"P": list(probes), "f_mean": f_mean, "f_sd": f_sd, "error": err, "detail": detail,
            "paper": {"f": anchors.GROCERIES_F, "error": anchors.GROCERIES_ERROR,
                      "p12_classes": anchors.GROCERIES_P12_CLASSES, "p12_errors": anchors.GROCERIES_P12_ERRORS}}
    return Result("groceries", config, data, tables, plots, synthetic=scenario.synthetic)
