"""Placing new objects in real people's rooms: Housekeep's crowd annotations (train placed, val new)."""

from __future__ import annotations

import time

import numpy as np

from tidyplan.experiments.report import PAPER_RUN_HERE, Plot, Progress, Result, Table
from tidyplan.scenarios.homes import Case

NOTE = ("REAL data: Housekeep crowd annotations (Kant et al., ECCV 2022, MIT licence), train objects placed, "
        "val objects new; right = a receptacle >= 6 of 10 annotators call tidy. Issue 10's goal: >= 0.80 and "
        ">= the most-filled container in >= 3/4 of the rooms")


# The paper's mixture of experts run here on these data (not a figure the paper reports).
ABDO = "Abdo et al.'s mixture (run here)"
# An ablation: our own household tree out, the prior refitted without it (it knows most objects here by
# name, which a stranger's new objects are not)
NO_TREE = "learned, without our household tree (prior refitted)"
OURS = "tidyplan place (learned, all experts)"
NO_CROWD = "learned, without the crowd model"
NO_MODEL = "learned, without the collaborative model"
MODEL_ALONE = "learned, collaborative model alone (and container sizes)"
RAW_COSINE = ABDO + ", embedding alone, raw cosine"


def housekeep_cases(path=None) -> list[Case]:
    """One case per Housekeep room (see tidyplan.scenarios.housekeep.load_rooms)."""
    from tidyplan.scenarios.housekeep import load_rooms

    return [Case(sc.room, sc.arrangement(), {o: set(rs) for o, rs in sc.new.items()})
            for sc in load_rooms(path) if sc.new]


def household_cases(split: str) -> list[Case]:
    """Our SYNTHETIC household scenarios (dev: tuned on; test: held out) as cases."""
    from tidyplan.preferences.experts.household import load_household

    return [Case(sc.name, sc.arrangement(), {o: {r} for o, r in sc.new.items()}) for sc in load_household(split)]


# Cross-validation over Housekeep's train objects: the development signal the prior's settings were
# chosen on (val stays the figure reported). Small homes: a few containers with a few objects each,
# sampled from a room, the regime of a person's own shelves.
FOLDS = 5
SMALL_PER_ROOM = 3


def fold_cases(path=None, folds: int = FOLDS, seed: int = 0, by: str = "objects"):
    """[(rooms of the other folds' objects (RoomScenarios), {"rooms": [Case], "small homes": [Case]})]
    per fold of Housekeep's train objects; a fold's objects are the new ones. `by` "objects": a seeded
    shuffle; "kinds": k-means clusters of the names' embeddings, so that a fold's objects are of kinds
    the placed ones lack (as Housekeep's val objects are)."""
    import random

    from tidyplan.scenarios.housekeep import default_path, load_rooms, read_votes

    path = path or default_path()
    if path is None:
        return []
    _, splits = read_votes(path)
    train = sorted(o for o, s in splits.items() if s == "train")
    if by == "kinds":
        from sklearn.cluster import KMeans

        from tidyplan.preferences.experts.embedding import NameEmbeddings, embedding_text

        labels = KMeans(folds, n_init=10, random_state=seed).fit_predict(
            NameEmbeddings().vectors([embedding_text(o) for o in train]))
        fold_of = [[o for o, g in zip(train, labels) if g == k] for k in range(folds)]
    elif by == "objects":
        random.Random(seed).shuffle(train)
        fold_of = [train[k::folds] for k in range(folds)]
    else:
        raise ValueError(f"unknown fold grouping {by!r}")
    out = []
    for k in range(folds):
        fold = fold_of[k]
        seen = load_rooms(path, new="none", splits={o: "held out" for o in fold})
        rooms = [sc for sc in load_rooms(path, new="fold", splits={o: "fold" for o in fold}) if sc.new]
        cases = [Case(sc.room, sc.arrangement(), {o: set(rs) for o, rs in sc.new.items()}) for sc in rooms]
        out.append((seen, {"rooms": cases, "small homes": small_homes(cases, seed * 1000 + k)}))
    return out


