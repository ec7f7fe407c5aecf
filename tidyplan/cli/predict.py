"""Predict a new user's ratings of pairs from her probe ratings (CSV in, CSV out).

PROBES.csv rows are object_a,object_b,rating (rating 0/0.5/1 or no/maybe/yes); PAIRS.csv rows are
object_a,object_b; a header line is optional in both. The user's bias and factors are solved exactly
with the model's pair biases and factors fixed (the paper's new-user equation). Output: CSV
object_a,object_b,rating with ratings in [0, 1]; with `--round`, the rating classes 0 / 0.5 / 1.

A model fitted with `tidyplan fit --tuned` (our engine) solves the user with its tuned user ridge, and
`--round` classifies by its cut-offs learned for the probe count nearest to the number of probes used
(the smaller on a tie); the paper's model rounds to the nearest class. `--json` names the engine kind
("paper" or "tuned") and, with `--round` on a tuned model, the cut-offs used.
"""

from __future__ import annotations

import sys


def configure(parser) -> None:
    parser.add_argument("model", metavar="MODEL", help="a model written by `tidyplan fit`")
    parser.add_argument("--probes", required=True, metavar="PROBES.csv", help="object_a,object_b,rating rows")
    parser.add_argument("--pairs", required=True, metavar="PAIRS.csv", help="object_a,object_b rows to predict")
    parser.add_argument("-o", "--out", metavar="OUT.csv", help="write here instead of stdout")
    parser.add_argument("--round", action="store_true",
                        help="each rating as a class 0 / 0.5 / 1: the nearest for the paper's model, by the "
                             "cut-offs for the number of probes for a tuned model (`fit --tuned`)")
    parser.add_argument("--json", action="store_true",
                        help="JSON instead of CSV: {engine_kind, probes_used, probes_unknown, ratings: "
                             "[{object_a, object_b, rating}]} (with --round on a tuned model also cutoffs)")


def run(args) -> int:
    import csv
    import io

    from tidyplan.atomic import atomic_write_text
    from tidyplan.errors import InputError
    from tidyplan.preferences import PreferenceModel, read_pairs_csv
    from tidyplan.preferences.tuned import rating_classes

    model = PreferenceModel.load(args.model)
    probes = read_pairs_csv(args.probes, with_rating=True)
    pairs = list(read_pairs_csv(args.pairs, with_rating=False))
    known, unknown = model.split_known(probes)
    if unknown:
        first = next(iter(unknown))
        print(f"tidyplan predict: warning: {len(unknown)} probe(s) on pairs nobody rated cannot inform the "
              f"model and are not used, e.g. {first}", file=sys.stderr)
    if not known:
        raise InputError("none of the probes is on a pair the model knows", path=args.probes)
    values = model.predict_new_user(known, pairs)
    cutoffs = None
    if args.round:
        values = rating_classes(model, values, len(known))
        used = model.cutoffs_for(len(known)) if model.engine_kind == "tuned" else None
        if used is not None:
            cutoffs = {"probes": used[0], "cutoffs": list(used[1])}
            print(f"tidyplan predict: classes by the tuned model's cut-offs for P={used[0]} "
                  f"({' / '.join(f'{c:g}' for c in used[1])}; {len(known)} probes used)", file=sys.stderr)
    if args.json:
        import json

        rows = [{"object_a": a, "object_b": b, "rating": (float(v) if args.round else round(float(v), 6))}
                for (a, b), v in zip(pairs, values)]
        doc = {"engine_kind": model.engine_kind, "probes_used": len(known), "probes_unknown": len(unknown),
               **({"cutoffs": cutoffs} if cutoffs else {}), "ratings": rows}
        text = json.dumps(doc, indent=2) + "\n"
        if args.out:
            atomic_write_text(args.out, text)
        else:
            sys.stdout.write(text)
        return 0
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(("object_a", "object_b", "rating"))
    for (a, b), v in zip(pairs, values):
        writer.writerow((a, b, f"{v:g}" if args.round else f"{v:.6f}"))
    if args.out:
        atomic_write_text(args.out, buf.getvalue())
    else:
        sys.stdout.write(buf.getvalue())
    return 0
