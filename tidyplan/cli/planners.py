"""List the planners tidyplan knows, whether each can run here, and the parameters each takes."""

from __future__ import annotations

import argparse


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--installed", action="store_true", help="list only planners that can run here")
    parser.add_argument("--json", action="store_true",
                        help="print a JSON list of {name, installed, missing, default, optimal, description, params}")


def run(args: argparse.Namespace) -> int:
    from tidyplan.planning.planners import DEFAULT_PLANNER, PLANNERS

    if args.json:
        import json

        rows = []
        for name, planner in PLANNERS.items():
            missing = planner.missing()
            if args.installed and missing:
                continue
            rows.append({"name": name, "installed": not missing, "missing": missing, "default": name == DEFAULT_PLANNER,
                         "optimal": planner.optimal, "description": planner.description,
                         "params": {p: text for p, text in planner.params}})
        print(json.dumps(rows, indent=2))
        return 0
    for name, planner in PLANNERS.items():
        missing = planner.missing()
        if args.installed and missing:
            continue
        mark = "installed" if not missing else "not installed"
        default = " (default)" if name == DEFAULT_PLANNER else ""
        print(f"{name}{default}: {mark}{' (optimal)' if planner.optimal else ''}")
        print(f"    {planner.description}")
        if missing:
            print(f"    missing: {missing}")
        for param, text in planner.params:
            print(f"    --param {param}=...  {text}")
    print("cmd:PROGRAM {domain} {problem} {plan}: installed\n    any external planner that writes an IPC "
          "plan file; run without a shell")
    print("up:ENGINE: any other unified-planning engine by its name")
    return 0
