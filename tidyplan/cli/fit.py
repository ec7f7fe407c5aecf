"""Fit the biased matrix factorisation to a survey CSV and save the model (JSON).

The survey CSV has the header user,object_a,object_b,rating with ratings 0/0.5/1 or no/maybe/yes.
Defaults are the paper's: K=3 latent dimensions, lambda=0.01. `--select` chooses K and lambda by
cross-validation over users instead and reports whether that beats the defaults on held-out users.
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
    parser.add_argument("--max-iter", type=whole(1, 10**7), default=2000, help="iteration limit of the engine")
    parser.add_argument("--select", action="store_true",
                        help="choose K and lambda by cross-validation over users (slower; prints the table)")
    from tidyplan.spark.cli import add_arguments  # light: pyspark loads only in run

    add_arguments(parser)


def run(args) -> int:
    import time

    from tidyplan.atomic import output_target
    from tidyplan.preferences import PreferenceModel, Ratings

    output_target(args.out)  # an output that cannot be written fails now, not after the fit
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
    model = PreferenceModel(k=k, reg=reg, seed=args.seed, engine=args.engine, max_iter=args.max_iter).fit(ratings)
    elapsed = time.perf_counter() - start
    if not model.converged_:
        print(f"tidyplan fit: warning: the {args.engine} engine stopped after {model.n_iter_} iterations "
              "before its convergence test was met (raise --max-iter)", file=sys.stderr)
    model.save(args.out)
    print(f"fitted K={model.k} lambda={model.reg:g} on {len(ratings)} ratings ({len(ratings.pairs)} pairs x "
          f"{len(ratings.users)} users): loss {model.loss_:.6f} after {model.n_iter_} iterations in "
          f"{1000 * elapsed:.0f} ms ({args.engine}) -> {args.out}")
    return 0
