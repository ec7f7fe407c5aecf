"""Shelving: O objects leave a participant's shelves and come back by prediction; error d vs O."""

from __future__ import annotations

import numpy as np

from tidyplan.errors import InputError
from tidyplan.experiments import anchors
from tidyplan.experiments.metrics import class_scores, min_moves, round_to_classes
from tidyplan.experiments.protocol import check_protocol, engine_name, fit, pair_means, run_count
from tidyplan.experiments.report import Plot, Progress, Result, Table

METHODS = ("CF-rand'", "Baseline-II", "Baseline-III")
DEFAULT_RUNS = 10  # --protocol ours
PAPER_RUNS = 100
MAX_SHELVES = 6  # the paper's participants could use up to six shelves


def paper_training_matrix(scenario, experts=None):
    """R' as the paper trained on it: the survey plus the experts' ratings of every pair among the
    scenario's objects that no user rated (e.g. all pairs of cake mix); no participant's column."""
    from tidyplan.experiments.new_objects import _experts_for
    from tidyplan.preferences.experts.extend import extend_ratings

    experts = experts if experts is not None else _experts_for(scenario.name)
    return extend_ratings(scenario.ratings, experts, new_objects=scenario.objects).ratings


def training_matrix(ratings, columns: dict[str, dict], held_out: str, extend=None):
    """The survey plus every other participant's full column; then `extend` (e.g. experts' R') if given.

    The paper trained on R' (survey plus ratings a mixture of experts made up for unrated pairs such
    as those of cake mix). Without experts we add the other participants' observed arrangements, the
    lifelong-learning route of the paper, so every pair of the shelf objects has ratings.
    """
    for user, col in columns.items():
        if user != held_out:
            ratings = ratings.with_user(user, col)
    return extend(ratings) if extend is not None else ratings


