"""New objects (paper sec. IV, VI-A/B): leave-one-object-out F-score per object for each expert,
the mixture E* and the similarity-only baselines E', and the box a new object goes to."""

from __future__ import annotations

import numpy as np

from tidyplan.experiments.metrics import class_scores, round_to_classes
from tidyplan.experiments.report import Plot, Progress, Result, Table

DEFAULT_USERS = 150  # --protocol ours: users sampled per left-out object (the paper used every column)
# The paper's figures (real data), shown as anchors only.
PAPER = {
    "groceries": {"mixture_f": 0.61, "note": "paper: mean F 0.61 over objects with predictions; none for "
                                             "bread and candy; E* beats every single expert and E'"},
    "toys": {"mixture_f": 0.91, "box": 0.83, "note": "paper: mean F 0.91 and correct box 83% over 25 toys; "
                                                     "no prediction for flashlight"},
}


def _experts_for(scenario_name: str):
    from tidyplan.preferences.experts.registry import EXPERT_SETS, resolve_experts

    return resolve_experts([scenario_name if scenario_name in EXPERT_SETS else "household"])


def _classes(ratings) -> tuple[float, ...]:
    return tuple(sorted({float(v) for v in np.unique(ratings.values)}))


def _f(truth, pred, classes) -> float:
    if not len(truth):
        return float("nan")
    scores = class_scores(np.array(truth), round_to_classes(np.array(pred), classes), classes)
    return scores["mean"]["f"]


