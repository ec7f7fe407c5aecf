"""Benchmark: placing new objects: accuracy per method on each set, and what a placement costs.

Prints two tables, ours beside the anchors measured in the same run:
1. accuracy on Housekeep val (REAL crowd data; train objects placed, val objects new; a placement is
   right in a receptacle >= 6 of 10 annotators call tidy) and on our SYNTHETIC household scenarios (dev:
   tuned on; test: held out): the learned method (ours, default), the paper's method, each expert alone
   (learned, and with the paper's equation), the earlier tuned mixture, most-filled container, uniform random;
2. time: `tidyplan place` for 10 new objects among 40 placed as a whole cold process (goal <= 2 s; anchor:
   `tidyplan --version`-like bare start `tidyplan planners`), and one call in process once loaded
   (goal <= 50 ms; anchor: the paper's method on the same call).
Run: python bench/bench_placement.py [--repeats N] [--skip-accuracy]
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


def children_cpu_ms(fn, repeats: int) -> float:
    """Mean CPU time (user + system) of the child processes `fn` runs."""
    import resource

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    for _ in range(repeats):
        fn()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return 1000 * ((after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)) / repeats


def accuracy_rows() -> list[tuple]:
    from tidyplan.experiments.housekeep import (default_experts, household_cases, housekeep_cases, methods,
                                                random_accuracy, score)
    from tidyplan.errors import InputError

    sets = {}
    try:
        sets["Housekeep val (real)"] = housekeep_cases()
    except InputError as exc:
        print(f"bench_placement: Housekeep data not found ({exc}); its column is left out", file=sys.stderr)
    sets["household dev (synthetic, tuned on)"] = household_cases("dev")
    sets["household test (synthetic, held out)"] = household_cases("test")
    table = methods(default_experts())
    rows = []
    for name, method in table.items():
        rows.append((name, *[score(cases, method)["accuracy"] for cases in sets.values()]))
        print(f"  {name}", file=sys.stderr, flush=True)
    rows.append(("uniform random container (expected)", *[random_accuracy(c)["accuracy"] for c in sets.values()]))
    return list(sets), rows


def timing_rows(repeats: int) -> list[tuple]:
    from tidyplan.preferences.experts.placement import place_objects
    from tidyplan.preferences.experts.registry import resolve_experts

    rows = []
    exe = shutil.which("tidyplan") or str(Path(sys.executable).with_name("tidyplan"))
    with tempfile.TemporaryDirectory() as tmp:
        arr = Path(tmp) / "home.yaml"
        arr.write_text(json.dumps(ARRANGEMENT))  # JSON is YAML
        place = [exe, "place", "--arrangement", str(arr), "--objects", ",".join(NEW), "--json"]
        bare = [exe, "planners"]
        subprocess.run(place, capture_output=True, check=True)  # warm the on-disk caches once
        run = lambda cmd: subprocess.run(cmd, capture_output=True, check=True)  # noqa: E731
        n = max(3, repeats // 3)
        cold, cold_cpu = median_ms(lambda: run(place), n), children_cpu_ms(lambda: run(place), n)
        start, start_cpu = median_ms(lambda: run(bare), n), children_cpu_ms(lambda: run(bare), n)
    rows.append(("`tidyplan place`, 10 new among 40 placed, whole process (wall)", cold, start,
                 "bare `tidyplan planners` process", "<= 2000 ms"))
    rows.append(("same, CPU time of the process (what the wall time is on an idle core)", cold_cpu, start_cpu,
                 "same, CPU", "<= 2000 ms"))
    experts = resolve_experts(["household"])
    place_objects(ARRANGEMENT, NEW, experts)
    warm = median_ms(lambda: place_objects(ARRANGEMENT, NEW, experts), repeats)
    paper = median_ms(lambda: place_objects(ARRANGEMENT, NEW, experts, method="paper"), repeats)
    rows.append(("one call in process once loaded (learned)", warm, paper, "the paper's method, same call",
                 "<= 50 ms"))
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=15)
    parser.add_argument("--skip-accuracy", action="store_true", help="only the timing table")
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
    print("| measurement | ours ms | anchor ms | ours/anchor | anchor | goal |")
    print("|---|---|---|---|---|---|")
    for what, ours, anchor, label, goal in timing_rows(args.repeats):
        print(f"| {what} | {ours:.1f} | {anchor:.1f} | {ours / anchor:.2f} | {label} | {goal} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