def small_homes(cases: list[Case], seed: int, per_case: int = SMALL_PER_ROOM) -> list[Case]:
    """Per case, `per_case` sampled homes of 2-5 of its containers holding >= 2 objects, 2-5 objects
    each; the new objects are the case's that one of those containers is right for."""
    import random

    rng, out = random.Random(seed), []
    for case in cases:
        full = [c for c, objs in case.arrangement.items() if len(objs) >= 2]
        if len(full) < 2:
            continue
        for rep in range(per_case):
            chosen = rng.sample(full, min(len(full), rng.randint(2, 5)))
            arrangement = {c: rng.sample(case.arrangement[c], min(len(case.arrangement[c]), rng.randint(2, 5)))
                           for c in chosen}
            truth = {o: rs & set(chosen) for o, rs in case.truth.items() if rs & set(chosen)}
            if truth:
                out.append(Case(f"{case.name}#{rep}", arrangement, truth))
    return out


def cross_validation(experts: dict, path=None, progress=None, by: str = "objects") -> dict:
    """{regime: {method: score}} over the folds of `fold_cases(by=by)`: the learned method with the prior
    and the crowd model refitted without the fold's objects (tidyplan.experiments.choice_prior,
    crowd_model), without the crowd model, and without our household tree; the paper's method with
    all experts and with the embedding alone, the most-filled and a random container."""
    from tidyplan.experiments import choice_prior, crowd_model
    from tidyplan.preferences.experts.placement import place_objects
    from tidyplan.scenarios.housekeep import room_receptacles

    everyone = list(experts.values())
    no_tree = [e for name, e in experts.items() if name != "household"]
    totals: dict[str, dict[str, list]] = {}
    folds = fold_cases(path, by=by)
    receptacles = room_receptacles(path) if folds else {}  # read once, not per fold
    for seen, regimes in folds:
        prior = choice_prior.fit(rooms=seen)
        prior_no_tree = choice_prior.fit(rooms=seen, without=("household",))
        crowd = [crowd_model.fit(path, rooms=seen, receptacles=receptacles)]
        table = {"tidyplan place (learned; prior and crowd model without the fold)":
                 lambda c: place_objects(c.arrangement, list(c.truth), everyone, prior=prior,
                                         container_voters=crowd).assignment,
                 NO_CROWD: lambda c: place_objects(c.arrangement, list(c.truth), everyone, prior=prior).assignment,
                 NO_TREE: lambda c: place_objects(c.arrangement, list(c.truth), no_tree, prior=prior_no_tree,
                                                  container_voters=crowd).assignment,
                 "learned, crowd model alone (and container sizes)":
                 lambda c: place_objects(c.arrangement, list(c.truth), [], prior=prior,
                                         container_voters=crowd).assignment,
                 ABDO + ", all experts": lambda c: place_objects(c.arrangement, list(c.truth), everyone,
                                                                method="paper").assignment}
        if "embedding" in experts:
            table[ABDO + ", embedding alone"] = lambda c: place_objects(
                c.arrangement, list(c.truth), [experts["embedding"]], method="paper").assignment
        table["most-filled container"] = most_filled
        for regime, cases in regimes.items():
            per = totals.setdefault(regime, {})
            for name, method in table.items():
                r = score(cases, method)
                per.setdefault(name, []).append((r["accuracy"] * r["n"], r["n"]))
            r = random_accuracy(cases)
            per.setdefault("uniform random container (expected)", []).append((r["accuracy"] * r["n"], r["n"]))
        if progress:
            progress.step("cross-validation fold")
    return {regime: {m: sum(a for a, _ in v) / max(sum(n for _, n in v), 1) for m, v in per.items()}
            | {"placements": sum(n for _, n in next(iter(per.values())))} for regime, per in totals.items()}


def most_filled(case: Case) -> dict:
    c = max(case.arrangement, key=lambda k: (len(case.arrangement[k]), k))
    return {o: c for o in case.truth}


