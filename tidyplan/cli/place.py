"""Put objects into the containers of an arrangement, which stay as they are (YAML or JSON out).

ARR.yaml ({container: [objects]}) reveals the user (its pairs are probe ratings) and fixes the
containers; each listed object goes where its predicted ratings with a container's objects are
highest on average (under --method paper or mixture, an empty container takes objects that no
occupied one wants; the learned method compares objects with an empty container's name). Output:
{object: container} for the listed objects (`--all`: for ARR's objects too).
By default (--method learned) every container is scored by each expert (a sentence embedding,
WordNet, our hierarchies: their similarity to the container's objects and to its name), by the
collaborative --model where it knows the pairs, and by how full it is; how much each counts is
fitted on ARR itself (each placed object left out in turn and predicted from the rest), so a home
whose placements follow names, or categories, or sheer container size is read as such. Each object
gets a confidence (the probability of its container); --min-confidence X leaves the ones below X
unplaced (null, reason on stderr, exit 4). --method paper is the paper's mixture of experts exactly.
"""

from __future__ import annotations

from tidyplan.cli.options import object_list, objects_option


def configure(parser) -> None:
    parser.add_argument("--model", metavar="MODEL", help="a model written by `tidyplan fit` (optional: without "
                                                        "it the experts place every object)")
    parser.add_argument("--arrangement", required=True, metavar="ARR.yaml", help="the fixed containers")
    objects_option(parser, "objects to place", required=True)
    parser.add_argument("--experts", default="household", metavar="E[,E...]",
                        help="experts for objects nobody rated: expert sets (household, groceries, toys), "
                             "names (wordnet, grocer-a, ..., crowd: what Housekeep's crowd calls a tidy "
                             "place, by container name; the household set includes it), yaml:PATH or "
                             "google:PATH (a taxonomy file in Google's format), -NAME to leave one out of a "
                             "set (household,-crowd; household,-household: without our tree); 'none' for no "
                             "experts (default: household)")
    parser.add_argument("--method", default="learned", choices=["learned", "paper", "mixture"],
                        help="learned (default): expert votes weighted as fitted on ARR; paper: the paper's "
                             "mixture of experts exactly; mixture: the paper's mixture with our earlier tuning")
    parser.add_argument("--min-confidence", type=float, default=0.0, metavar="X",
                        help="leave objects placed with confidence below X (0..1) unplaced (null, exit 4)")
    parser.add_argument("--explain", action="store_true",
                        help="print to stderr how each object was placed: each expert's vote and weight")
    parser.add_argument("--json", action="store_true", help="JSON instead of YAML")
    parser.add_argument("--details", action="store_true",
                        help="per object {container, confidence, source, how, scores} instead of "
                             "{object: container}")
    parser.add_argument("--all", action="store_true", help="also list the arrangement's own objects")
    parser.add_argument("-o", "--out", metavar="OUT", help="write here instead of stdout")


def run(args) -> int:
    import sys

    from tidyplan.cli.arrange import check_known, write_assignment
    from tidyplan.errors import InputError, UnknownObjectError
    from tidyplan.preferences import PreferenceModel, read_arrangement

    model = PreferenceModel.load(args.model) if args.model is not None else None
    arrangement = read_arrangement(args.arrangement)
    if not arrangement:
        raise InputError("the arrangement has no containers", path=args.arrangement)
    objects = object_list(args.objects, placed=[o for objs in arrangement.values() for o in objs])
    if not objects:
        raise InputError("--objects lists no object to place")
    out = {o: c for c, objs in arrangement.items() for o in objs} if args.all else {}
    if not 0.0 <= args.min_confidence <= 1.0:
        raise InputError(f"--min-confidence must be within 0..1, got {args.min_confidence}")
    from tidyplan.preferences.experts.placement import place_objects
    from tidyplan.preferences.experts.registry import resolve_voters, split_specs

    specs = split_specs(args.experts)

    if specs == ["none"]:
        if model is None:
            raise InputError("with --experts none a --model is needed")
        check_known(model, objects, args.arrangement)
        experts, voters = [], []
    else:
        experts, voters = resolve_voters(specs, named=f"--experts {args.experts!r}")
        if not experts and args.method != "learned":
            raise InputError(f"--method {args.method} needs an expert of objects: {args.experts!r} names only "
                             "container voters, which only the learned method hears")
    placement = place_objects(arrangement, objects, experts, model, method=args.method,
                              min_confidence=args.min_confidence, container_voters=voters)
    out.update(placement.assignment)
    if args.details:
        out = {o: details(placement, o) if o in placement.assignment else
               {"container": c, "confidence": 1.0, "source": "arrangement", "how": "already placed", "scores": {}}
               for o, c in out.items()}
    write_assignment(out, args.out, as_json=args.json)
    if args.explain:
        for o in objects:
            print(explain(placement, o), file=sys.stderr)
    unplaced = [o for o in objects if placement.assignment[o] is None]
    for o in unplaced:
        print(f"tidyplan place: cannot place {o!r}: {placement.how[o]}", file=sys.stderr)
    return UnknownObjectError.exit_code if unplaced else 0


