"""Fit the biased matrix factorisation to a survey CSV and save the model (JSON).

The survey CSV has the header user,object_a,object_b,rating with ratings 0/0.5/1 or no/maybe/yes.
Defaults are the paper's: K=3 latent dimensions, lambda=0.01. `--select` chooses K and lambda by
cross-validation over users instead and reports whether that beats the defaults on held-out users.
`--tuned` fits our engine instead (tidyplan.preferences.tuned: the same factorisation plus a user ridge
and rating-class cut-offs learned from simulated new users), saved as model format version 2;
`probe` and `predict` then use its user ridge and, where ratings become no/maybe/yes, its cut-offs.
"""

from __future__ import annotations

import sys

from tidyplan.cli.options import MAX_K, real, seed, whole


def configure(parser) -> None:
    parser.add_argument("survey", metavar="SURVEY.csv",
                        help="ratings: user,object_a,object_b,rating (with --engine spark also Parquet)")
    parser.add_argument("-o", "--out", required=True, metavar="MODEL", help="where to write the model (JSON)")
    parser.add_argument("--k", type=whole(1, MAX_K), default=3,
                        help=f"latent dimensions K, 1..{MAX_K} (default 3, as the paper)")
    parser.add_argument("--reg", type=real(0.0), default=0.01,
                        help="regulariser lambda, finite and >= 0 (default 0.01, as the paper)")
    parser.add_argument("--seed", type=seed, default=0, help="seed of the random initialisation, >= 0 (default 0)")
    parser.add_argument("--engine", default="local",
                        help="fit engine from tidyplan.preferences.engines.ENGINES: local (alternating exact "
                             "ridge solves, default), lbfgs (the paper's optimiser), spark (the local engine's steps on "
                             "Apache Spark; see the Spark options below), or one registered later")
    parser.add_argument("--tuned", action="store_true",
                        help="fit our engine (user ridge and rating cut-offs learned from simulated new users; "
                             "README: 'Our engine') instead of the paper's model; any --engine but spark")
    parser.add_argument("--max-iter", type=whole(1, 10**7), default=2000, help="iteration limit of the engine")
    parser.add_argument("--select", action="store_true",
                        help="choose K and lambda by cross-validation over users (slower; prints the table)")
    from tidyplan.spark.cli import add_arguments  # light: pyspark loads only in run

    add_arguments(parser)


def run(args) -> int:
    import time

    from tidyplan.atomic import output_target
    from tidyplan.errors import InputError
    from tidyplan.preferences import PreferenceModel, Ratings
    from tidyplan.preferences.tuned import TunedPreferenceModel

    output_target(args.out)  # an output that cannot be written fails now, not after the fit
    if args.tuned and args.engine == "spark":
        raise InputError("--tuned is not available with --engine spark (the cut-offs are learned in this "
                         "process); fit with --engine local or lbfgs")
    if args.engine == "spark":  # Spark reads the file itself (CSV or Parquet); it never loads here
        from tidyplan.spark.cli import run_fit

        return run_fit(args)
    ratings = Ratings.from_csv(args.survey)
    k, reg = args.k, args.reg
    if args.select:
        from tidyplan.preferences.selection import compare_with_defaults, format_report

        report = compare_with_defaults(ratings, seed=args.seed, progress=sys.stderr)
        print(format_report(report))
        k, reg = report.best.k, report.best.reg
    start = time.perf_counter()
    kind = TunedPreferenceModel if args.tuned else PreferenceModel
    model = kind(k=k, reg=reg, seed=args.seed, engine=args.engine, max_iter=args.max_iter).fit(ratings)
    elapsed = time.perf_counter() - start
    if not model.converged_:
        print(f"tidyplan fit: warning: the {args.engine} engine stopped after {model.n_iter_} iterations "
              "before its convergence test was met (raise --max-iter)", file=sys.stderr)
    model.save(args.out)
    print(f"fitted K={model.k} lambda={model.reg:g} on {len(ratings)} ratings ({len(ratings.pairs)} pairs x "
          f"{len(ratings.users)} users): loss {model.loss_:.6f} after {model.n_iter_} iterations in "
          f"{1000 * elapsed:.0f} ms ({args.engine}{', tuned' if args.tuned else ''}) -> {args.out}")
    if args.tuned:
        cuts = model.cutoffs_for(12)
        print(f"tuned: user ridge {model.user_reg_:g}; "
              + (f"cut-offs for {len(model.cutoffs_)} probe counts, at P={cuts[0]}: "
                 + " / ".join(f"{c:g}" for c in cuts[1]) if cuts else
                 "no cut-offs learned (too few users with enough ratings, or not 2-3 rating classes): rounding"))
    return 0
