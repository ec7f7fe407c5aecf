"""Write the HTML page of each episode directory (report.html beside its report.json) and an index page
across them: success rates, d and time per episode, with plots."""

from __future__ import annotations

import argparse
import sys


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("dirs", nargs="+", metavar="DIR", help="episode directories (written by `tidyplan episode --out`)")
    parser.add_argument("-o", "--out", default="index.html", help="the index page (default: index.html)")


def run(args: argparse.Namespace) -> int:
    from tidyplan.report import write_index

    out = write_index(args.dirs, args.out)
    for d in args.dirs:
        print(f"wrote {d.rstrip('/')}/report.html", file=sys.stderr)
    print(f"wrote {out}")
    return 0
