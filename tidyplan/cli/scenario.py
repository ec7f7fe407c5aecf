"""Write a synthetic scenario's survey CSV and participants' arrangement YAMLs, to inspect or replace."""

from __future__ import annotations

import sys

from tidyplan.cli.options import seed


def configure(parser) -> None:
    from tidyplan.scenarios import SCENARIOS

    parser.add_argument("name", choices=list(SCENARIOS), help="which synthetic scenario")
    parser.add_argument("-o", "--out", required=True, metavar="DIR",
                        help="directory for survey.csv, arrangements/*.yaml and README.txt")
    parser.add_argument("--seed", type=seed, default=0, help="generator seed (default 0)")


def run(args) -> int:
    import collections

    from tidyplan.scenarios import load_scenario
    from tidyplan.scenarios.files import write_scenario

    scenario = load_scenario(args.name, seed=args.seed)
    paths = write_scenario(scenario, args.out)
    ratings = scenario.ratings
    shares = collections.Counter(ratings.values.tolist())
    total = len(ratings)
    print(f"SYNTHETIC scenario {scenario.name!r} (seed {args.seed}): {len(ratings.pairs)} pairs x "
          f"{len(ratings.users)} users, {total} ratings")
    names = {0.0: "no", 0.5: "maybe", 1.0: "yes"}
    print("rating shares: " + ", ".join(f"{names[v]} {100 * shares[v] / total:.1f}%"
                                        for v in (0.0, 0.5, 1.0) if shares[v]))
    used = collections.Counter(len(a) for a in scenario.arrangements)
    print(f"{len(scenario.arrangements)} arrangements; containers used: "
          + ", ".join(f"{n} used {k}" for k, n in sorted(used.items())))
    print(f"wrote {len(paths)} files to {args.out}", file=sys.stderr)
    return 0