def methods(experts: dict, prior_no_tree=None, voters=(), model=None) -> dict:
    """name -> callable(case) -> {object: container}: ours (`keeping` its Placements), the paper's
    method, each expert alone (learned, and with the paper's equation), and the most-filled
    container. `experts` {name: expert}, `voters` the container voters ours hears (the crowd model),
    also alone and left out; with `prior_no_tree` (a Prior fitted without our household tree), also
    ours without that tree; with the embedding, also the paper's equation on its raw cosine
    (`RAW_COSINE`). With a collaborative `model` (a PreferenceModel), ours, the paper's method with
    all experts and our earlier mixture hear it where it knows the pairs, and rows of ours without it
    and of it alone (with the container sizes) are added; the rows of one expert alone do not hear it."""
    from tidyplan.preferences.experts.placement import place_objects

    everyone = list(experts.values())

    def placer(exps, method, prior=None, voters=(), model=None):
        return lambda case: place_objects(case.arrangement, list(case.truth), exps, model, method=method,
                                          prior=prior, container_voters=voters).assignment

    out = {OURS: keeping(lambda case: place_objects(case.arrangement, list(case.truth), everyone, model,
                                                  container_voters=voters))}
    if model is not None:
        out[NO_MODEL] = placer(everyone, "learned", voters=voters)
        out[MODEL_ALONE] = placer([], "learned", model=model)
    if voters:
        out[NO_CROWD] = placer(everyone, "learned", model=model)
    if prior_no_tree is not None:
        out[NO_TREE] = placer([e for n, e in experts.items() if n != "household"], "learned", prior_no_tree,
                              voters, model)
    for v in voters:
        out[f"learned, {v.name} model alone (and container sizes)"] = placer([], "learned", voters=[v])
    out[ABDO + ", all experts"] = placer(everyone, "paper", model=model)
    for name, e in experts.items():
        out[f"learned, {name} alone"] = placer([e], "learned")
        out[f"{ABDO}, {name} alone"] = placer([e], "paper")
    raw = raw_cosine(experts.get("embedding"))
    if raw is not None:
        out[RAW_COSINE] = placer([raw], "paper")
    out["earlier default (tuned mixture)"] = placer(everyone, "mixture", model=model)
    out["most-filled container"] = most_filled
    return out


def keeping(method):
    """`method` (case -> a Placement or {object: container}) as a method case -> {object: container}
    whose `kept` {case name: what `method` gave it} keeps its answers, for what is read after scoring
    (the confidences, the answers split by kind) without placing again."""
    from tidyplan.preferences.experts.placement import Placement

    def kept_method(case):
        kept_method.kept[case.name] = answer = method(case)
        return answer.assignment if isinstance(answer, Placement) else answer

    kept_method.kept = {}
    return kept_method


def raw_cosine(embedding):
    """The embedding expert on the raw cosine (max(cos, 0)) instead of (1 + cos) / 2, or None when
    `embedding` is no such expert. Under the paper's equation its 0.4 similarity floor then bites: the
    stronger reference in a person's few containers, the weaker in Housekeep's rooms (README)."""
    from tidyplan.preferences.experts.embedding import EmbeddingExpert

    if not isinstance(embedding, EmbeddingExpert):
        return None
    return EmbeddingExpert(embedding.name, embedding.embeddings, mapping="clipped")


def score(cases: list[Case], method) -> dict:
    """{"accuracy", "n", "per_case": {name: (right, n)}, "seconds": per case} of one method."""
    per, secs = {}, []
    for case in cases:
        t = time.perf_counter()
        placed = method(case)
        secs.append(time.perf_counter() - t)
        per[case.name] = (sum(placed.get(o) in rs for o, rs in case.truth.items()), len(case.truth))
    n = sum(v[1] for v in per.values())
    return {"accuracy": sum(v[0] for v in per.values()) / n if n else float("nan"), "n": n, "per_case": per,
            "seconds": secs}


def home_accuracy(result: dict, home: str) -> float:
    """One home's accuracy in a `score` (or `random_accuracy`) result; KeyError for a home it did not score."""
    right, n = result["per_case"][home]
    return right / n


def homes_at_least(cases: list[Case], result: dict, reference: dict) -> int:
    """How many of `cases` the method of `result` places at least as well as that of `reference` (two
    `score` results over those cases)."""
    return sum(home_accuracy(result, c.name) >= home_accuracy(reference, c.name) - 1e-12 for c in cases)


def random_accuracy(cases: list[Case]) -> dict:
    """The expected score of a uniformly random container (exact, no sampling)."""
    per = {c.name: (sum(len(rs & set(c.arrangement)) / len(c.arrangement) for rs in c.truth.values()), len(c.truth))
           for c in cases}
    n = sum(v[1] for v in per.values())
    return {"accuracy": sum(v[0] for v in per.values()) / n if n else float("nan"), "n": n, "per_case": per}


