"""Run the paper's experiments on a synthetic scenario or your own data: tables on stdout, JSON + PNG in --out."""

from __future__ import annotations

import sys

from tidyplan.cli.options import seed, whole


def configure(parser) -> None:
    from tidyplan.experiments import EXPERIMENTS
    from tidyplan.scenarios import SCENARIOS

    parser.add_argument("experiment", choices=list(EXPERIMENTS) + ["all"],
                        help="which experiment (all: every one, each on its default scenario)")
    parser.add_argument("--scenario", choices=list(SCENARIOS),
                        help="synthetic scenario to run on (default: the experiment's own)")
    parser.add_argument("--ratings", metavar="CSV", help="your survey CSV user,object_a,object_b,rating "
                                                         "instead of a synthetic scenario")
    parser.add_argument("--arrangements", metavar="DIR", help="directory of your participants' arrangement "
                                                              "YAMLs (container: [objects]), with --ratings")
    parser.add_argument("--homes", metavar="PATH", help="with `homes`: your homes, a YAML file or a directory of "
                                                        "them (arrangement: {container: [objects]}, new: {object: "
                                                        "container or [containers]}; README)")
    parser.add_argument("--experts", metavar="E[,E...]", help="with `homes`: the experts to measure, as "
                                                             "`tidyplan place --experts` takes them (default: household)")
    parser.add_argument("--model", metavar="MODEL.json", help="with `homes`: a model written by `tidyplan fit`, "
                                                            "heard where it knows the pairs, as `tidyplan place "
                                                            "--model` hears it")
    parser.add_argument("--protocol", choices=["paper", "ours"], default="paper",
                        help="paper (default): the paper's protocol as written, with its run counts (20-100 runs: "
                             "minutes to hours); ours: tidyplan's departures and engine, small run counts")
    parser.add_argument("--runs", type=whole(1, 100_000), help="number of runs (default: the paper's count under --protocol "
                                                 "paper, a small one under --protocol ours)")
    parser.add_argument("--seed", type=seed, default=0, help="seed of the scenario and the runs (default 0)")
    parser.add_argument("--out", default="results", metavar="DIR",
                        help="directory for <experiment>.json, .md and PNG plots (default: results)")
    parser.add_argument("--quiet", action="store_true", help="no progress on stderr")


def run(args) -> int:
    from tidyplan.errors import InputError
    from tidyplan.experiments import EXPERIMENTS, NEEDS_HOMES, NO_PROTOCOL
    from tidyplan.experiments.report import format_result, save_result

    if args.arrangements and not args.ratings:
        raise InputError("--arrangements needs --ratings (your survey CSV) as well")
    if args.ratings and args.scenario:
        raise InputError("give either --scenario or --ratings, not both")
    homes_only = [flag for flag, v in (("--homes", args.homes), ("--experts", args.experts), ("--model", args.model))
                  if v is not None]
    if homes_only and args.experiment != "homes":
        verb = "apply" if len(homes_only) > 1 else "applies"
        raise InputError(f"{' and '.join(homes_only)} only {verb} to `tidyplan evaluate homes`, not {args.experiment!r}")
    if args.experiment == "homes" and (args.ratings or args.scenario):
        raise InputError("evaluate homes reads --homes, not --ratings or --scenario")
    if args.runs is not None and args.runs < 1:
        raise InputError(f"--runs must be at least 1, got {args.runs}")
    scenario = None
    if args.ratings:
        from tidyplan.scenarios.files import scenario_from_files

        scenario = scenario_from_files(args.ratings, args.arrangements)
    elif args.scenario:
        from tidyplan.scenarios import load_scenario

        scenario = load_scenario(args.scenario, seed=args.seed)
    from tidyplan.errors import TidyplanError

    names = [n for n in EXPERIMENTS if n not in NEEDS_HOMES] if args.experiment == "all" else [args.experiment]
    if args.experiment == "all":
        print(f"evaluate all: {', '.join(NEEDS_HOMES)} skipped (it reads your homes: "
              "`tidyplan evaluate homes --homes PATH`)", file=sys.stderr)
    extra = {}
    if args.experiment == "homes":
        from tidyplan.preferences.experts.registry import split_specs

        specs = split_specs(args.experts or "household")
        if not specs:
            raise InputError(f"--experts {args.experts!r} names no expert")
        extra = {"homes": args.homes, "experts": tuple(specs)}
        if args.model is not None:
            extra["model"] = args.model
    if args.experiment == "all" and args.protocol == "paper":
        # Under the paper's protocol shelving already trains on R': shelving-experts would repeat it.
        names.remove("shelving-experts")
        print("evaluate all: shelving-experts skipped (the same as shelving under --protocol paper)",
              file=sys.stderr)
    failed = 0
    for name in names:
        how = "" if name in NO_PROTOCOL else f" --protocol {args.protocol}"
        print(f"evaluate {name}{how}: running ...", file=sys.stderr, flush=True)
        try:
            result = EXPERIMENTS[name](scenario, runs=args.runs, seed=args.seed, quiet=args.quiet,
                                       protocol=args.protocol, **extra)
        except TidyplanError as exc:
            if len(names) == 1:
                raise
            # With "all", one experiment that cannot run on these data must not hide the others.
            print(f"evaluate {name}: error: {exc}", file=sys.stderr)
            failed = failed or exc.exit_code
            continue
        paths = save_result(result, args.out)
        print(format_result(result))
        print(f"evaluate {name}: wrote {', '.join(str(p) for p in paths)}", file=sys.stderr)
    return failed
