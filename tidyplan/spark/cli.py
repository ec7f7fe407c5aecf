"""The Spark options of `tidyplan fit` and its run with `--engine spark` (the ratings file never loads locally)."""

from __future__ import annotations

import sys

from tidyplan.cli.options import real, whole
from tidyplan.errors import InputError, TidyplanError


def add_arguments(parser) -> None:
    """Add --master, --partitions, --conf, --tol and --format (used only with --engine spark)."""
    group = parser.add_argument_group("Spark engine (--engine spark; needs tidyplan[spark])")
    group.add_argument("--master", default=None,
                       help="Spark master URL, e.g. local[2], spark://host:7077, yarn, k8s://... (default: "
                            "spark-submit's --master, spark.master in $SPARK_CONF_DIR/spark-defaults.conf, "
                            "else local[*])")
    group.add_argument("--partitions", type=whole(1, 100_000), default=None,
                       help="partitions of the ratings and shuffles (default: 2 per core of the cluster)")
    group.add_argument("--conf", action="append", default=[], metavar="KEY=VALUE",
                       help="a Spark setting, e.g. spark.driver.memory=8g (repeatable)")
    group.add_argument("--tol", type=real(0.0, 1.0), default=1e-10,
                       help="stop when a sweep lowers the loss by less than this, relative (default 1e-10, "
                            "as the local engine; each Spark sweep is a distributed job)")
    group.add_argument("--format", choices=("csv", "parquet"), default=None,
                       help="ratings format (default: .csv is the survey CSV, anything else Parquet)")


def parse_conf(items: list[str]) -> dict[str, str]:
    """{key: value} from KEY=VALUE strings; InputError names a malformed one."""
    conf = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise InputError(f"--conf expects KEY=VALUE, got {item!r}")
        conf[key.strip()] = value
    return conf


def run_fit(args) -> int:
    """`tidyplan fit RATINGS --engine spark ...`: read and fit on Spark, save the model like any other."""
    from tidyplan.spark.engine import fit_model

    if getattr(args, "select", False):
        raise InputError("--select (cross-validation) runs on the local engine only; pass --k and --reg")
    if args.partitions is not None and args.partitions < 1:
        raise InputError(f"--partitions must be at least 1, got {args.partitions}")
    fit = fit_model(args.survey, k=args.k, reg=args.reg, seed=args.seed, tol=args.tol, max_iter=args.max_iter,
                    master=args.master, partitions=args.partitions, conf=parse_conf(args.conf), fmt=args.format,
                    progress=True)
    model = fit.model
    if not model.converged_:
        print(f"tidyplan fit: warning: the spark engine stopped after {model.n_iter_} iterations "
              "before its convergence test was met", file=sys.stderr)
    model.save(args.out)
    print(f"fitted K={model.k} lambda={model.reg:g} on {fit.n_ratings} ratings ({len(model.pairs_)} pairs x "
          f"{len(model.users_)} users): loss {model.loss_:.6f} after {model.n_iter_} iterations on Spark "
          f"({fit.master}): start-up {fit.startup_s:.1f} s, read {fit.read_s:.1f} s, fit {fit.fit_s:.1f} s "
          f"-> {args.out}")
    if not model.converged_:
        raise TidyplanError("fit did not converge; raise --max-iter")
    return 0
