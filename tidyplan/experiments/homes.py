"""Placement measured on homes of your own (`tidyplan evaluate homes --homes PATH`)."""

from __future__ import annotations

import numpy as np

from tidyplan.experiments.housekeep import (ABDO, MODEL_ALONE, NO_MODEL, OURS, RAW_COSINE, calibration,
                                            expected_calibration_error, home_accuracy, homes_at_least, keeping,
                                            methods, random_accuracy, score)
from tidyplan.experiments.report import PAPER_RUN_HERE, Plot, Progress, Result, Table

# Confidence thresholds of the `--min-confidence` table: what a user keeps and how often it is right.
THRESHOLDS = (0.0, 0.2, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9)
# Homes drawn one bar each in the per-home plot; more would not be readable (the table has them all).
MAX_BARS = 30
# The references beside ours in the table of what placements stand on, and their column names there.
SHORT = {"most-filled container": "most-filled", ABDO + ", all experts": "Abdo et al.",
         RAW_COSINE: "paper's equation, raw cosine"}


def run(scenario=None, *, runs: int | None = None, seed: int = 0, quiet: bool = False, protocol: str = "paper",
        homes=None, experts=("household",), model=None) -> Result:
    """Accuracy per method on the homes at `homes` (`tidyplan.scenarios.homes.read_homes`): the rows of
    `housekeep.methods` (ours; ours without the crowd model and the crowd alone; the paper's mixture;
    each expert alone, learned and with the paper's equation, the embedding's also on its raw cosine;
    our earlier tuned mixture; the most-filled container) and a random container; per home; the
    learned confidence's calibration and what each `--min-confidence` keeps; ours and the references
    (SHORT) on kinds of placement (`breakdown`, `by_kind` in the JSON: only the kinds some placement
    falls in); every placement of ours (in the JSON). `experts` are names or sets as `tidyplan place
    --experts` takes them. `model` (a `tidyplan fit` file, optional) is the collaborative model `tidyplan
    place --model` would hear: ours, the paper's method and our earlier mixture hear it where it knows
    the pairs (`housekeep.methods`). `scenario`, `runs`, `seed` and `protocol` are not used (every
    method is deterministic). Raises InputError when `homes` is None or unreadable, `experts` names no
    usable expert, or `model` is no readable model file."""
    from tidyplan.errors import InputError
    from tidyplan.preferences.experts.registry import resolve_voters
    from tidyplan.scenarios.homes import read_homes

    if homes is None:
        raise InputError("evaluate homes needs --homes PATH (a homes YAML file or a directory of them)")
    cases = read_homes(homes)
    found, voters = resolve_voters(list(experts), named=f"--experts {','.join(experts)!r}")
    named = {e.name: e for e in found}  # one expert a name (resolve_experts)
    fitted = None
    if model is not None:
        from tidyplan.preferences import PreferenceModel

        fitted = PreferenceModel.load(model)
    table = methods(named, voters=voters, model=fitted)
    if not named:  # container voters alone: only the learned method hears them
        table = {k: v for k, v in table.items() if k in (OURS, NO_MODEL, MODEL_ALONE, "most-filled container")}
    # the references' answers are kept for the breakdown, which scores them again on kinds of placement
    references = {k: keeping(table[k]) for k in SHORT if k in table}
    table.update(references)
    progress = Progress("homes", len(table), quiet)
    table[OURS](cases[0])  # once before timing: the first call loads WordNet's and the embedding's caches
    results = {}
    for name, method in table.items():
        results[name] = score(cases, method)
        progress.step(name)
    results["uniform random container (expected)"] = random_accuracy(cases)
    placed = [table[OURS].kept[c.name] for c in cases]  # as scored
    ours, mf, rnd = (results[k] for k in (OURS, "most-filled container", "uniform random container (expected)"))
    paper = results.get(ABDO + ", all experts")
    per_home = [[c.name, len(c.arrangement), sum(map(len, c.arrangement.values())), len(c.truth),
                 home_accuracy(ours, c.name)] + ([home_accuracy(paper, c.name)] if paper else [])
                + [home_accuracy(mf, c.name), home_accuracy(rnd, c.name)] for c in cases]
    at_least = homes_at_least(cases, ours, mf)
    rows = [{"home": c.name, "object": o, "container": p.assignment[o], "confidence": p.confidence[o],
             "source": p.source.get(o, ""), "right": p.assignment[o] in rs, "right containers": sorted(rs)}
            for c, p in zip(cases, placed) for o, rs in c.truth.items()]
    bins = calibration(cases, placed)
    kinds = breakdown(cases, placed, {k: ref.kept for k, ref in references.items()}, voters)
    kind_columns = ["homes", "placements", "learned", *references, "mean confidence"]
    kept = []
    for x in THRESHOLDS:
        keep = [r for r in rows if r["confidence"] >= x]
        kept.append([x, len(keep) / len(rows), float(np.mean([r["right"] for r in keep])) if keep else None])
    note = (f"your homes ({homes}): measured on the data given. Ours is the learned method (the default of "
            f"`tidyplan place`), every placement of it in the JSON"
            + (f"; with the collaborative model {model} where it knows the pairs (`place --model`)"
               if model is not None else ""))
    paper_col = ["Abdo et al."] if paper else []
    tables = [
        Table(f"New objects put where the person put them ({len(cases)} homes)", ["method", "accuracy", "placements"],
              [[k, v["accuracy"], v["n"]] for k, v in results.items()], note=note),
        Table(f"Per home (learned >= most-filled in {at_least} of {len(cases)} homes)",
              ["home", "containers", "placed objects", "new objects", "learned", *paper_col, "most-filled", "random"],
              per_home + [["all homes", "", "", ours["n"], ours["accuracy"]] + ([paper["accuracy"]] if paper else [])
                          + [mf["accuracy"], rnd["accuracy"]]]),
        Table("By what a placement stands on", ["placements of"] + [SHORT.get(k, k) for k in kind_columns],
              kinds, note="a home of few leave-one-out examples (a container of one object gives none) takes "
                          "the learned method's starts in equal shares; an empty container is judged by its name; "
                          "the crowd speaks in homes whose containers all bear names of one of its rooms"),
        Table("Calibration of the learned method's confidence", ["confidence", "placements", "mean confidence",
                                                                  "accuracy"], bins,
              note=f"ECE (5 bins) {expected_calibration_error(bins):.3f}"),
        Table("What `tidyplan place --min-confidence X` keeps", ["X", "placed (fraction)", "accuracy of those placed"],
              kept, note="the others are left unplaced (null, exit 4)"),
        Table("Time to place one home's new objects (learned, in process, after start-up)",
              ["homes", "median ms", "max ms"],
              [[len(cases), 1000 * float(np.median(ours["seconds"])), 1000 * float(np.max(ours["seconds"]))]]),
    ]
    plots = [Plot("confidence", "Placements kept by --min-confidence", "minimum confidence", "fraction",
                  [r[0] for r in kept], {"placed": [r[1] for r in kept],
                                         "right, of those placed": [r[2] for r in kept]},
                  ylim=(0, 1.02))]
    if len(cases) <= MAX_BARS:
        series = {"learned": [r[4] for r in per_home]}
        if paper:
            series["Abdo et al. (run here)"] = [r[5] for r in per_home]
        series["most-filled"] = [r[-2] for r in per_home]
        plots.append(Plot("per_home", "Accuracy per home", "home", "accuracy", [c.name for c in cases], series,
                          kind="bar", ylim=(0, 1.02)))
    config = {"homes": str(homes), "homes count": len(cases), "placements": ours["n"], "experts": list(named),
              "container voters": [v.name for v in voters], **({"model": str(model)} if model is not None else {})}
    data = {k: {kk: vv for kk, vv in v.items() if kk != "seconds"} for k, v in results.items()}
    data["homes_at_least_most_filled"] = at_least
    data["by_kind"] = {r[0]: dict(zip(kind_columns, r[1:])) for r in kinds}
    data["ece"] = expected_calibration_error(bins)
    data["placements"] = rows
    return Result("homes", config, data, tables, plots, synthetic=False, paper_rows=PAPER_RUN_HERE)


