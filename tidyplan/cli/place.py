"""Put objects into the containers of an arrangement, which stay as they are (YAML or JSON out).

ARR.yaml ({container: [objects]}) reveals the user (its pairs are probe ratings) and fixes the
containers; each listed object goes where its predicted ratings with a container's objects are
highest on average (an empty container takes objects that no occupied one wants). Output:
{object: container} for the listed objects (`--all`: for ARR's objects too). Objects that nobody
rated cannot be placed by the collaborative model alone.
"""

from __future__ import annotations


def configure(parser) -> None:
    parser.add_argument("--model", required=True, metavar="MODEL", help="a model written by `tidyplan fit`")
    parser.add_argument("--arrangement", required=True, metavar="ARR.yaml", help="the fixed containers")
    parser.add_argument("--objects", required=True, metavar="a,b,...", help="objects to place, comma-separated")
    parser.add_argument("--json", action="store_true", help="JSON instead of YAML")
    parser.add_argument("--all", action="store_true", help="also list the arrangement's own objects")
    parser.add_argument("-o", "--out", metavar="OUT", help="write here instead of stdout")


def run(args) -> int:
    from tidyplan.cli.arrange import check_known, split_objects, write_assignment
    from tidyplan.errors import InputError
    from tidyplan.preferences import PreferenceModel, probes_from_arrangement, read_arrangement
    from tidyplan.preferences.grouping import place

    model = PreferenceModel.load(args.model)
    arrangement = read_arrangement(args.arrangement)
    if not arrangement:
        raise InputError("the arrangement has no containers", path=args.arrangement)
    objects = split_objects(args.objects)
    if not objects:
        raise InputError("--objects lists no object to place")
    check_known(model, objects, args.arrangement)
    rating = model.rating_function(probes_from_arrangement(arrangement))
    placed = place(objects, arrangement, rating)
    out = {o: c for c, objs in arrangement.items() for o in objs} if args.all else {}
    out.update({o: placed[o] for o in objects})
    write_assignment(out, args.out, as_json=args.json)
    return 0