def learned_placements(cases: list[Case], experts, voters=()) -> list:
    """The learned method's Placement of each case's new objects, in the cases' order."""
    from tidyplan.preferences.experts.placement import place_objects

    return [place_objects(case.arrangement, list(case.truth), experts, container_voters=voters) for case in cases]


def calibration(cases: list[Case], placements, bins: int = 5) -> list[list]:
    """Rows [confidence bin, placements, mean confidence, accuracy] of the learned method's
    `placements` (`learned_placements` of the cases)."""
    conf, right = [], []
    for case, p in zip(cases, placements):
        for o, rs in case.truth.items():
            conf.append(p.confidence[o])
            right.append(p.assignment[o] in rs)
    conf, right = np.array(conf), np.array(right, dtype=float)
    edges = np.linspace(0, 1, bins + 1)
    rows = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        m = (conf >= lo) & ((conf < hi) | (hi == 1.0))
        if m.any():
            rows.append([f"{lo:.1f}-{hi:.1f}", int(m.sum()), float(conf[m].mean()), float(right[m].mean())])
    return rows


def expected_calibration_error(rows) -> float:
    """The placement-weighted mean |mean confidence - accuracy| over `calibration` rows; NaN with no rows."""
    n = sum(r[1] for r in rows)
    return float(sum(r[1] * abs(r[2] - r[3]) for r in rows) / n) if n else float("nan")


# Weights of the new objects' own labels elsewhere in `headroom` (a curve, so that no weight is chosen).
HEADROOM_WEIGHTS = (0.0, 0.5, 1.0, 2.0, 4.0, 8.0)


def headroom(cases: list[Case], placements, path=None, weights=HEADROOM_WEIGHTS) -> list[list]:
    """Rows [weight a, accuracy]: the learned method's log-probabilities (its `placements`,
    `learned_placements` of the cases) plus a x the fraction of the *other* rooms where annotators
    call a receptacle of that name right for the new object. It reads the labels of the very objects
    it places (elsewhere, never in the room scored), so it is a bound on what better knowledge of the
    objects could give, not a method."""
    from tidyplan.preferences.experts.crowd import receptacle_key
    from tidyplan.scenarios.housekeep import MIN_VOTES, annotations_path, read_votes

    votes, _ = read_votes(annotations_path(path))
    elsewhere: dict[tuple[str, str], list[tuple[str, bool]]] = {}
    for (room, obj), recs in votes.items():
        for r, (tidy, _) in recs.items():
            elsewhere.setdefault((obj, receptacle_key(r)), []).append((room, tidy >= MIN_VOTES))
    groups = []
    for case, p in zip(cases, placements):
        for o, rs in case.truth.items():
            rows = []
            for c in case.arrangement:
                seen = [ok for room, ok in elsewhere.get((o, receptacle_key(c)), []) if room != case.name]
                rows.append((np.log(max(p.scores[o][c], 1e-12)), float(np.mean(seen)) if seen else 0.0, c in rs))
            groups.append(np.array(rows, dtype=float))
    return [[a, float(np.mean([g[np.argmax(g[:, 0] + a * g[:, 1]), 2] for g in groups]))] for a in weights]


def default_experts() -> dict:
    from tidyplan.preferences.experts.registry import resolve_experts

    return {e.name: e for e in resolve_experts(["household"])}


def default_voters() -> list:
    """The container voters of the household set (the shipped crowd model, fitted on train objects)."""
    from tidyplan.preferences.experts.registry import resolve_container_voters

    return resolve_container_voters(["household"])


