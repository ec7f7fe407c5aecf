"""CF-rand': a fixed pair model from N training users predicting new users, against batch learning."""

from __future__ import annotations

import numpy as np

from tidyplan.errors import InputError
from tidyplan.experiments import anchors
from tidyplan.experiments.metrics import class_scores
from tidyplan.experiments.protocol import (check_protocol, choose_users, classify, engine_name, fit, predict_batch,
                                           predict_fixed, random_probes, run_count, split_user, with_users)
from tidyplan.experiments.report import Plot, Progress, Result, Table

DEFAULT_RUNS = 3  # --protocol ours
PAPER_RUNS = 50


def run(scenario=None, *, runs: int | None = None, seed: int = 0, quiet: bool = False,
        sizes=(100, 250, 500, 750, 1000), probes=(4, 8, 12, 16, 20), test_users: int = 100,
        batch_p: int = 12, k: int = 3, reg: float = 0.01, protocol: str = "paper") -> Result:
    """The paper's new-user experiment (section VI-B3) on `scenario` (default: groceries).

    Per run, `test_users` users are held out; for each N the pair biases and factors are learned from
    N other users (R_N), and each test user's bias and factors from P random probes alone (CF-rand').
    At P = `batch_p` the batch alternative (CF-rand: R_N plus the test users' probe columns, refitted)
    is scored beside it by the mean error of rounded predictions. The protocols differ in the run
    count (paper 50) and the engine (`protocol.fit`).
    """
    from tidyplan.scenarios import load_scenario

    check_protocol(protocol)
    scenario = scenario if scenario is not None else load_scenario("groceries", seed)
    runs = run_count(runs, protocol, PAPER_RUNS, DEFAULT_RUNS)
    ratings = scenario.ratings
    if max(sizes) + test_users > len(ratings.users):
        raise InputError(f"{len(ratings.users)} users cannot give {test_users} test users plus "
                         f"{max(sizes)} training users")
    classes = sorted(set(ratings.values.tolist()))
    rng = np.random.default_rng(seed)
    progress = Progress("new-users", runs * len(sizes), quiet)
    f = {n: {p: [] for p in probes} for n in sizes}
    err = {n: {p: [] for p in probes} for n in sizes}
    batch_err = {n: [] for n in sizes}
    batch_f = {n: [] for n in sizes}

    def score(users, predict, model, p):
        truth, pred = [], []
        for t in users:
            pairs, values = predict(t)
            truth += [t.hidden[q] for q in pairs]
            pred += list(values)
        truth, rounded = np.array(truth), classify(model, np.array(pred), classes, p)
        return class_scores(truth, rounded, classes)["mean"]["f"], float(np.mean(np.abs(truth - rounded)))

    for r in range(runs):
        tests = choose_users(ratings, test_users, max(probes), rng)
        pool = [u for u in ratings.users if u not in set(tests)]
        pool = [pool[i] for i in rng.permutation(len(pool))]
        known = {u: ratings.user_ratings(u) for u in tests}
        split = {p: [split_user(known[u], random_probes(known[u], p, rng), u) for u in tests] for p in probes}
        for n in sizes:
            train = ratings.subset_users(pool[:n])  # R_100 within R_250 ... as the paper grows R_N
            model = fit(train, k, reg, seed + r, protocol=protocol)
            for p in probes:
                fs, e = score(split[p], lambda t: predict_fixed(model, t), model, p)
                f[n][p].append(fs)
                err[n][p].append(e)
            if batch_p in split:
                batch = fit(with_users(train, split[batch_p]), k, reg, seed + r, protocol=protocol)
                fs, e = score(split[batch_p], lambda t: predict_batch(batch, t), batch, batch_p)
                batch_f[n].append(fs)
                batch_err[n].append(e)
            progress.step(f"run {r + 1}: N={n}")
    f_mean = {f"N={n}": [float(np.mean(f[n][p])) for p in probes] for n in sizes}
    e_fixed = {n: float(np.mean(err[n][batch_p])) for n in sizes} if batch_p in probes else {}
    e_batch = {n: float(np.mean(batch_err[n])) for n in sizes} if batch_p in probes else {}
    config = {"scenario": scenario.name, "synthetic": scenario.synthetic, "protocol": protocol, "runs": runs,
              "paper_runs": PAPER_RUNS, "seed": seed, "engine": engine_name(protocol),
              "test_users": test_users, "N": list(sizes), "P": list(probes), "K": k, "lambda": reg}
    tables = [Table(f"CF-rand' (fixed pair model from N training users, --protocol {protocol}): mean F-score vs P, "
                    "synthetic",
                    ["P"] + [f"N={n}" for n in sizes],
                    [[p] + [f_mean[f"N={n}"][i] for n in sizes] for i, p in enumerate(probes)],
                    note=f"{runs} runs (paper: {PAPER_RUNS}) x {test_users} test users. paper: {anchors.NEW_USERS}")]
    plots = [Plot("fscore", f"CF-rand': F-score vs probes by training users N ({runs} runs)",
                  "number of probes P", "mean F-score", list(probes), f_mean)]
    if batch_p in probes:
        tables.append(Table(f"Mean error at P={batch_p}: CF-rand' (fixed) vs CF-rand (batch), synthetic",
                            ["N", "CF-rand'", "CF-rand (batch)", "CF-rand' F", "CF-rand F", "paper (both)"],
                            [[n, e_fixed[n], e_batch[n], float(np.mean(f[n][batch_p])), float(np.mean(batch_f[n])),
                              anchors.NEW_USERS_ERROR_P12.get(n, "")] for n in sizes]))
        plots.append(Plot("error_p12", f"Mean error at P={batch_p}: fixed pair model vs batch ({runs} runs)",
                          "training users N", "mean prediction error", list(sizes),
                          {"CF-rand'": [e_fixed[n] for n in sizes], "CF-rand": [e_batch[n] for n in sizes]},
                          anchors={"CF-rand'": (sorted(anchors.NEW_USERS_ERROR_P12),
                                                [anchors.NEW_USERS_ERROR_P12[x] for x in sorted(anchors.NEW_USERS_ERROR_P12)])}))
    data = {"N": list(sizes), "P": list(probes), "f_mean": f_mean, "error_fixed": e_fixed, "error_batch": e_batch,
            "paper": {"error_p12": anchors.NEW_USERS_ERROR_P12, "note": anchors.NEW_USERS}}
    return Result("new-users", config, data, tables, plots, synthetic=scenario.synthetic)