def run(scenario=None, *, runs: int | None = None, seed: int = 0, quiet: bool = False,
        removed=tuple(range(1, 13)), k: int = 3, reg: float = 0.01, extend=None,
        protocol: str = "paper") -> Result:
    """The paper's shelving experiment (section VI-B6) on `scenario` (default: groceries).

    For each participant and O, O random objects leave the shelves and their pairs are hidden; the
    pairs among the remaining objects are the probes. CF-rand' learns the participant's bias and
    factors from them with the pair model fixed; Baseline-II uses pair means; Baseline-III puts each
    removed object on a random shelf. d = fewest objects to move (optimal shelf matching) / O.

    protocol "paper" (Fig. 12): the pair model is trained once on R' (`paper_training_matrix`), and
    all objects are re-partitioned from probes plus predictions by spectral clustering on up to six
    shelves, so d can exceed 1 when objects that stayed end up apart. protocol "ours": each
    participant's model is trained on the survey plus the other participants' columns (then
    `extend`, if given), and the O objects are put among the shelves as they stand with
    `grouping.place` (the others do not move, so d <= 1); what a robot that may not rearrange the
    user's shelves can do.
    """
    from tidyplan.preferences.baselines import random_container
    from tidyplan.preferences.grouping import arrange, place
    from tidyplan.preferences.ratings import pair_key, probes_from_arrangement
    from tidyplan.scenarios import load_scenario

    check_protocol(protocol)
    paper = protocol == "paper"
    scenario = scenario if scenario is not None else load_scenario("groceries", seed)
    runs = run_count(runs, protocol, PAPER_RUNS, DEFAULT_RUNS)
    if not scenario.arrangements:
        raise InputError("the shelving experiment needs participants' arrangements (--arrangements DIR)")
    containers = sorted(set(scenario.containers) | {c for a in scenario.arrangements for c in a})
    columns = {f"participant_{n + 1:02d}": probes_from_arrangement(a) for n, a in enumerate(scenario.arrangements)}
    n_objects = min(sum(len(v) for v in a.values()) for a in scenario.arrangements)
    removed = tuple(o for o in removed if o < n_objects)
    rng = np.random.default_rng(seed)
    progress = Progress("shelving", len(columns) * (1 + runs) + paper, quiet)
    d = {m: {o: [] for o in removed} for m in METHODS}
    f = {m: {o: [] for o in removed} for m in METHODS[:2]}
    above_one = {m: {o: 0 for o in removed} for m in METHODS[:2]}
    if paper:
        matrix = paper_training_matrix(scenario) if extend is None else extend(scenario.ratings)
        model, means = fit(matrix, k, reg, seed, protocol=protocol), pair_means(matrix)
        progress.step("R' and its model")
        shelves = min(MAX_SHELVES, len(containers))
    for (user, column), arrangement in zip(columns.items(), scenario.arrangements):
        if not paper:
            matrix = training_matrix(scenario.ratings, columns, user, extend)
            model = fit(matrix, k, reg, seed, protocol=protocol)
            means = pair_means(matrix)
        progress.step(f"{user}: model")
        where = {o: c for c, objs in arrangement.items() for o in objs}
        objects = sorted(where)
        for _ in range(runs):
            for o_count in removed:
                gone = [objects[i] for i in rng.choice(len(objects), size=o_count, replace=False)]
                fixed = {c: [x for x in arrangement.get(c, []) if x not in gone] for c in containers}
                probes = probes_from_arrangement({c: v for c, v in fixed.items() if v})
                hidden = [pair_key(a, b) for a in gone for b in objects if a != b]
                hidden = sorted(set(hidden))
                truth = np.array([column[q] for q in hidden])
                known, _ = model.split_known(probes)
                predictable = [q for q in hidden if model.knows(q)]
                cf = dict(zip(predictable, model.predict_new_user(known, predictable))) if known else {}
                known_base = [q for q in hidden if means.knows(q)]
                base = dict(zip(known_base, means.predict_new_user(probes, known_base))) if known_base else {}
                for name, predicted in (("CF-rand'", cf), ("Baseline-II", base)):
                    # A pair no training user rated (only with user-supplied data) counts as "apart".
                    values = np.array([predicted.get(q, 0.0) for q in hidden])
                    f[name][o_count].append(class_scores(truth, round_to_classes(values, (0.0, 1.0)),
                                                         (0.0, 1.0))["mean"]["f"])
                    lookup = dict(zip(hidden, values.tolist()))

                    def rating(a, b, _lookup=lookup):
                        key = pair_key(a, b)
                        return probes[key] if key in probes else _lookup[key]

                    if paper:
                        groups = arrange(objects, rating, shelves, seed=int(rng.integers(2**31)))
                        computed = {x: f"group_{g}" for g, members in enumerate(groups) for x in members}
                        error = min_moves(computed, where) / o_count
                        above_one[name][o_count] += error > 1
                    else:
                        error = _error(place(gone, fixed, rating), fixed, where, o_count)
                    d[name][o_count].append(error)
                random = random_container(gone, containers, seed=int(rng.integers(2**31)))
                d["Baseline-III"][o_count].append(_error(random, fixed, where, o_count))
            progress.step(f"{user}: run")
    d_mean = {m: [float(np.mean(d[m][o])) for o in removed] for m in METHODS}
    d_sd = {m: [float(np.std(d[m][o])) for o in removed] for m in METHODS}
    f_mean = {m: [float(np.mean(f[m][o])) for o in removed] for m in METHODS[:2]}
    cases = runs * len(columns)
    share_above = {m: [above_one[m][o] / max(cases, 1) for o in removed] for m in METHODS[:2]}
    if paper:
        training = "R' (survey + experts' ratings of unrated pairs)" if extend is None else "extend(survey)"
        how = f"spectral re-partition of all objects on up to {shelves} shelves"
    else:
        training = "survey + other participants' columns" + (" + extend" if extend else "")
        how = "grouping.place among the shelves as they stand"
    config = {"scenario": scenario.name, "synthetic": scenario.synthetic, "protocol": protocol, "runs": runs,
              "paper_runs": PAPER_RUNS, "seed": seed, "participants": len(columns), "O": list(removed), "K": k,
              "lambda": reg, "training": training, "arrangement": how, "engine": engine_name(protocol)}
    above = ["d>1 CF-rand'", "d>1 Baseline-II"] if paper else []
    tables = [Table(f"Shelving (--protocol {protocol}): arrangement error d (objects to move / O) vs O, synthetic, "
                    "with the paper's values",
                    ["O"] + list(METHODS) + ["F CF-rand'", "F Baseline-II"] + above
                    + ["paper d CF-rand'", "paper d Baseline-II"],
                    [[o] + [f"{d_mean[m][i]:.3f}±{d_sd[m][i]:.2f}" for m in METHODS]
                     + [f_mean[m][i] for m in METHODS[:2]]
                     + ([share_above[m][i] for m in METHODS[:2]] if paper else [])
                     + [anchors.SHELVING_D[m].get(o, "") for m in METHODS[:2]] for i, o in enumerate(removed)],
                    note=f"{runs} runs (paper: {PAPER_RUNS}) x {len(columns)} participants; ± is the standard "
                         f"deviation over them. Trained on {training}; {how}. F: mean F-score (0/1) of the "
                         "hidden pairs." + (" d>1: share of cases with d above 1." if paper else "")
                         + f" paper: {anchors.SHELVING_NOTE}.")]
    plots = [
        Plot("error", f"Shelving: error d vs removed objects O ({runs} runs x {len(columns)} participants)",
             "removed objects O", "d = objects to move / O", list(removed), d_mean,
             anchors={m: (sorted(v), [v[x] for x in sorted(v)]) for m, v in anchors.SHELVING_D.items()},
             ylim=(0, 1.02)),
        Plot("fscore", "Shelving: F-score (0/1) of hidden pair ratings", "removed objects O", "mean F-score",
             list(removed), f_mean,
             anchors={m: (sorted(v), [v[x] for x in sorted(v)]) for m, v in anchors.SHELVING_F.items()},
             ylim=(0, 1.02)),
    ]
    data = {"O": list(removed), "d_mean": d_mean, "d_sd": d_sd, "f_mean": f_mean,
            "share_d_above_1": share_above if paper else None,
            "paper": {"d": anchors.SHELVING_D, "f": anchors.SHELVING_F, "note": anchors.SHELVING_NOTE}}
    return Result("shelving", config, data, tables, plots, synthetic=scenario.synthetic)


def _error(placed: dict[str, str], fixed: dict[str, list[str]], where: dict[str, str], o_count: int) -> float:
    computed = {x: c for c, objs in fixed.items() for x in objs}
    computed.update(placed)
    return min_moves(computed, where) / o_count
