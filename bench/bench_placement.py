"""Benchmark: placing new objects: accuracy per method on each set, and what a placement costs.

Prints two tables, ours beside the anchors measured in the same run:
1. accuracy on Housekeep val (REAL crowd data; train objects placed, val objects new; a placement is
   right in a receptacle >= 6 of 10 annotators call tidy) and on our SYNTHETIC household scenarios (dev:
   tuned on; test: held out), the written homes' test half (SYNTHETIC, written apart from our trees), and,
   given a taxonomy file, on the taxonomy homes' test half (seed 0: as
   they are, renamed, thinned to one or two placed objects a container, one container emptied): the
   learned method (ours, default), the paper's method, each expert alone (learned, and with the paper's
   equation), the earlier tuned mixture, most-filled container, uniform random;
2. time: `tidyplan place` for 10 new objects among 40 placed as a whole fresh process (goal <= 2 s; anchor:
   the bare start `tidyplan --version`), wall and CPU, with the caches warm, with the embedding cache
   emptied before each run (the model loads), and once with an empty cache folder (the first run ever
   builds WordNet's hierarchy); and one call in process once loaded (goal <= 50 ms; anchor: the paper's
   method on the same call).
Run: python bench/bench_placement.py [--repeats N] [--skip-accuracy] [--no-first-run]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# 40 everyday objects in 6 containers, and 10 new ones: the shape of issue 10's timing goal.
ARRANGEMENT = {
    "fridge": ["milk", "cheese", "eggs", "butter", "yogurt", "ham", "lettuce"],
    "pantry shelf": ["pasta", "rice", "cereal", "flour", "sugar", "crackers", "canned beans"],
    "cutlery drawer": ["fork", "spoon", "knife", "whisk", "spatula", "ladle"],
    "bookshelf": ["novel", "dictionary", "atlas", "photo album", "magazine", "comic book", "cookbook"],
    "bathroom cabinet": ["toothpaste", "shampoo", "soap", "razor", "band-aid", "ibuprofen", "comb"],
    "toy box": ["doll", "teddy bear", "toy car", "puzzle", "ball", "lego bricks"],
}
NEW = ["jam", "oatmeal", "teaspoon", "poetry book", "hand sanitizer", "jenga", "frozen peas", "cheese grater",
       "hair dryer", "board game"]


def median_ms(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return 1000 * statistics.median(times)


def process_ms(cmd: list[str], env: dict, repeats: int, before=None) -> tuple[float, float]:
    """Median wall and CPU (user + system) milliseconds of the process `cmd`, `before()` run ahead
    of each (untimed)."""
    import resource

    walls, cpus = [], []
    for _ in range(repeats):
        if before is not None:
            before()
        r0, t = resource.getrusage(resource.RUSAGE_CHILDREN), time.perf_counter()
        subprocess.run(cmd, capture_output=True, check=True, env=env)
        wall, r1 = time.perf_counter() - t, resource.getrusage(resource.RUSAGE_CHILDREN)
        walls.append(wall)
        cpus.append((r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime))
    return 1000 * statistics.median(walls), 1000 * statistics.median(cpus)


def accuracy_rows() -> list[tuple]:
    from tidyplan.experiments.housekeep import (default_experts, default_voters, household_cases, housekeep_cases,
                                                methods, random_accuracy, score)
    from tidyplan.experiments.written_homes import written_cases  # homes written apart from our trees
    from tidyplan.errors import InputError

    sets = {}
    try:
        sets["Housekeep val (real)"] = housekeep_cases()
    except InputError as exc:
        print(f"bench_placement: Housekeep data not found ({exc}); its column is left out", file=sys.stderr)
    sets["household dev (synthetic, tuned on)"] = household_cases("dev")
    sets["household test (synthetic, held out)"] = household_cases("test")
    sets["written homes test (synthetic, held out)"] = written_cases("test")
    try:  # homes sorted by a store's categories: their held-out half, seed 0 (tidyplan.experiments.taxonomy_homes)
        from tidyplan.experiments import taxonomy_homes

        tree = taxonomy_homes.load_tree()
        half = taxonomy_homes.split_of(taxonomy_homes.top_categories(tree))
        test = [c for c in taxonomy_homes.taxonomy_cases(seed=0, tree=tree) if half[taxonomy_homes.top_category(c)] == "test"]
        sets["taxonomy homes test (synthetic homes, real categories)"] = test
        sets["same, containers renamed 'box a', 'box b', ..."] = [taxonomy_homes.renamed(c) for c in test]
        sets["same, one or two placed objects a container"] = [taxonomy_homes.fewer_placed(c) for c in test]
        sets["same, one container emptied of its placed objects"] = [taxonomy_homes.one_emptied(c) for c in test]
    except InputError as exc:
        print(f"bench_placement: no taxonomy file ({exc}); its column is left out", file=sys.stderr)
    table = methods(default_experts(), voters=default_voters())
    rows = []
    for name, method in table.items():
        rows.append((name, *[score(cases, method)["accuracy"] for cases in sets.values()]))
        print(f"  {name}", file=sys.stderr, flush=True)
    rows.append(("uniform random container (expected)", *[random_accuracy(c)["accuracy"] for c in sets.values()]))
    return list(sets), rows


def timing_rows(repeats: int, first_run: bool = True) -> list[tuple]:
    """(what, ours (wall, CPU) ms, anchor (wall, CPU) ms or None, anchor's label, goal ms) rows. The
    processes run with a cache folder of their own (TIDYPLAN_CACHE), so the user's is not touched."""
    from tidyplan.preferences.experts.placement import place_objects
    from tidyplan.preferences.experts.registry import resolve_container_voters, resolve_experts

    rows = []
    exe = shutil.which("tidyplan") or str(Path(sys.executable).with_name("tidyplan"))
    n = max(3, repeats // 3)
    with tempfile.TemporaryDirectory() as tmp:
        arr = Path(tmp) / "home.yaml"
        arr.write_text(json.dumps(ARRANGEMENT))  # JSON is YAML
        cache = Path(tmp) / "cache"
        env = {**os.environ, "TIDYPLAN_CACHE": str(cache)}
        place = [exe, "place", "--arrangement", str(arr), "--objects", ",".join(NEW), "--json"]
        bare = process_ms([exe, "--version"], env, n)
        if first_run:  # one run: it builds WordNet's noun hierarchy (~9 s CPU) into the empty folder
            rows.append(("`tidyplan place`, first run ever: empty cache folder (builds WordNet's hierarchy once)",
                         process_ms(place, env, 1), bare, "bare start `tidyplan --version`", None))
        else:
            subprocess.run(place, capture_output=True, check=True, env=env)
        rows.append(("`tidyplan place`, 10 new among 40 placed, fresh process, caches warm",
                     process_ms(place, env, n), bare, "bare start `tidyplan --version`", 2000))
        forget = lambda: shutil.rmtree(cache / "embeddings", ignore_errors=True)  # noqa: E731
        rows.append(("same, embedding cache emptied first (the model loads; 56 names, objects and containers, embedded)",
                     process_ms(place, env, n, before=forget), bare, "bare start `tidyplan --version`", 2000))
    experts, voters = resolve_experts(["household"]), resolve_container_voters(["household"])
    place_objects(ARRANGEMENT, NEW, experts, container_voters=voters)
    warm = median_ms(lambda: place_objects(ARRANGEMENT, NEW, experts, container_voters=voters), repeats)
    paper = median_ms(lambda: place_objects(ARRANGEMENT, NEW, experts, method="paper"), repeats)
    rows.append(("one call in process once loaded (learned; wall)", (warm, None), (paper, None),
                 "the paper's method, same call", 50))
    # the same home with containers named as Housekeep's receptacles, so that the crowd model votes
    named = dict(zip(["fridge", "shelf", "top cabinet", "bottom cabinet", "counter", "chest"], ARRANGEMENT.values()))
    place_objects(named, NEW, experts, container_voters=voters)
    rows.append(("same, containers named as Housekeep's receptacles (the crowd model votes)",
                 (median_ms(lambda: place_objects(named, NEW, experts, container_voters=voters), repeats), None),
                 (median_ms(lambda: place_objects(named, NEW, experts, method="paper"), repeats), None),
                 "the paper's method, same call", 50))
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=15)
    parser.add_argument("--skip-accuracy", action="store_true", help="only the timing table")
    parser.add_argument("--no-first-run", action="store_true",
                        help="skip the one run with an empty cache folder (it builds WordNet's hierarchy, ~10 s)")
    args = parser.parse_args()
    load = os.getloadavg()
    print(f"bench_placement: load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} (shared 2-core machine)")
    if not args.skip_accuracy:
        sets, rows = accuracy_rows()
        print("\naccuracy: share of new objects placed in a right container")
        print("| method | " + " | ".join(sets) + " |")
        print("|---|" + "---|" * len(sets))
        for name, *accs in rows:
            print(f"| {name} | " + " | ".join(f"{a:.3f}" for a in accs) + " |")
    print(f"\ntime (medians of {args.repeats} in process, {max(3, args.repeats // 3)} processes)")
    print("| measurement | ours wall ms | ours CPU ms | anchor wall ms | anchor CPU ms | ours/anchor (wall) | anchor | goal | verdict |")
    print("|---|---|---|---|---|---|---|---|---|")
    for what, ours, anchor, label, goal in timing_rows(args.repeats, not args.no_first_run):
        cpu = "" if ours[1] is None else f"{ours[1]:.1f}"
        anchor_cpu = "" if anchor[1] is None else f"{anchor[1]:.1f}"
        verdict = "" if goal is None else ("met" if ours[0] <= goal else "NOT met on wall" +
                                           ("" if ours[1] is None or ours[1] > goal else ", met on CPU"))
        print(f"| {what} | {ours[0]:.1f} | {cpu} | {anchor[0]:.1f} | {anchor_cpu} | {ours[0] / anchor[0]:.2f} | "
              f"{label} | {'' if goal is None else f'<= {goal} ms'} | {verdict} |")
    print("load average after: %.2f %.2f %.2f" % os.getloadavg())
    return 0


if __name__ == "__main__":
    sys.exit(main())
