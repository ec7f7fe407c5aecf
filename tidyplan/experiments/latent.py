"""The K sweep: RMSE on the known ratings and F-score on hidden ones for K latent dimensions."""

from __future__ import annotations

import numpy as np

from tidyplan.experiments import anchors
from tidyplan.experiments.metrics import class_scores, round_to_classes
from tidyplan.experiments.protocol import (choose_users, engine_name, fit, predict_batch, random_probes, run_count,
                                           split_user, with_users)
from tidyplan.experiments.report import Plot, Progress, Result, Table
from tidyplan.preferences.model import rmse

DEFAULT_RUNS = 2  # --protocol ours
PAPER_RUNS = 50


def run(scenario=None, *, runs: int | None = None, seed: int = 0, quiet: bool = False,
        ks=(3, 6, 9, 15), probes=(4, 8, 12, 16, 20), test_users: int = 50, reg: float = 0.01,
        tol: float = 1e-5, protocol: str = "paper") -> Result:
    """The paper's K experiment (section VI-B2): per K, runs of `test_users` users with P random probes.

    RMSE is over the known ratings the model was trained on (all other users plus the probes), the
    F-score over the hidden ratings, rounded to the nearest rating class. Fits stop at relative loss
    change `tol` (1e-5: within ~1 % of the converged loss at K=15, which otherwise needs minutes).
    The K sweep studies the paper's model, so both protocols fit it (nothing of ours would be
    measured); they differ in the run count only (paper 50).
    """
    from tidyplan.scenarios import load_scenario

    scenario = scenario if scenario is not None else load_scenario("groceries", seed)
    runs = run_count(runs, protocol, PAPER_RUNS, DEFAULT_RUNS)
    ratings = scenario.ratings
    classes = sorted(set(ratings.values.tolist()))
    rng = np.random.default_rng(seed)
    progress = Progress("k-sweep", runs * len(probes) * len(ks), quiet)
    f = {k: {p: [] for p in probes} for k in ks}
    err = {k: {p: [] for p in probes} for k in ks}
    fit_rmse = {k: [] for k in ks}
    for r in range(runs):
        tests = choose_users(ratings, test_users, max(probes), rng)
        train = ratings.subset_users([u for u in ratings.users if u not in set(tests)])
        known = {u: ratings.user_ratings(u) for u in tests}
        for p in probes:
            users = [split_user(known[u], random_probes(known[u], p, rng), u) for u in tests]
            matrix = with_users(train, users)
            for k in ks:
                model = fit(matrix, k, reg, seed + r, tol=tol)
                fit_rmse[k].append(rmse(model, matrix))
                truth, pred = [], []
                for t in users:
                    pairs, values = predict_batch(model, t)
                    truth += [t.hidden[q] for q in pairs]
                    pred += list(values)
                truth, rounded = np.array(truth), round_to_classes(np.array(pred), classes)
                f[k][p].append(class_scores(truth, rounded, classes)["mean"]["f"])
                err[k][p].append(float(np.mean(np.abs(truth - rounded))))
                progress.step(f"run {r + 1}: P={p} K={k}")
    f_mean = {f"K={k}": [float(np.mean(f[k][p])) for p in probes] for k in ks}
    e_mean = {f"K={k}": [float(np.mean(err[k][p])) for p in probes] for k in ks}
    rmse_mean = {k: float(np.mean(fit_rmse[k])) for k in ks}
    config = {"scenario": scenario.name, "synthetic": scenario.synthetic, "protocol": protocol, "runs": runs,
              "paper_runs": PAPER_RUNS, "seed": seed, "engine": engine_name("paper"),
              "test_users": test_users, "K": list(ks), "P": list(probes), "lambda": reg, "tol": tol}
    tables = [
        Table(f"K sweep (--protocol {protocol}): RMSE on known (training) ratings, synthetic", ["K", "RMSE"],
              [[k, rmse_mean[k]] for k in ks],
              note=f"{runs} runs (paper: {PAPER_RUNS}) x {test_users} test users. paper: {anchors.K_SWEEP}"),
        Table("K sweep: mean F-score on hidden ratings vs P (random probes), synthetic",
              ["P"] + [f"K={k}" for k in ks], [[p] + [f_mean[f'K={k}'][i] for k in ks] for i, p in enumerate(probes)]),
    ]
    plots = [
        Plot("rmse", f"K sweep: RMSE on known ratings ({runs} runs)", "latent dimensions K", "RMSE",
             list(ks), {"RMSE": [rmse_mean[k] for k in ks]}),
        Plot("fscore", f"K sweep: F-score on hidden ratings ({runs} runs)", "number of probes P",
             "mean F-score (no/maybe/yes)", list(probes), f_mean),
    ]
    data = {"K": list(ks), "P": list(probes), "rmse": rmse_mean, "f_mean": f_mean, "error": e_mean,
            "paper": anchors.K_SWEEP}
    return Result("k-sweep", config, data, tables, plots, synthetic=scenario.synthetic)
