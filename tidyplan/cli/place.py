"""Put objects into the containers of an arrangement, which stay as they are (YAML or JSON out).

ARR.yaml ({container: [objects]}) reveals the user (its pairs are probe ratings) and fixes the
containers; each listed object goes where its predicted ratings with a container's objects are
highest on average (an empty container takes objects that no occupied one wants). Output:
{object: container} for the listed objects (`--all`: for ARR's objects too).
Objects nobody rated (or, with no --model, every object) are placed by the mixture of hierarchy
experts (--experts): from the arrangement's own probes, the objects' similarity in the experts'
hierarchies, and what the container names say they hold. An object no expert knows comes out as
null, its reason on stderr, and the exit code is 4.
"""

from __future__ import annotations


def configure(parser) -> None:
    parser.add_argument("--model", metavar="MODEL", help="a model written by `tidyplan fit` (optional: without "
                                                        "it the experts place every object)")
    parser.add_argument("--arrangement", required=True, metavar="ARR.yaml", help="the fixed containers")
    parser.add_argument("--objects", required=True, metavar="a,b,...", help="objects to place, comma-separated")
    parser.add_argument("--experts", default="household", metavar="E[,E...]",
                        help="experts for objects nobody rated: expert sets (household, groceries, toys), "
                             "names (wordnet, grocer-a, ...), yaml:PATH or google:PATH (a taxonomy file "
                             "in Google's format); 'none' for no experts (default: household)")
    parser.add_argument("--explain", action="store_true", help="print how each object was placed to stderr")
    parser.add_argument("--json", action="store_true", help="JSON instead of YAML")
    parser.add_argument("--all", action="store_true", help="also list the arrangement's own objects")
    parser.add_argument("-o", "--out", metavar="OUT", help="write here instead of stdout")


def run(args) -> int:
    import sys

    from tidyplan.cli.arrange import check_known, split_objects, write_assignment
    from tidyplan.errors import InputError, UnknownObjectError
    from tidyplan.preferences import PreferenceModel, probes_from_arrangement, read_arrangement
    from tidyplan.preferences.grouping import place

    model = PreferenceModel.load(args.model) if args.model else None
    arrangement = read_arrangement(args.arrangement)
    if not arrangement:
        raise InputError("the arrangement has no containers", path=args.arrangement)
    objects = split_objects(args.objects)
    if not objects:
        raise InputError("--objects lists no object to place")
    out = {o: c for c, objs in arrangement.items() for o in objs} if args.all else {}
    specs = [s.strip() for s in args.experts.split(",") if s.strip()]
    if specs == ["none"]:
        if model is None:
            raise InputError("with --experts none a --model is needed")
        check_known(model, objects, args.arrangement)
        rating = model.rating_function(probes_from_arrangement(arrangement))
        placed = place(objects, arrangement, rating)
        out.update({o: placed[o] for o in objects})
        write_assignment(out, args.out, as_json=args.json)
        return 0
    from tidyplan.preferences.experts.placement import place_objects
    from tidyplan.preferences.experts.registry import resolve_experts

    experts = resolve_experts(specs)
    if not experts:
        raise InputError(f"no usable expert in --experts {args.experts!r} (WordNet not installed?)")
    placement = place_objects(arrangement, objects, experts, model)
    out.update(placement.assignment)
    write_assignment(out, args.out, as_json=args.json)
    if args.explain:
        for o in objects:
            best = sorted(placement.scores[o].items(), key=lambda kv: -kv[1])[:3]
            print(f"{o}: {placement.assignment[o]} ({placement.how[o]}; "
                  + ", ".join(f"{c} {v:.2f}" for c, v in best) + ")", file=sys.stderr)
    unplaced = [o for o in objects if placement.assignment[o] is None]
    for o in unplaced:
        print(f"tidyplan place: cannot place {o!r}: {placement.how[o]}", file=sys.stderr)
    return UnknownObjectError.exit_code if unplaced else 0
