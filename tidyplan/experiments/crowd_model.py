"""Fit the crowd receptacle model shipped in tidyplan/preferences/experts/data/crowd_receptacles.json.

python -m tidyplan.experiments.crowd_model [--out PATH] [--annotations CSV]

Development data only: Housekeep's *train* objects (Kant et al., ECCV 2022, MIT licence), room by room.
For every receptacle name, one L2-regularised logistic regression (scikit-learn, C = `C`) over the
objects' name embeddings and the room's receptacle names (`CONTEXT_SCALE` for each the room has: its
kind of room, without its name): label 1 where >= 6 of 10 annotators call that receptacle of that room a
tidy place for the object, 0 for the room's other receptacles (the rooms' examples pooled, so that a
"shelf" is a shelf in any room, a little different beside a bed). Each room's receptacles, every one the
file names for it (from any object's rows: names, not votes), are stored too: the voter speaks only in a
home one room holds. Housekeep's val objects' votes stay out, so `tidyplan evaluate housekeep-dev`
reports on objects the model never saw; its cross-validation refits the model per fold.
Annotations of your own in Housekeep's CSV format (split "train" = the objects to learn from) work too.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

# Chosen by cross-validation over Housekeep's train objects (random folds and folds of new kinds,
# whole rooms and small homes), never on val, averaged over the four with the crowd's weight
# (tidyplan.preferences.experts.crowd.WEIGHT) 1: without context, C 0.3 / 1 / 3 scored
# 0.786 / 0.785 / 0.780; with C 1, context scale 1 / 3 / 10 scored 0.792 / 0.793 / 0.792.
C = 1.0
CONTEXT_SCALE = 3.0


def examples(rooms) -> dict[str, tuple[list[str], list[frozenset], list[bool]]]:
    """{receptacle name: (objects, the room's receptacle names, tidy or not)} from RoomScenarios' seen
    objects against their arrangement's receptacles (every receptacle the annotators call right for an
    object counts)."""
    from tidyplan.preferences.experts.crowd import receptacle_key

    out: dict[str, tuple[list[str], list[frozenset], list[bool]]] = {}
    for sc in rooms:
        right = sc.right_for_seen()
        context = frozenset(map(receptacle_key, sc.arrangement()))
        for o in sc.seen:
            for c in sc.arrangement():
                objs, contexts, labels = out.setdefault(receptacle_key(c), ([], [], []))
                objs.append(o)
                contexts.append(context)
                labels.append(c in right.get(o, ()))
    return out


def fit(annotations=None, rooms=None, c: float = C, context_scale: float = CONTEXT_SCALE, embeddings=None,
        receptacles=None):
    """The CrowdVoter fitted on the Housekeep rooms read from `annotations` (their train objects), or
    on `rooms` (RoomScenarios: cross-validation folds), with each room's `receptacles` {room: names}
    (default: as the file at `annotations`, or the development file, names them: `room_receptacles`;
    the voter speaks only in homes one of them holds). A receptacle whose examples are all one label gets that rate as
    a constant logit. Raises InputError when the annotations are not found."""
    from sklearn.linear_model import LogisticRegression

    from tidyplan.errors import InputError
    from tidyplan.preferences.experts.crowd import DIM, CrowdVoter, receptacle_key
    from tidyplan.preferences.experts.embedding import NameEmbeddings, default_cache, embedding_text
    from tidyplan.scenarios.housekeep import load_rooms, room_receptacles

    rooms = load_rooms(annotations) if rooms is None else rooms
    embeddings = embeddings or NameEmbeddings(default_cache())
    found = examples(rooms)
    if not found:
        raise InputError("no room has a train object with a receptacle >= 6 annotators call tidy: nothing "
                         "to learn from", path=None if annotations is None else str(annotations))
    width = DIM + len(found)
    named = room_receptacles(annotations) if receptacles is None else receptacles
    held = {sc.room: frozenset(map(receptacle_key, [*named.get(sc.room, ()), *sc.arrangement()])) for sc in rooms}
    voter = CrowdVoter({r: (np.zeros(width), 0.0) for r in sorted(found)}, tuple(sorted(found)), context_scale,
                       rooms=held, embeddings=embeddings)
    for r, (objs, contexts, labels) in sorted(found.items()):
        y = np.array(labels, dtype=bool)
        if y.all() or not y.any():
            rate = y.mean()
            voter.receptacles[r] = (np.zeros(width), float(np.log((rate + 0.01) / (1.01 - rate))))
            continue
        X = np.hstack([embeddings.vectors([embedding_text(o) for o in objs]).astype(np.float64),
                       np.stack([voter.context_vector(x) for x in contexts])])
        lr = LogisticRegression(C=c, max_iter=3000).fit(X, y)
        voter.receptacles[r] = (lr.coef_[0].astype(np.float64), float(lr.intercept_[0]))
    objects = sorted({o for sc in rooms for o in sc.seen})
    note = (f"fitted by tidyplan.experiments.crowd_model on {len(rooms)} Housekeep rooms' train objects "
            f"({len(objects)} objects; Kant et al., ECCV 2022, MIT licence); logistic regression C = {c}, "
            f"context scale {context_scale}")
    voter.note = note
    return voter


def main(argv=None) -> int:
    from tidyplan.errors import TidyplanError
    from tidyplan.preferences.experts.crowd import CROWD_FILE

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(CROWD_FILE), help="where to write the model (default: the shipped file)")
    parser.add_argument("--annotations", help="annotations CSV in Housekeep's format "
                                              "(default: $TIDYPLAN_HOUSEKEEP or shared/data)")
    args = parser.parse_args(argv)
    try:
        voter = fit(args.annotations)
        voter.save(args.out)
    except TidyplanError as exc:
        print(f"crowd_model: error: {exc}", file=sys.stderr)
        return exc.exit_code
    print(f"{len(voter.receptacles)} receptacles: {', '.join(voter.receptacles)}")
    print(f"wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
