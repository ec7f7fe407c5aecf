"""Toys: F-score vs P for CF, CF-rand, Baseline-I/II, and how often the participant's boxes come back."""

from __future__ import annotations

import numpy as np

from tidyplan.experiments import anchors
from tidyplan.experiments.metrics import class_scores, round_to_classes, same_partition
from tidyplan.experiments.protocol import (check_protocol, classify, engine_name, factor_probes, fit, pair_means,
                                           predict_batch, predict_means, random_probes, run_count, split_user,
                                           with_users)
from tidyplan.experiments.report import Plot, Progress, Result, Table

METHODS = ("CF", "CF-rand", "Baseline-I", "Baseline-II")
DEFAULT_RUNS = 3  # --protocol ours
PAPER_RUNS = 20


def _arrange(objects, truth_probes, predicted, max_containers, seed):
    from tidyplan.preferences.grouping import arrange
    from tidyplan.preferences.ratings import pair_key

    def rating(a, b):
        key = pair_key(a, b)
        return truth_probes[key] if key in truth_probes else predicted[key]

    return arrange(objects, rating, max_containers, seed)


def run(scenario=None, *, runs: int | None = None, seed: int = 0, quiet: bool = False,
        probes=(50, 100, 150, 200, 250, 300), k: int = 3, reg: float = 0.01, protocol: str = "paper") -> Result:
    """The paper's toys protocol (section VI-A) on `scenario` (default: toys).

    Each participant's full column (1 same box, 0 different boxes) is the truth; a method sees P of its
    pairs as probes and predicts the rest, rounded to 0/1. The boxes are then recomputed by spectral
    clustering from probes plus predictions (at most as many boxes as the scenario has) and count as a
    success when number and content of boxes equal the participant's.

    protocol "paper": each participant's probe column joins the bootstrapped matrix alone and is fitted
    on its own (one fit per participant, P and strategy), 20 runs. protocol "ours": all participants'
    probe columns join the matrix in one batch fit per P and strategy (15 times cheaper), our engine.
    """
    from tidyplan.preferences.ratings import probes_from_arrangement
    from tidyplan.scenarios import load_scenario

    check_protocol(protocol)
    scenario = scenario if scenario is not None else load_scenario("toys", seed)
    runs = run_count(runs, protocol, PAPER_RUNS, DEFAULT_RUNS)
    if not scenario.arrangements:
        from tidyplan.errors import InputError
        raise InputError("the toys experiment needs participants' arrangements (--arrangements DIR)")
    ratings = scenario.ratings
    max_boxes = max(len(scenario.containers), max(len(a) for a in scenario.arrangements))
    columns = {f"participant_{n + 1:02d}": probes_from_arrangement(a) for n, a in enumerate(scenario.arrangements)}
    truth_groups = {u: [list(g) for g in a.values() if g] for u, a in zip(columns, scenario.arrangements)}
    objects = {u: sorted({o for g in truth_groups[u] for o in g}) for u in columns}
    rng = np.random.default_rng(seed)
    probe_model = fit(ratings, k, reg, seed, protocol=protocol)
    progress = Progress("toys", runs * 2 * len(probes), quiet)
    f_runs = {m: {p: [] for p in probes} for m in METHODS}
    success = {m: {p: [] for p in probes} for m in METHODS}
    for r in range(runs):
        for p in probes:
            for strategy, cf_name, base_name in (("factor", "CF", "Baseline-I"), ("random", "CF-rand", "Baseline-II")):
                users = []
                for u, col in columns.items():
                    chosen = factor_probes(probe_model, col, p, rng) if strategy == "factor" else random_probes(col, p, rng)
                    users.append(split_user(col, chosen, u))
                if protocol == "paper":  # one fit per participant, her column alone beside the crowd
                    models = {t.user: fit(with_users(ratings, [t]), k, reg, seed + r) for t in users}
                else:
                    model = fit(with_users(ratings, users), k, reg, seed + r, protocol=protocol)
                    models = {t.user: model for t in users}
                means = pair_means(with_users(ratings, users))
                for name, predict in ((cf_name, lambda t: predict_batch(models[t.user], t)),
                                      (base_name, lambda t: predict_means(means, t))):
                    truth, pred, wins = [], [], []
                    for t in users:
                        pairs, values = predict(t)
                        truth += [t.hidden[q] for q in pairs]
                        pred += list(values)
                        predicted = dict(zip(pairs, values.tolist()))
                        # A pair nobody rated falls back to "apart" so that grouping can still run.
                        predicted.update({q: 0.0 for q in t.hidden if q not in predicted})
                        groups = _arrange(objects[t.user], t.probes, predicted, max_boxes, seed + r)
                        wins.append(same_partition(groups, truth_groups[t.user]))
                    rounded = (classify(models[users[0].user], np.array(pred), (0.0, 1.0), p) if name == cf_name
                               else round_to_classes(np.array(pred), (0.0, 1.0)))
                    f_runs[name][p].append(class_scores(np.array(truth), rounded, (0.0, 1.0))["mean"]["f"])
                    success[name][p].append(float(np.mean(wins)))
                progress.step(f"run {r + 1}: P={p} {strategy}")
    f_mean = {m: [float(np.mean(f_runs[m][p])) for p in probes] for m in METHODS}
    s_mean = {m: [float(np.mean(success[m][p])) for p in probes] for m in METHODS}
    config = {"scenario": scenario.name, "synthetic": scenario.synthetic, "protocol": protocol, "runs": runs,
              "paper_runs": PAPER_RUNS, "seed": seed, "participants": len(columns), "P": list(probes), "K": k,
              "lambda": reg, "max_boxes": max_boxes, "engine": engine_name(protocol),
              "fits": "one per participant" if protocol == "paper" else "one batch for all participants"}
    tables = [
        Table(f"Toys (--protocol {protocol}): mean F-score (no/yes) vs P (synthetic); paper: CF, CF-rand ~0.98, "
              "baselines ~0.89",
              ["P"] + list(METHODS), [[p] + [f_mean[m][i] for m in METHODS] for i, p in enumerate(probes)],
              note=f"{runs} runs (paper: {PAPER_RUNS}) x {len(columns)} participants; {config['fits']}."),
        Table(f"Toys (--protocol {protocol}): box-arrangement success rate vs P (synthetic) with the paper's "
              "stated values",
              ["P"] + list(METHODS) + [f"paper {m}" for m in METHODS],
              [[p] + [s_mean[m][i] for m in METHODS]
               + [anchors.TOYS_SUCCESS.get(m, {}).get(p, "") for m in METHODS] for i, p in enumerate(probes)]),
    ]
    plots = [
        Plot("fscore", f"Toys: mean F-score vs probes ({runs} runs x {len(columns)} participants)",
             "number of probes P", "mean F-score (no/yes)", list(probes), f_mean,
             anchors={m: ([probes[0], probes[-1]], [v, v]) for m, v in anchors.TOYS_F.items()}, ylim=(0.5, 1.01)),
        Plot("success", f"Toys: boxes recovered exactly ({runs} runs x {len(columns)} participants)",
             "number of probes P", "success rate", list(probes), s_mean,
             anchors={m: (sorted(v), [v[x] for x in sorted(v)]) for m, v in anchors.TOYS_SUCCESS.items()},
             ylim=(0, 1.02)),
    ]
    data = {"P": list(probes), "f_mean": f_mean, "success": s_mean,
            "paper": {"f": anchors.TOYS_F, "success": anchors.TOYS_SUCCESS}}
    return Result("toys", config, data, tables, plots, synthetic=scenario.synthetic)