def run(scenario=None, *, runs: int | None = None, seed: int = 0, quiet: bool = False,
        experts=None, users_per_object: int | None = None, protocol: str = "paper") -> Result:
    """Each object in turn is new: its pairs are hidden from every user and predicted from the user's
    other ratings by each expert, the mixture E* and the baselines E' (similarity as the rating).
    F-score of rounded predictions over the pairs a method predicts, and its coverage. With
    participants' arrangements, each object is also taken out of each arrangement and put back by
    `place_new_objects`.

    protocol "paper": every user who rated the object is scored, and the box placement uses the
    paper's method (mixture at confidence 0.6 with WUP >= 0.4, mean rating per box, no container
    names, no pair fallback, no keep_best). protocol "ours": `users_per_object` (150) sampled users,
    scaled by `runs`, and placement with our tuned settings but no container names.
    """
    from tidyplan.preferences.experts.mixture import MixtureOfExperts
    from tidyplan.preferences.experts.placement import place_new_objects
    from tidyplan.experiments.household import PAPER_SETTINGS
    from tidyplan.experiments.protocol import check_protocol
    from tidyplan.scenarios import load_scenario

    as_paper = check_protocol(protocol) == "paper"
    scenario = scenario if scenario is not None else load_scenario("groceries", seed)
    experts = experts if experts is not None else _experts_for(scenario.name)
    names = [e.name for e in experts]
    ratings = scenario.ratings
    classes = _classes(ratings)
    if users_per_object is None and not as_paper:
        users_per_object = DEFAULT_USERS
    n_users = None if users_per_object is None else users_per_object * (runs or 1)
    rng = np.random.default_rng(seed)
    objects = ratings.objects
    methods = ["E*"] + names + [f"{n}'" for n in names]
    per_object: dict[str, dict[str, float]] = {}
    coverage: dict[str, float] = {}
    progress = Progress("new-objects", len(objects), quiet)
    columns = {u: ratings.user_ratings(u) for u in ratings.users}
    for o in objects:
        raters = [u for u, col in columns.items() if any(o in p for p in col)]
        if n_users is not None and len(raters) > n_users:
            raters = [raters[i] for i in sorted(rng.choice(len(raters), n_users, replace=False))]
        truth = {m: [] for m in methods}
        pred = {m: [] for m in methods}
        total = 0
        for u in raters:
            col = columns[u]
            hidden = {p: r for p, r in col.items() if o in p}
            known = {p: r for p, r in col.items() if o not in p}
            if not known:
                continue
            mix = MixtureOfExperts(experts).fit(known, objects)
            pairs = list(hidden)
            values = [hidden[p] for p in pairs]
            total += len(pairs)
            rows = {"E*": mix.predict(pairs)}
            P = mix.predict_experts(pairs)
            for k, n in enumerate(names):
                rows[n] = np.clip(P[k], 0, 1)
                rows[f"{n}'"] = mix.baseline(pairs, k)
            for m, vals in rows.items():
                ok = ~np.isnan(vals)
                truth[m] += [v for v, g in zip(values, ok) if g]
                pred[m] += vals[ok].tolist()
        per_object[o] = {m: _f(truth[m], pred[m], classes) for m in methods}
        coverage[o] = len(pred["E*"]) / total if total else 0.0
        progress.step(o)
    box = None
    if scenario.arrangements:
        hits, tries, skipped = 0, 0, 0
        # Container names are left out under both protocols: the boxes are named box_1..box_6.
        placement = dict(PAPER_SETTINGS) if as_paper else dict(temperature=1.0, receptacle_weight=0.0,
                                                             pair_fallback=False)
        for arr in scenario.arrangements:
            for c, objs in arr.items():
                for o in objs:
                    rest = {k: [x for x in v if x != o] for k, v in arr.items()}
                    placed = place_new_objects(rest, [o], experts, **placement)
                    tries += 1
                    skipped += placed.assignment[o] is None
                    hits += placed.assignment[o] == c
        box = {"correct": hits / tries if tries else float("nan"), "tries": tries, "unplaced": skipped}
    with_pred = [o for o in objects if not np.isnan(per_object[o]["E*"])]
    mean = {m: float(np.nanmean([per_object[o][m] for o in with_pred])) if with_pred else float("nan")
            for m in methods}
    paper = PAPER.get(scenario.name, {})
    tables = [Table(
        f"{scenario.name} (--protocol {protocol}): F-score of ratings for an object nobody rated "
        "(leave-one-object-out, synthetic)",
        ["object", "E* coverage"] + methods,
        [[o, coverage[o]] + [per_object[o][m] for m in methods] for o in objects]
        + [["mean (objects with E*)", float(np.mean([coverage[o] for o in objects]))] + [mean[m] for m in methods]],
        note=f"{len(with_pred)}/{len(objects)} objects got E* predictions; experts: {', '.join(names)}; "
             f"{'every' if n_users is None else f'up to {n_users}'} rater(s) per object, {len(ratings.users)} "
             f"user columns. " + paper.get("note", ""))]
    if box is not None:
        tables.append(Table(f"{scenario.name}: a participant's object taken out and placed back by the experts",
                            ["placements", "correct container", "unplaced", "paper"],
                            [[box["tries"], box["correct"], box["unplaced"], paper.get("box", "")]]))
    short = {m: m.replace("toy-blocks-", "") for m in methods}
    paper_row = [paper.get("mixture_f", float("nan")) if m == "E*" else float("nan") for m in methods]
    plots = [Plot("fscore", f"{scenario.name}: F-score for objects nobody rated (mean over objects)", "method",
                  "mean F-score", [short[m] for m in methods], {"ours": [mean[m] for m in methods]},
                  anchors={"E*": (list(methods), paper_row)} if paper else {}, kind="bar", ylim=(0, 1.02))]
    config = {"scenario": scenario.name, "synthetic": scenario.synthetic, "protocol": protocol, "seed": seed,
              "experts": names, "users_per_object": n_users or "all", "user_columns": len(ratings.users),
              # WUP here is depth(LCA) / (0.5 (depth(a) + depth(b))) with depths in edges, root 0
              # (hierarchy.py), which the 0.4 floor and the 0.6 confidence cut-off are compared with.
              "confidence_threshold": 0.6, "min_similarity": 0.4,
              "placement": placement if box is not None else None}
    data = {"per_object": per_object, "coverage": coverage, "mean": mean, "box": box, "paper": paper}
    return Result(f"new-objects-{scenario.name}", config, data, tables, plots, synthetic=scenario.synthetic)