def breakdown(cases, placed, references, voters=()) -> list[list]:
    """Rows [kind, homes, placements, learned, *references, mean confidence] of the learned method's
    placements (`placed`: a Placement a case), split by what they stand on: homes of fewer than
    choice.MIN_SHARE_EXAMPLES leave-one-out examples or more; new objects right only in containers the
    arrangement leaves empty, or not; placements one of the container `voters` (the crowd) speaks in or
    not.
    `references` {name: {case name: {object: container}}}, their answers, are scored on the same placements.
    Kinds no placement falls in are left out."""
    from tidyplan.preferences.experts.choice import MIN_SHARE_EXAMPLES

    few, more = (f"homes of fewer than {MIN_SHARE_EXAMPLES} leave-one-out examples",
                 f"homes of {MIN_SHARE_EXAMPLES} or more")
    empty, held = ("new objects right only in empty containers",
                   "new objects right in a container that holds objects")
    heard, unheard = "placements a container voter (the crowd) speaks in", "placements no container voter speaks in"
    kinds: dict[str, list] = {k: [] for k in (few, more, empty, held, heard, unheard)}
    names = [v.name for v in voters]
    for case, p in zip(cases, placed):
        for o, rs in case.truth.items():
            row = (case.name, p.assignment[o] in rs, [references[n][case.name].get(o) in rs for n in references],
                   p.confidence[o])
            kinds[few if p.examples < MIN_SHARE_EXAMPLES else more].append(row)
            kinds[empty if all(not case.arrangement[r] for r in rs) else held].append(row)
            kinds[heard if any(p.votes.get(o, {}).get(n, {}).get("knows") for n in names) else unheard].append(row)
    return [[kind, len({r[0] for r in rows}), len(rows), float(np.mean([r[1] for r in rows]))]
            + [float(np.mean([r[2][k] for r in rows])) for k in range(len(references))]
            + [float(np.mean([r[3] for r in rows]))] for kind, rows in kinds.items() if rows]
