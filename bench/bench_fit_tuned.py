"""`tidyplan fit` (the paper's model) against `tidyplan fit --tuned` (our engine), through the model file.

What a user gets who fits her own survey and then classifies a new person's ratings: the training
users' ratings are written as a survey CSV, fitted by the CLI with and without --tuned (seed 0, the
default), the model file is loaded back, and each held-out person's hidden ratings are predicted from
P random probes and turned into no/maybe/yes as `tidyplan predict --round` does (the tuned model's
cut-offs for the number of probes used; the paper's rounding). Macro-F over the three classes.

The crowds and splits are bench/bench_engines.py's (its `crowd` and `split`): pantry seed 7 and
groceries seed 11, the crowds held out from the engine's tuning (which used groceries seed 0). All
data are SYNTHETIC.

    python bench/bench_fit_tuned.py [--json bench/results/fit_tuned.json]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from bench_engines import crowd, split  # noqa: E402
from tidyplan.cli import main as cli  # noqa: E402
from tidyplan.preferences import PreferenceModel  # noqa: E402
from tidyplan.preferences.selection import macro_f  # noqa: E402
from tidyplan.preferences.tuned import rating_classes  # noqa: E402

HELD_OUT = [("pantry", 7), ("groceries", 11)]
PROBES = (4, 12, 20)


def score(model, cases) -> float:
    """Macro-F of the classes the model gives each held-out person's hidden ratings (as predict --round)."""
    truth, classes = [], []
    for _, probes, hidden in cases:
        known, _ = model.split_known(probes)
        pairs = [q for q, _ in hidden if model.knows(q)]
        if not known or not pairs:
            continue
        classes.append(rating_classes(model, model.predict_new_user(known, pairs), len(known)))
        truth += [v for q, v in hidden if model.knows(q)]
    return macro_f(np.array(truth), np.concatenate(classes))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", default="", help="write the figures as JSON here")
    args = ap.parse_args()
    load_before = os.getloadavg()
    out = {"synthetic": True, "fit_seed": 0, "probes": list(PROBES), "crowds": []}
    with tempfile.TemporaryDirectory() as tmp:
        for name, seed in HELD_OUT:
            ratings, _ = crowd(name, seed)
            entry = {"crowd": name, "seed": seed, "ratings": len(ratings), "f": {"fit": {}, "fit --tuned": {}}}
            for p in PROBES:
                train, cases = split(ratings, p, seed)
                survey = os.path.join(tmp, f"{name}-{seed}-{p}.csv")
                train.to_csv(survey)
                for label, extra in (("fit", []), ("fit --tuned", ["--tuned"])):
                    path = os.path.join(tmp, f"{name}-{seed}-{p}-{len(extra)}.json")
                    if cli(["fit", survey, "-o", path, *extra]) != 0:
                        raise SystemExit(f"tidyplan fit {' '.join(extra)} failed on {survey}")
                    model = PreferenceModel.load(path)
                    entry["f"][label][p] = score(model, cases)
                    if extra:
                        entry.setdefault("cutoffs", {})[p] = list(model.cutoffs_for(p)[1])
                entry["users_tested"] = entry.get("users_tested", {}) | {p: len(cases)}
            out["crowds"].append(entry)
    load_after = os.getloadavg()
    print("\n`tidyplan fit` vs `tidyplan fit --tuned`, through the model file (SYNTHETIC crowds held out "
          "from the engine's tuning): macro-F of a new person's no/maybe/yes, as `predict --round` gives them")
    print(f"load average before {load_before[0]:.1f}, after {load_after[0]:.1f}; fit seed 0; "
          "a fifth of the users held out, P random probes each")
    print(f"{'crowd':<16}{'model':<14}" + "".join(f"{'P=' + str(p):>8}" for p in PROBES))
    for entry in out["crowds"]:
        for label, f in entry["f"].items():
            print(f"{entry['crowd'] + ' ' + str(entry['seed']):<16}{label:<14}" + "".join(f"{f[p]:>8.3f}" for p in PROBES))
    out["load"] = {"before": load_before[0], "after": load_after[0]}
    if args.json:
        from tidyplan.atomic import atomic_write_text

        atomic_write_text(args.json, json.dumps(out, indent=1) + "\n")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