def details(placement, o: str) -> dict:
    """One object's placement as plain data: container, confidence, source, how, scores."""
    conf = placement.confidence.get(o)
    return {"container": placement.assignment[o], "confidence": None if conf is None else round(conf, 4),
            "source": placement.source.get(o, "experts"), "how": placement.how[o],
            "scores": {c: round(v, 4) for c, v in sorted(placement.scores[o].items(), key=lambda kv: -kv[1])
                       if v == v}}


def temperature_words(placement, t: float) -> str:
    """In words, which temperature `t` (an object's votes were divided by it; `Placement.temperatures`) is:
    the one fitted to the home's examples, the home's own, or the one of a home of few examples."""
    from tidyplan.preferences.experts.choice import MIN_SHARE_EXAMPLES

    if abs(t - placement.temperature) > 1e-12:
        return "the temperature fitted to this home's examples, as a guess from container sizes alone keeps it"
    if placement.examples >= MIN_SHARE_EXAMPLES:
        return "this home's temperature"
    return (f"the temperature of a home of fewer than {MIN_SHARE_EXAMPLES} leave-one-out examples where no "
            "container voter speaks")


def explain(placement, o: str) -> str:
    """Lines saying where `o` went, with what confidence, and each voter's weight and votes."""
    from tidyplan.preferences.experts.choice import FROM_PRIOR, MIN_SHARE_EXAMPLES

    conf = placement.confidence.get(o)
    head = f"{o}: {placement.assignment[o]}" + (f" (confidence {conf:.2f})" if conf is not None else "")
    lines = [head + f"; {placement.how[o]}"]
    best = sorted(placement.scores[o].items(), key=lambda kv: -kv[1])[:4]
    t = placement.temperatures.get(o, 1.0)
    if best:
        lines.append("  scores: " + ", ".join(f"{c} {v:.2f}" for c, v in best)
                     + (f" (the votes below divided by {t:.2f}, {temperature_words(placement, t)})"
                        if placement.votes.get(o) and t != 1.0 else ""))
    if placement.votes.get(o) and placement.starts.get(FROM_PRIOR, 1.0) < 0.995:
        n = placement.examples
        equal = n < MIN_SHARE_EXAMPLES
        why = ("no container holds an object yet" if placement.placed == 0 else
               f"the placed objects give {n} leave-one-out example{'' if n == 1 else 's'}, too few to weigh them "
               "by: a container of one object gives none")
        how = f"in equal shares ({why})" if equal else "by how well each predicts this home's placed objects"
        # with no example at all, nothing was fitted to the home
        label = {FROM_PRIOR: "the prior"} if n == 0 else {}
        lines.append(f"  weights averaged {how}: "
                     + ", ".join(f"{a:.0%} {label.get(start, start)}" for start, a in
                                 sorted(placement.starts.items(), key=lambda kv: -kv[1])))
    for voter, v in placement.votes.get(o, {}).items():
        if voter != "size" and not v.get("knows", True):
            lines.append(f"  {voter}: does not know it")
            continue
        weights = ", ".join(f"{k} {w:+.2f}" for k, w in v["weights"].items())
        top = sorted(v["votes"].items(), key=lambda kv: -kv[1])[:3]
        lines.append(f"  {voter} (weights {weights}): " + ", ".join(f"{c} {s:+.2f}" for c, s in top))
    return "\n".join(lines)
