"""A whole new arrangement for the user an arrangement file reveals: objects into at most C containers.

ARR.yaml ({container: [objects]}) is how the user keeps some things; its pairs become probe ratings
(1 same container, 0 different), the model predicts the other pairs, and spectral clustering with
the eigengap heuristic groups ARR's objects plus --objects into at most C containers (default: as
many as ARR has). Output: YAML {object: container}; groups keep the name of the ARR container they
overlap most. A pair of known objects that nobody rated together gets the model's prior for the user
(noted on stderr); an object nobody rated at all is an error (exit 4).
"""

from __future__ import annotations

from tidyplan.cli.options import object_list, objects_option, seed, whole


def configure(parser) -> None:
    parser.add_argument("model", metavar="MODEL", help="a model written by `tidyplan fit`")
    parser.add_argument("--arrangement", required=True, metavar="ARR.yaml", help="the user's arrangement")
    objects_option(parser, "further objects to arrange", several=False)
    parser.add_argument("--containers", type=whole(1), metavar="C", help="at most this many containers (default: ARR's)")
    parser.add_argument("--seed", type=seed, default=0, help="k-means seed (default 0)")
    parser.add_argument("-o", "--out", metavar="OUT.yaml", help="write here instead of stdout")


def check_known(model, objects, arrangement_path: str) -> None:
    """UnknownObjectError naming the objects that occur in no rated pair of the model."""
    from tidyplan.errors import UnknownObjectError

    known = set(model.objects_)
    unknown = [o for o in objects if o not in known]
    if unknown:
        raise UnknownObjectError(f"nobody rated {', '.join(repr(o) for o in unknown)}; the model cannot place "
                                 f"{'it' if len(unknown) == 1 else 'them'} (objects it knows: "
                                 f"{', '.join(sorted(known)[:8])}{', ...' if len(known) > 8 else ''})")


def write_assignment(assignment: dict, out: str | None, as_json: bool = False) -> None:
    """Write {object: container} as YAML (or JSON) to `out`, or stdout."""
    import json
    import sys

    import yaml

    from tidyplan.atomic import atomic_write_text

    text = (json.dumps(assignment, indent=2, ensure_ascii=False) + "\n" if as_json
            else yaml.safe_dump(assignment, sort_keys=False, allow_unicode=True, default_flow_style=False))
    if out:
        atomic_write_text(out, text)
    else:
        sys.stdout.write(text)


def run(args) -> int:
    import sys

    from tidyplan.errors import InputError
    from tidyplan.preferences import PreferenceModel, probes_from_arrangement, read_arrangement
    from tidyplan.preferences.grouping import arrange, assignment_from_groups

    model = PreferenceModel.load(args.model)
    arrangement = read_arrangement(args.arrangement)
    shown = [o for objs in arrangement.values() for o in objs]
    objects = shown + [o for o in object_list(args.objects, placed=shown) if o not in shown]
    if not objects:
        raise InputError("no objects to arrange (the arrangement is empty and --objects lists none)")
    containers = args.containers if args.containers is not None else len(arrangement)
    if containers < 1:
        raise InputError(f"--containers must be at least 1, got {containers}")
    check_known(model, objects, args.arrangement)
    rating = model.rating_function(probes_from_arrangement(arrangement), prior_for_unrated=True)
    groups = arrange(objects, rating, max_containers=containers, seed=args.seed)
    if rating.unrated:
        example = sorted(rating.unrated)[0]
        print(f"tidyplan arrange: note: {len(rating.unrated)} pair(s) of known objects were never rated together "
              f"(e.g. {example}); they get the model's prior rating for this user", file=sys.stderr)
    assignment = assignment_from_groups(groups, names=list(arrangement), previous=arrangement)
    write_assignment({o: assignment[o] for o in objects}, args.out)
    return 0
