"""Extend a survey's ratings with expert-generated ratings for pairs nobody rated (the paper's R').

For each user, the mixture of experts predicts her rating of each pair that has no row yet (among the
survey's objects and --objects) from her own ratings; predictions are rounded to 0/0.5/1 and written
with the survey's ratings as a new CSV, ready for `tidyplan fit`.
"""

from __future__ import annotations

from tidyplan.cli.options import object_list, objects_option


def configure(parser) -> None:
    parser.add_argument("survey", metavar="SURVEY.csv", help="ratings user,object_a,object_b,rating")
    objects_option(parser, "new objects to add", several=False)
    parser.add_argument("--experts", default="household", metavar="E[,E...]",
                        help="expert sets or names (groceries, toys, household, wordnet, grocer-a, yaml:PATH, "
                             "google:PATH; default: household)")
    parser.add_argument("-o", "--out", required=True, metavar="OUT.csv", help="where to write the extended ratings")
    parser.add_argument("--quiet", action="store_true", help="no progress on stderr")


def run(args) -> int:
    import sys

    from tidyplan.errors import InputError
    from tidyplan.preferences import Ratings
    from tidyplan.preferences.experts.extend import extend_ratings
    from tidyplan.preferences.experts.registry import resolve_experts, split_specs

    ratings = Ratings.from_csv(args.survey)
    experts = resolve_experts(split_specs(args.experts))
    if not experts:
        raise InputError(f"no usable expert in --experts {args.experts!r} (WordNet not installed?)")
    new = object_list(args.objects, placed=ratings.objects, source="the survey")
    ext = extend_ratings(ratings, experts, new_objects=new, quiet=args.quiet)
    ext.ratings.to_csv(args.out)
    print(f"extend: {len(ratings.pairs)} -> {len(ext.ratings.pairs)} pairs, {ext.generated} ratings generated "
          f"({ext.abstained} user/pair cells left empty where every expert abstained); wrote {args.out}",
          file=sys.stderr)
    return 0
