"""Solve a PDDL problem with a planner chosen by name, validate the plan, and print it as (action arg ...)."""

from __future__ import annotations

import argparse
import sys

from tidyplan.cli.options import real


def _param(text: str) -> tuple[str, str]:
    if "=" not in text:
        raise argparse.ArgumentTypeError(f"expected KEY=VALUE, not {text!r}")
    key, value = text.split("=", 1)
    return key.strip(), value


def configure(parser: argparse.ArgumentParser) -> None:
    from tidyplan.planning.planners import DEFAULT_PLANNER
    from tidyplan.planning.solve import DEFAULT_TIMEOUT

    parser.add_argument("domain", help="domain file, or a shipped domain name (tidy, tidy-capacity)")
    parser.add_argument("problem", help="problem file")
    parser.add_argument("--planner", default=DEFAULT_PLANNER,
                        help=f"a name from `tidyplan planners` (default {DEFAULT_PLANNER}), "
                             "'cmd:PROGRAM {domain} {problem} {plan}', or 'up:ENGINE'")
    parser.add_argument("--param", action="append", type=_param, default=[], metavar="KEY=VALUE",
                        help="planner parameter, e.g. search=astar heuristic=hff (repeatable)")
    parser.add_argument("--timeout", type=real(0.0, 86400.0, low_open=True), default=DEFAULT_TIMEOUT,
                        help=f"seconds (0 < t <= 86400) before the planner's process group is killed (default {DEFAULT_TIMEOUT:g})")
    parser.add_argument("-o", "--output", help="also write the plan to this file")
    parser.add_argument("--object-names", action="store_true",
                        help="print object names as in the scene (\"olive oil\") instead of PDDL names")
    parser.add_argument("--json", action="store_true",
                        help="print {planner, seconds, length, validated, actions: [{action, args, names}]} as JSON")


def run(args: argparse.Namespace) -> int:
    from tidyplan.atomic import atomic_write_text
    from tidyplan.planning import solve

    plan = solve(args.domain, args.problem, planner=args.planner, timeout=args.timeout, params=dict(args.param))
    text = plan.pddl()
    if args.output:
        atomic_write_text(args.output, text)
    if args.json:
        import json

        steps = [{"action": a, "args": list(pddl_args), "names": list(names)}
                 for (a, pddl_args), (_, names) in zip(plan.actions, plan.steps())]
        print(json.dumps({"planner": plan.planner, "seconds": round(plan.seconds, 3), "length": len(plan),
                          "validated": True, "actions": steps}, indent=2))
        return 0
    if args.object_names:
        for name, objs in plan.steps():
            # quoted when it has a space or anything unprintable, so a name can never pass as a plan step
            print(" ".join([name] + [o if o.isprintable() and " " not in o else repr(o) for o in objs]))
    else:
        sys.stdout.write(text)
    print(f"; {len(plan)} actions from planner {plan.planner} in {plan.seconds:.2f} s, validated", file=sys.stderr)
    return 0
