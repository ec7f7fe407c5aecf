"""Run the pyperplan library on a domain and problem file and write the plan (the pyperplan-lib planner)."""

from __future__ import annotations

import argparse
import logging
import sys

from tidyplan.planning.errors import UnsolvableError


def main(argv: list[str] | None = None) -> int:
    """Exit 0 with the plan written, UnsolvableError.exit_code if the search space holds no plan."""
    ap = argparse.ArgumentParser(prog="python -m tidyplan.planning.pyperplan_run")
    ap.add_argument("domain")
    ap.add_argument("problem")
    ap.add_argument("plan")
    ap.add_argument("--search", default="gbf")
    ap.add_argument("--heuristic", default="hff")
    ap.add_argument("--preferred", default="false")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.WARNING, stream=sys.stderr)
    from pyperplan import planner as pp

    # Uninformed searches take no heuristic (as in pyperplan's own command line).
    heuristic_class = None if args.search in ("bfs", "ids", "sat") else pp.HEURISTICS[args.heuristic]
    preferred = args.preferred.lower() in ("1", "true", "yes")
    # pyperplan's search_plan() breaks when asked for preferred operators (it looks up
    # heuristics.hFFHeuristic, which 2.1 does not export), so run its parse/ground/search steps here.
    task = pp._ground(pp._parse(args.domain, args.problem))
    search = pp.SEARCHES[args.search]
    if heuristic_class is None:
        solution = search(task)
    elif preferred:
        solution = search(task, heuristic_class(task), True)
    else:
        solution = search(task, heuristic_class(task))
    if solution is None:
        return UnsolvableError.exit_code
    with open(args.plan, "w", encoding="utf-8") as fh:
        fh.writelines(op.name + "\n" for op in solution)
    return 0


if __name__ == "__main__":
    sys.exit(main())
