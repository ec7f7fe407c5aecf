"""Argument types for numeric options (each checks range and finiteness; argparse names the option) and the
`--objects` list."""

from __future__ import annotations

import argparse
import math

from tidyplan.errors import InputError

MAX_K = 50  # = tidyplan.preferences.model.MAX_K (kept here so that `tidyplan --help` needs no numpy)
MAX_SEED = 2**32 - 1  # numpy's SeedSequence takes any int >= 0; 32 bits are plenty for a command line


def whole(low: int = 0, high: int | None = None):
    """An argparse type for a whole number in [low, high] (high None: no upper bound)."""

    def parse(text: str) -> int:
        try:
            value = int(text, 10)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number, not {text!r}") from None
        if value < low or (high is not None and value > high):
            span = f"{low}..{high}" if high is not None else f">= {low}"
            raise argparse.ArgumentTypeError(f"must be {span}, not {value}")
        return value

    parse.__name__ = "whole number"
    return parse


def real(low: float = -math.inf, high: float = math.inf, *, low_open: bool = False, high_open: bool = False):
    """An argparse type for a finite number in the interval from `low` to `high` (ends open if asked)."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, not {text!r}") from None
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"must be a finite number, not {text!r}")
        if value < low or value > high or (low_open and value == low) or (high_open and value == high):
            lo = "(" if low_open else "["
            hi = ")" if high_open else "]"
            raise argparse.ArgumentTypeError(f"must be in {lo}{low:g}, {high:g}{hi}, not {value:g}")
        return value

    parse.__name__ = "number"
    return parse


seed = whole(0, MAX_SEED)


def objects_option(parser, help: str, *, required: bool = False, several: bool = True) -> None:
    """`--objects`: names comma-separated, the option given once or more; with `several` (verbs that
    take no positional argument, which a list would swallow) also one name an argument (`--objects
    "a, b" c`). Read them with `object_list`."""
    if several:
        parser.add_argument("--objects", action="extend", nargs="+", required=required, default=[],
                            metavar="a,b", help=help + " (comma-separated, or one name an argument)")
    else:
        parser.add_argument("--objects", action="append", required=required, default=[], metavar="a,b,...",
                            help=help + " (comma-separated; the option may be given again)")


def object_list(values, *, placed=(), source: str = "the arrangement") -> list[str]:
    """The names of `--objects` (its arguments, each comma-separated), in order, the first occurrence
    kept and empty entries dropped, each as every reader takes a name (`tidyplan.naming.object_name`).
    InputError for a name with a control character, for two of them that differ only in case, or for
    one that differs only in case from a name of `placed` (the objects of `source`, which the list may
    repeat exactly)."""
    from tidyplan.naming import case_key, check_case, object_name

    out: list[str] = []
    for value in [values] if isinstance(values, str) else values:
        for entry in value.split(","):
            if entry.strip() and (name := object_name(entry, what="--objects name")) not in out:
                out.append(name)
    check_case(out, what="--objects")
    known = {case_key(p): p for p in placed}
    for name in out:
        other = known.get(case_key(name), name)
        if other != name:
            raise InputError(f"--objects names {name!r}, which {source} spells {other!r}; spell them the same "
                             "(one object) or differently (two)")
    return out
