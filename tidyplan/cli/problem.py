"""Write the PDDL problem that brings every object of an assignment onto its container (goals on(obj, shelf))."""

from __future__ import annotations

import argparse
import sys


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scene", required=True, help="SCENE.yaml: {robot, locations, objects: {object: location}}")
    parser.add_argument("--assignment", required=True,
                        help="ASSIGN.yaml: {object: container} (as `tidyplan arrange`/`place` write it)")
    parser.add_argument("-o", "--output", help="problem file to write (default: print it)")
    parser.add_argument("--domain", default="tidy",
                        help="tidy (default), tidy-capacity (respects the scene's capacities), or a domain file")
    parser.add_argument("--domain-out", help="also write a copy of the domain to this file")
    parser.add_argument("--name", default="tidy", help="the problem's name in the PDDL file")


def run(args: argparse.Namespace) -> int:
    from tidyplan.planning import Scene, build_problem, load_assignment, lower_bound

    scene = Scene.load(args.scene)
    assignment = load_assignment(args.assignment)
    problem = build_problem(scene, assignment, domain=args.domain, name=args.name)
    if args.output:
        problem.write(args.output, domain_out=args.domain_out)
        print(f"wrote {args.output}: {len(scene.all_objects)} objects, {len(assignment)} goals, "
              f"domain {problem.domain_path.name}; any plan needs at least {lower_bound(scene, assignment)} actions",
              file=sys.stderr)
    else:
        if args.domain_out:
            from tidyplan.atomic import atomic_write_text

            atomic_write_text(args.domain_out, problem.domain_path.read_text(encoding="utf-8"))
        sys.stdout.write(problem.pddl())
    return 0
