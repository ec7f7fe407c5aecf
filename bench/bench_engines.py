"""Which engine predicts a new person best: tuned on one synthetic crowd, reported on others.

The engine (tidyplan.preferences.tuned) was tuned on the `groceries` crowd, seed 0 (the development
crowd). It is reported here on crowds it was not tuned on: `pantry` (other tastes, blended, another
answer model; seed 100 was used only to set the crowd's noise level, before any engine was run on it,
so that the paper's engine lands near the issue's 0.41) and seeds nobody looked at before the final
run (pantry 7, groceries 11). Per crowd, a fifth of the users are held out; each shows P random
ratings as probes and the rest are predicted with the pair model fixed; macro-F over no/maybe/yes.
The oracle predicts what each person would answer without noise (pantry only: it knows their tastes).
All data are SYNTHETIC.

    python bench/bench_engines.py [--quick] [--json bench/results/engines.json]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from tidyplan.preferences import PreferenceModel, Ratings  # noqa: E402
from tidyplan.preferences.selection import macro_f, round_to_classes  # noqa: E402
from tidyplan.preferences.tuned import TunedPreferenceModel  # noqa: E402

CROWDS = [("groceries", 0, "development (tuned on)"), ("pantry", 100, "held out (noise level set on it)"),
          ("pantry", 7, "held out, never looked at"), ("groceries", 11, "held out seed, never looked at")]


def load(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def crowd(name: str, seed: int):
    """(Ratings, oracle {(user, pair): rating} or None) of a synthetic crowd."""
    if name == "pantry":
        from tidyplan.scenarios import pantry

        c = pantry.crowd(seed)
        return Ratings.from_records(c.records), c.oracle
    from tidyplan.scenarios import load_scenario

    return load_scenario(name, seed).ratings, None


def split(ratings: Ratings, p: int, seed: int):
    """Train ratings (four fifths of the users) and test cases (user, probes, hidden) with p probes."""
    rng = np.random.default_rng([seed, 99])
    users = list(ratings.users)
    order = rng.permutation(len(users))
    n_test = len(users) // 5
    test, train = [users[i] for i in order[:n_test]], [users[i] for i in order[n_test:]]
    cases = []
    for u in test:
        known = sorted(ratings.user_ratings(u).items())
        if len(known) <= p:
            continue
        chosen = set(rng.choice(len(known), p, replace=False).tolist())
        cases.append((u, {known[i][0]: known[i][1] for i in chosen},
                      [known[i] for i in range(len(known)) if i not in chosen]))
    return ratings.subset_users(train), cases


def score(model, cases, p: int, oracle=None) -> tuple[float, float | None]:
    """(macro-F of the model's classes on the hidden ratings, oracle macro-F on the same ratings)."""
    truth, pred, best = [], [], []
    for user, probes, hidden in cases:
        known, _ = model.split_known(probes)
        pairs = [q for q, _ in hidden if model.knows(q)]
        if not known or not pairs:
            continue
        pred.append(model.predict_new_user(known, pairs))
        truth += [v for q, v in hidden if model.knows(q)]
        if oracle is not None:
            best += [oracle[(user, q)] for q in pairs]
    t, values = np.array(truth), np.concatenate(pred)
    classes = model.classify(values, (0.0, 0.5, 1.0), p) if hasattr(model, "classify") else round_to_classes(values)
    return macro_f(t, classes), (macro_f(t, np.array(best)) if oracle is not None else None)


ENGINES = {
    "paper (eq. 7 minimum, rounding)": lambda seed: PreferenceModel(seed=seed),
    "paper optimiser (L-BFGS)": lambda seed: PreferenceModel(seed=seed, engine="lbfgs", tol=1e-9),
    "ours, cut-offs only (user ridge = paper's)": lambda seed: TunedPreferenceModel(seed=seed, user_reg=0.005),
    "ours (tuned)": lambda seed: TunedPreferenceModel(seed=seed),
}


def median_time(fn, repeats: int) -> tuple[float, float]:
    """Median wall and CPU seconds of fn() over `repeats` runs."""
    wall, cpu = [], []
    for _ in range(repeats):
        c, t = time.process_time(), time.perf_counter()
        fn()
        wall.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    return statistics.median(wall), statistics.median(cpu)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="P = 12 only, one fit seed")
    ap.add_argument("--json", default="", help="write the figures as JSON here")
    args = ap.parse_args()
    probes = (12,) if args.quick else (4, 12, 20)
    seeds = (0,) if args.quick else (0, 1, 2)
    load_before = os.getloadavg()
    rows, out = [], {"synthetic": True, "probes": list(probes), "fit_seeds": list(seeds), "crowds": []}
    for name, seed, role in CROWDS:
        ratings, oracle = crowd(name, seed)
        load(f"{name} seed {seed}: {ratings}")
        entry = {"crowd": name, "seed": seed, "role": role, "ratings": len(ratings), "f": {}}
        for p in probes:
            train, cases = split(ratings, p, seed)
            for label, make in ENGINES.items():
                fs, best = [], None
                for s in seeds[:1] if "L-BFGS" in label else seeds:  # L-BFGS is slow: one fit seed
                    f, best = score(make(s).fit(train), cases, p, oracle)
                    fs.append(f)
                entry["f"].setdefault(label, {})[p] = float(np.mean(fs))
                if best is not None:
                    entry["f"].setdefault("oracle (true tastes)", {})[p] = best
            load(f"  P={p}: " + ", ".join(f"{k} {v[p]:.3f}" for k, v in entry["f"].items()))
        out["crowds"].append(entry)
        rows.append(entry)
    from tidyplan.scenarios import load_scenario

    g = load_scenario("groceries", 0).ratings
    PreferenceModel().fit(g)
    TunedPreferenceModel().fit(g)
    timing = {label: median_time(lambda m=make: m(0).fit(g), 3 if args.quick else 11)
              for label, make in ENGINES.items() if "L-BFGS" not in label}
    load_after = os.getloadavg()
    print("Engines on synthetic crowds (SYNTHETIC data; not the paper's): macro-F of a new user's hidden ratings")
    print(f"load average before {load_before[0]:.1f}, after {load_after[0]:.1f} (2 cores, shared)")
    print(f"fit seeds {list(seeds)} (mean; L-BFGS seed 0 only), a fifth of the users held out, P random probes each")
    for entry in rows:
        print(f"\n{entry['crowd']} seed {entry['seed']} ({entry['role']}), {entry['ratings']} ratings")
        print(f"{'engine':<44}" + "".join(f"{'P=' + str(p):>9}" for p in probes))
        for label, f in entry["f"].items():
            print(f"{label:<44}" + "".join(f"{f[p]:>9.3f}" for p in probes))
    print("\nfit on the groceries-sized matrix (179 x 1,284, synthetic groceries seed 0): median wall / CPU")
    for label, (w, c) in timing.items():
        print(f"{label:<44}{w * 1e3:>8.1f} ms {c * 1e3:>8.1f} ms CPU")
    print("goal: macro-F at P=12 >= 0.44 on a held-out crowd; fit <= 50 ms")
    out["fit_ms"] = {k: {"wall": w * 1e3, "cpu": c * 1e3} for k, (w, c) in timing.items()}
    out["load"] = {"before": load_before[0], "after": load_after[0]}
    if args.json:
        from tidyplan.atomic import atomic_write_text

        atomic_write_text(args.json, json.dumps(out, indent=1) + "\n")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