def run(scenario=None, *, runs: int | None = None, seed: int = 0, quiet: bool = False, path=None,
        protocol: str = "paper") -> Result:
    """Accuracy per method on Housekeep's rooms (train objects placed, val objects new), per room
    beside the two baselines, and the learned method's calibration (the paper's method is one row under
    either `protocol`). `scenario`, `runs` and `seed` are not used: the data are fixed and every
    method is deterministic. `path` (or $TIDYPLAN_HOUSEKEEP) names the annotations CSV. Raises
    InputError when the file is not found."""
    from tidyplan.experiments import choice_prior, crowd_model

    cases = housekeep_cases(path)
    experts = default_experts()
    # annotations other than the shipped model's: the crowd model is fitted on their train objects
    voters = default_voters() if path is None else [crowd_model.fit(path)]
    table = methods(experts, choice_prior.fit(path, without=("household",)), voters)
    progress = Progress("housekeep-dev", len(table) + 1 + 2 * FOLDS, quiet)
    if cases:  # once before timing: the first call loads WordNet's and the embedding's caches
        table[OURS](cases[0])
    results = {}
    for name, method in table.items():
        results[name] = score(cases, method)
        progress.step(name)
    results["uniform random container (expected)"] = random_accuracy(cases)
    ours, mf, rnd = (results[k] for k in (OURS, "most-filled container",
                                          "uniform random container (expected)"))
    paper = results[ABDO + ", all experts"]
    rows = [[c.name, len(c.arrangement), sum(map(len, c.arrangement.values())), ours["per_case"][c.name][1]]
            + [home_accuracy(r, c.name) for r in (ours, paper, mf, rnd)] for c in cases]
    at_least = homes_at_least(cases, ours, mf)
    rows.append(["all rooms", "", "", ours["n"], ours["accuracy"], paper["accuracy"], mf["accuracy"], rnd["accuracy"]])
    placed = [table[OURS].kept[c.name] for c in cases]  # as scored: for calibration and headroom
    bound = headroom(cases, placed, path)
    bins = calibration(cases, placed)
    progress.step("headroom")
    cv = {f"{regime}, {label}": v for by, label in (("objects", "random folds"), ("kinds", "folds of new kinds"))
          for regime, v in cross_validation(experts, path, progress, by).items()}
    cv_methods = list(next(iter(cv.values()))) if cv else []
    tables = [
        Table("Housekeep val: new objects in a receptacle most annotators call right (REAL data)",
              ["method", "accuracy", "placements"],
              [[k, v["accuracy"], v["n"]] for k, v in results.items()], note=NOTE),
        Table(f"Per room (learned >= most-filled in {at_least} of {len(cases)} rooms)",
              ["room", "containers", "placed objects", "new objects", "learned", "Abdo et al.", "most-filled", "random"],
              rows),
        Table(f"Housekeep train objects, {FOLDS}-fold cross-validation by object (REAL data; the development "
              "signal the prior's settings were chosen on)",
              ["method"] + [f"{r} ({cv[r]['placements']} placements)" for r in cv],
              [[m] + [cv[r][m] for r in cv] for m in cv_methods if m != "placements"],
              note=f"each fold's train objects are new, the other folds' placed; random folds: a seeded shuffle; "
                   "folds of new kinds: k-means clusters of the names' embeddings; small homes: "
                   f"{SMALL_PER_ROOM} per room, 2-5 of its containers with 2-5 objects each (seeded)"),
        Table("Calibration of the learned method's confidence (Housekeep val)",
              ["confidence", "placements", "mean confidence", "accuracy"], bins,
              note=f"ECE (5 bins) {expected_calibration_error(bins):.3f}"),
        Table("Headroom: the learned method plus each new object's own labels from the other rooms (Housekeep val)",
              ["weight of the labels", "accuracy"], bound,
              note="reads the labels of the objects it places (in the other rooms, never the one scored): a bound "
                   "on what knowing the new objects better could give, not a method. What it cannot reach is "
                   "how this room's own annotators differ"),
        Table("Time to place one room's new objects (learned, in process, after start-up)",
              ["rooms", "median ms", "max ms"],
              [[len(cases), 1000 * float(np.median(ours["seconds"])), 1000 * float(np.max(ours["seconds"]))]]),
    ]
    plots = [Plot("rooms", "Housekeep val: accuracy per room", "room", "accuracy", [r[0] for r in rows[:-1]],
                  {"learned": [r[4] for r in rows[:-1]], "most-filled": [r[6] for r in rows[:-1]],
                   "Abdo et al. (run here)": [r[5] for r in rows[:-1]]}, kind="bar", ylim=(0, 1.02))]
    config = {"data": "Housekeep crowd annotations, train -> val", "rooms": len(cases),
              "placements": ours["n"], "experts": list(experts), "container voters": [v.name for v in voters]}
    data = {k: {kk: vv for kk, vv in v.items() if kk != "seconds"} for k, v in results.items()}
    data["rooms_at_least_most_filled"] = at_least
    data["cross_validation"] = cv
    data["headroom"] = {str(a): acc for a, acc in bound}
    data["ece"] = expected_calibration_error(bins)
    return Result("housekeep-dev", config, data, tables, plots, synthetic=False, paper_rows=PAPER_RUN_HERE)
