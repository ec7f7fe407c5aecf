"""Ask a new user the P most informative pairs (the paper's k-means probing over the model's pair
factors), fit her from the answers, and write her predicted ratings and arrangement.

Three ways to answer: at the terminal (the default; y = same container, m = maybe, n = apart,
s = skip, q = stop asking), `--questions FILE.csv` writes the pairs to fill in (object_a,object_b,rating
with the rating empty), and `--answers FILE.csv` reads them back (answers on pairs not asked are used
too; empty ratings are skipped). The user's bias and factors are solved with the pair model fixed
(the paper's new-user equation). Output: `--ratings OUT.csv` (every pair of the objects, rating in
[0, 1]) and/or `--arrangement OUT.yaml` (spectral clustering of the objects into at most C containers);
with neither, the arrangement is printed. `--round` writes each predicted rating as a class 0 / 0.5 / 1.

A model fitted with `tidyplan fit --tuned` (our engine) solves the user with its tuned user ridge, and
`--round` classifies by its cut-offs learned for the probe count nearest to the number of answers used
(the smaller on a tie); the paper's model rounds to the nearest class.
"""

from __future__ import annotations

import argparse
import sys

from tidyplan.cli.options import object_list, objects_option

OUTPUTS = frozenset({"questions", "ratings", "arrangement"})  # argument destinations this verb writes

ANSWERS = {"y": 1.0, "yes": 1.0, "1": 1.0, "m": 0.5, "maybe": 0.5, "0.5": 0.5, "n": 0.0, "no": 0.0, "0": 0.0}


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--model", required=True, metavar="MODEL.json", help="a model written by `tidyplan fit`")
    parser.add_argument("-P", "--probes", type=int, default=10, help="pairs to ask (default: 10)")
    parser.add_argument("--strategy", default="active", choices=("active", "random"),
                        help="active: the paper's k-means probing (default); random: CF-rand")
    objects_option(parser, "the user's objects (default: every object the model knows); pairs are asked among them")
    parser.add_argument("--seed", type=int, default=0, help="seeds the clustering and the draws (default: 0)")
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--questions", metavar="FILE.csv", help="write the pairs to ask to FILE.csv and stop")
    mode.add_argument("--answers", metavar="FILE.csv", help="read the answers (object_a,object_b,rating) from FILE.csv")
    parser.add_argument("--ratings", metavar="OUT.csv", help="write the predicted ratings of every pair here")
    parser.add_argument("--round", action="store_true",
                        help="--ratings: each predicted rating as a class 0 / 0.5 / 1 (the nearest for the paper's "
                             "model, by the cut-offs for the number of answers for a tuned model)")
    parser.add_argument("--arrangement", metavar="OUT.yaml", help="write the predicted arrangement here")
    parser.add_argument("--containers", type=int, default=4, metavar="C", help="at most C containers (default: 4)")


def _prompt(text: str) -> str:
    # The prompt goes to stderr, so that stdout carries only the result (the arrangement).
    sys.stderr.write(text)
    sys.stderr.flush()
    line = sys.stdin.readline()
    if not line:
        raise EOFError
    return line


def read_answers(path: str) -> dict:
    """{pair: rating} from object_a,object_b,rating rows; rows with the rating left empty are skipped.
    InputError names the file and line of a row it cannot read."""
    from tidyplan.errors import InputError
    from tidyplan.preferences import pair_key
    from tidyplan.preferences.ratings import parse_rating

    from tidyplan.inputs import csv_rows, read_text

    answers = {}
    for n, row in csv_rows(read_text(path, what="answers CSV"), path=path):  # the input boundary
        cells = [c.strip() for c in row]
        if not any(cells) or (n == 1 and cells[:2] == ["object_a", "object_b"]):
            continue
        if len(cells) < 2 or not cells[0] or not cells[1]:
            raise InputError(f"expected object_a,object_b,rating, got {row}", path=path, line=n)
        if len(cells) < 3 or not cells[2]:
            continue  # not answered (yet)
        try:
            answers[pair_key(cells[0], cells[1])] = parse_rating(cells[2])
        except InputError as exc:
            raise InputError(str(exc), path=path, line=n) from None
    return answers


