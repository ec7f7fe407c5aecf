"""Placement in homes written independently of our trees (SYNTHETIC): a dev half and a held-out test half."""

from __future__ import annotations

from pathlib import Path

from tidyplan.experiments.report import PAPER_RUN_HERE, Plot, Progress, Result, Table

DATA = Path(__file__).resolve().parents[1] / "scenarios" / "data" / "written_homes"
SPLITS = ("dev", "test")
# How they came to be, said wherever their figures are.
ORIGIN = ("SYNTHETIC: 160 homes written on 22 Dec 2026 by four helper sessions (LLMs, 40 homes each; two writers a "
          "half) asked for realistic homes of many organising systems (category, activity, material, colour, "
          "frequency of use, whose it is, ...), 1-3 placed objects a container; none saw our trees, code or data. "
          "Not real people's homes")


def written_cases(split: str):
    """The written homes of `split` ("dev": tuned on; "test": held out), as `tidyplan.scenarios.homes.Case`s
    in file order. ValueError for another split."""
    from tidyplan.scenarios.homes import read_homes

    if split not in SPLITS:
        raise ValueError(f"unknown split {split!r}; known: {', '.join(SPLITS)}")
    return read_homes(DATA / f"{split}.yaml")


def run(scenario=None, *, runs: int | None = None, seed: int = 0, quiet: bool = False,
        protocol: str = "paper") -> Result:
    """Accuracy of every row of `housekeep.methods` (ours, the paper's mixture run here, each expert
    alone, the most-filled container) and of a random container, on each half; ours and three
    references per writer; ours, the paper's
    equation on the raw cosine and the most-filled container per home; the calibration of ours'
    confidence per half, with its ECE. Every method is deterministic: `scenario`, `runs`, `seed` and
    `protocol` are not used."""
    from tidyplan.experiments.housekeep import (ABDO, OURS, RAW_COSINE, calibration, default_experts, default_voters,
                                                expected_calibration_error, home_accuracy, homes_at_least, methods,
                                                random_accuracy, score)

    experts, voters = default_experts(), default_voters()
    table = methods(experts, voters=voters)
    splits = {s: written_cases(s) for s in SPLITS}
    progress = Progress("written-homes", len(table) * len(splits), quiet)
    results: dict[str, dict[str, dict]] = {}
    placed = {}
    for name, method in table.items():
        results[name] = {}
        for split, cases in splits.items():
            results[name][split] = score(cases, method)
            if name == OURS:
                placed[split] = [method.kept[c.name] for c in cases]  # as scored
            progress.step(f"{name} {split}")
    results["uniform random container (expected)"] = {s: random_accuracy(cases) for s, cases in splits.items()}
    n = {s: results[OURS][s]["n"] for s in SPLITS}
    main = Table("Written homes (SYNTHETIC, independent of our trees): new objects put where the home's writer put them",
                 ["method", f"dev ({len(splits['dev'])} homes, {n['dev']} objects, tuned on)",
                  f"test ({len(splits['test'])} homes, {n['test']} objects, held out)"],
                 [[k, v["dev"]["accuracy"], v["test"]["accuracy"]] for k, v in results.items()], note=ORIGIN)

    columns = {k: v for k, v in ((OURS, "learned"), (RAW_COSINE, "paper's equation, raw cosine"),
                                 ("most-filled container", "most-filled")) if k in results}
    per_home = [[split, c.name, len(c.arrangement), sum(map(len, c.arrangement.values())), len(c.truth)]
                + [home_accuracy(results[k][split], c.name) for k in columns]
                for split, cases in splits.items() for c in cases]
    at_least = {s: homes_at_least(cases, results[OURS][s], results["most-filled container"][s])
                for s, cases in splits.items()}
    homes = Table(f"Per home (ours >= most-filled in {at_least['dev']} of {len(splits['dev'])} dev homes, "
                  f"{at_least['test']} of {len(splits['test'])} test homes)",
                  ["half", "home", "containers", "placed objects", "new objects", *columns.values()], per_home)
    # a home's name starts with its writer's letter (a-d): each half is two writers' homes
    writer_columns = {k: v for k, v in ((OURS, "learned"), ("learned, embedding alone", "embedding alone (learned)"),
                                        (RAW_COSINE, "paper's equation, raw cosine"),
                                        ("most-filled container", "most-filled")) if k in results}
    writers = []
    for split, cases in splits.items():
        for w in sorted({c.name[0] for c in cases}):
            mine = [c.name for c in cases if c.name[0] == w]
            totals = {k: [sum(results[k][split]["per_case"][h][i] for h in mine) for i in (0, 1)] for k in writer_columns}
            writers.append([split, w, len(mine), totals[OURS][1]] + [r / t for r, t in totals.values()])
    by_writer = Table("Per writer", ["half", "writer", "homes", "placements", *writer_columns.values()], writers,
                      note="each half is two writers' homes (a home's name starts with its writer's letter)")
    bins = {s: calibration(splits[s], placed[s]) for s in SPLITS}
    calib = Table("Calibration of ours' confidence", ["half", "confidence", "placements", "mean confidence", "accuracy"],
                  [[s, *r] for s in SPLITS for r in bins[s]],
                  note="ECE (5 bins): " + ", ".join(f"{s} {expected_calibration_error(bins[s]):.3f}" for s in SPLITS))
    short = {OURS: "ours (learned)", "learned, embedding alone": "embedding alone", RAW_COSINE: "paper's eq., raw cos",
             ABDO + ", all experts": "Abdo et al. (here)", "most-filled container": "most-filled",
             "uniform random container (expected)": "random"}
    shown = [k for k in short if k in results]
    plots = [Plot("accuracy", "Written homes: new objects placed right", "method",
                  "accuracy", [short[k] for k in shown],
                  {f"{s} ({'tuned on' if s == 'dev' else 'held out'})": [results[k][s]["accuracy"] for k in shown]
                   for s in SPLITS}, kind="bar", ylim=(0, 1.02))]
    config = {"homes": {s: len(c) for s, c in splits.items()}, "placements": n, "experts": list(experts),
              "container voters": [v.name for v in voters],
              "data": "tidyplan/scenarios/data/written_homes/{dev,test}.yaml"}
    data = {k: {s: {kk: vv for kk, vv in r.items() if kk != "seconds"} for s, r in v.items()} for k, v in results.items()}
    data["homes_at_least_most_filled"] = at_least
    data["ece"] = {s: expected_calibration_error(bins[s]) for s in SPLITS}
    return Result("written-homes", config, data, [main, by_writer, homes, calib], plots, synthetic=True, paper_rows=PAPER_RUN_HERE,
                  origin="written for tidyplan by helper sessions (language models), not by real people")