def ask(pairs, read=_prompt, write=None) -> dict:
    """Ask each pair at the terminal; {pair: rating}. 's' skips a pair, 'q' (or end of input) stops."""
    write = write or (lambda text: print(text, file=sys.stderr, flush=True))
    answers = {}
    write(f"{len(pairs)} questions: would you keep the two in the same container? "
          "y = yes, m = maybe, n = no, s = skip, q = stop")
    for i, (a, b) in enumerate(pairs, 1):
        while True:
            try:
                reply = read(f"[{i}/{len(pairs)}] {a} + {b}? ").strip().lower()
            except EOFError:
                return answers
            if reply in ANSWERS:
                answers[(a, b)] = ANSWERS[reply]
                break
            if reply in ("s", "skip"):
                break
            if reply in ("q", "quit"):
                return answers
            write(f"  please answer y, m, n, s or q (not {reply!r})")
    return answers


def run(args: argparse.Namespace) -> int:
    import csv
    import io

    from tidyplan.atomic import atomic_write_text
    from tidyplan.cli.arrange import check_known, write_assignment
    from tidyplan.errors import InputError
    from tidyplan.preferences import PreferenceModel, pair_key
    from tidyplan.preferences.grouping import arrange
    from tidyplan.preferences.probing import PROBING
    from tidyplan.preferences.tuned import rating_classes

    model = PreferenceModel.load(args.model)
    if args.probes < 1:
        raise InputError(f"-P/--probes must be at least 1, got {args.probes}")
    objects = object_list(args.objects, placed=model.objects_, source="the model") or sorted(model.objects_)
    check_known(model, objects, args.model)
    wanted = set(objects)
    candidates = [p for p in model.pairs_ if p[0] in wanted and p[1] in wanted]
    if not candidates:
        raise InputError("nobody rated any pair of these objects; there is nothing to ask")
    pairs = PROBING[args.strategy](model, args.probes, candidates, seed=args.seed)

    if args.questions:
        buf = io.StringIO()
        writer = csv.writer(buf, lineterminator="\n")
        writer.writerow(("object_a", "object_b", "rating"))
        writer.writerows((a, b, "") for a, b in pairs)
        atomic_write_text(args.questions, buf.getvalue())
        print(f"wrote {len(pairs)} questions to {args.questions}; fill in the ratings (yes / maybe / no or 1 / 0.5 / 0) "
              f"and run again with --answers {args.questions}", file=sys.stderr)
        return 0
    if args.answers:
        answers = read_answers(args.answers)
    else:
        answers = ask(pairs)
    known, unknown = model.split_known(answers)
    if unknown:
        print(f"tidyplan probe: warning: {len(unknown)} answer(s) on pairs nobody rated are not used", file=sys.stderr)
    if not known:
        raise InputError("no answer on a pair the model knows; nothing to fit the user from",
                         path=args.answers)
    rating = model.rating_function(known, prior_for_unrated=True)
    kind = ("the tuned engine: user ridge " f"{model.user_reg_:g}" if model.engine_kind == "tuned"
            else "the paper's new-user equation")
    print(f"tidyplan probe: fitted the user from {len(known)} answers ({kind})", file=sys.stderr)

    if args.ratings:
        all_pairs = sorted({pair_key(a, b) for i, a in enumerate(objects) for b in objects[i + 1:]})
        buf = io.StringIO()
        writer = csv.writer(buf, lineterminator="\n")
        writer.writerow(("object_a", "object_b", "rating", "source"))
        values = [rating(a, b) for a, b in all_pairs]
        if args.round:
            values = rating_classes(model, values, len(known))
            used = model.cutoffs_for(len(known)) if model.engine_kind == "tuned" else None
            if used is not None:
                print(f"tidyplan probe: classes by the tuned model's cut-offs for P={used[0]} "
                      f"({' / '.join(f'{c:g}' for c in used[1])})", file=sys.stderr)
        for (a, b), v in zip(all_pairs, values):
            source = "answer" if (a, b) in known else "predicted"
            v = known[(a, b)] if source == "answer" else v
            writer.writerow((a, b, f"{v:g}" if args.round else f"{v:.6f}", source))
        atomic_write_text(args.ratings, buf.getvalue())
    if args.arrangement or not args.ratings:
        if args.containers < 1:
            raise InputError(f"--containers must be at least 1, got {args.containers}")
        groups = arrange(objects, rating, max_containers=args.containers, seed=args.seed)
        assignment = {o: f"container_{i}" for i, g in enumerate(groups, 1) for o in g}
        write_assignment({o: assignment[o] for o in objects}, args.arrangement)
    return 0
