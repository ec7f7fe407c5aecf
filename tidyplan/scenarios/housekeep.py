"""Placement scenarios built from crowd annotations in Housekeep's format (real people's votes)."""

from __future__ import annotations

import csv
import io
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

from tidyplan.errors import InputError
from tidyplan.inputs import read_text

# Housekeep's own rule: a receptacle is correct for an object when >= 6 of its 10 annotators called it tidy.
MIN_VOTES = 6
COLUMNS = ("room", "receptacle", "object", "split", "tidy_votes")
ENV = "TIDYPLAN_HOUSEKEEP"


@dataclass(frozen=True)
class RoomScenario:
    """One room as a person's home gives it: the `seen` objects already placed {object: receptacle}
    (each in its most-voted correct receptacle), and the `new` objects with every receptacle of the
    arrangement the annotators call correct for them {object: (receptacles...)}."""

    room: str
    seen: dict[str, str]
    new: dict[str, tuple[str, ...]]
    seen_right: dict[str, tuple[str, ...]] = None  # every correct receptacle of each seen object

    def arrangement(self) -> dict[str, list[str]]:
        """{receptacle: [objects]} of the seen objects; only receptacles that hold one are containers."""
        arr: dict[str, list[str]] = {}
        for o, r in sorted(self.seen.items()):
            arr.setdefault(r, []).append(o)
        return dict(sorted(arr.items()))

    def right_for_seen(self) -> dict[str, tuple[str, ...]]:
        """{seen object: every receptacle of the arrangement the annotators call correct for it}."""
        arr = self.arrangement()
        right = self.seen_right or {o: (r,) for o, r in self.seen.items()}
        return {o: tuple(r for r in rs if r in arr) for o, rs in right.items()}


def default_path() -> Path | None:
    """The development file: $TIDYPLAN_HOUSEKEEP, else `shared/data/housekeep-dev/annotations.csv`
    beside the source checkout (where the team and CI keep it); None when neither exists."""
    from tidyplan.devdata import dev_file

    return dev_file(ENV, "housekeep-dev", "annotations.csv")


def read_votes(path) -> tuple[dict, dict[str, str]]:
    """{(room, object): {receptacle: (tidy votes, mean tidy rank)}} and each object's split, from a
    CSV with the columns room, receptacle, object, split, tidy_votes[, mean_tidy_rank].

    Raises InputError naming the file and line for a missing column or a vote that is not a count.
    """
    path = str(path)
    votes: dict[tuple[str, str], dict[str, tuple[int, float]]] = defaultdict(dict)
    splits: dict[str, str] = {}
    try:
        with io.StringIO(read_text(path, what="votes CSV"), newline=None) as f:  # the input boundary: bounded
            reader = csv.DictReader(f)
            missing = [c for c in COLUMNS if c not in (reader.fieldnames or [])]
            if missing:
                raise InputError(f"missing column(s) {', '.join(missing)}; expected {', '.join(COLUMNS)}", path=path,
                                 line=1)
            for row in reader:
                line = reader.line_num
                room, rec, obj = (row["room"] or "").strip(), (row["receptacle"] or "").strip(), \
                    (row["object"] or "").strip()
                if not (room and rec and obj):
                    raise InputError("empty room, receptacle or object", path=path, line=line)
                try:
                    n = int(row["tidy_votes"])
                    rank = float(row.get("mean_tidy_rank") or "inf")
                except (TypeError, ValueError):  # TypeError: a short row has no such field
                    raise InputError(f"tidy_votes {row['tidy_votes']!r} or mean_tidy_rank "
                                     f"{row.get('mean_tidy_rank')!r} is not a number", path=path, line=line) from None
                if n < 0:
                    raise InputError(f"tidy_votes {n} is negative", path=path, line=line)
                split = (row["split"] or "").strip()
                if rank != rank:
                    raise InputError("mean_tidy_rank is NaN", path=path, line=line)
                if splits.setdefault(obj, split) != split:
                    raise InputError(f"object {obj!r} is in splits {splits[obj]!r} and {split!r}", path=path, line=line)
                votes[(room, obj)][rec] = (n, rank)
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError(f"cannot read: {e}", path=path) from None
    return dict(votes), splits


def annotations_path(path=None):
    """`path`, or the development file when it is None; InputError when there is neither."""
    if path is None:
        path = default_path()
        if path is None:
            raise InputError(f"no Housekeep annotations found: set ${ENV} to the annotations CSV")
    return path


def room_receptacles(path=None) -> dict[str, tuple[str, ...]]:
    """{room: every receptacle the file names for it} (a receptacle with a vote of either kind for any
    object counts); `path` as `load_rooms` takes it."""
    votes, _ = read_votes(annotations_path(path))
    out: dict[str, set[str]] = defaultdict(set)
    for (room, _obj), recs in votes.items():
        out[room].update(recs)
    return {room: tuple(sorted(r)) for room, r in sorted(out.items())}


def load_rooms(path=None, seen: str = "train", new: str = "val", min_votes: int = MIN_VOTES,
               splits: dict[str, str] | None = None) -> list[RoomScenario]:
    """One scenario per room: objects of split `seen` placed, objects of split `new` to place.
    `splits` {object: split} replaces the file's own split column where it names an object (folds of
    cross-validation within one split).

    A new object counts only where at least one receptacle of the arrangement is correct for it
    (otherwise no placement could be right). Raises InputError when `path` is None and the
    development file is not found, or names a bad line of the file.
    """
    votes, file_splits = read_votes(annotations_path(path))
    splits = {**file_splits, **(splits or {})}
    rooms: dict[str, RoomScenario] = {}
    by_room: dict[str, dict[str, dict[str, tuple[int, float]]]] = defaultdict(dict)
    for (room, obj), recs in votes.items():
        by_room[room][obj] = recs
    for room in sorted(by_room):
        placed, todo, right = {}, {}, {}
        for obj, recs in sorted(by_room[room].items()):
            correct = {r: v for r, v in recs.items() if v[0] >= min_votes}
            if not correct:
                continue
            if splits[obj] == seen:
                placed[obj] = min(correct, key=lambda r: (-correct[r][0], correct[r][1], r))
                right[obj] = tuple(sorted(correct))
            elif splits[obj] == new:
                todo[obj] = tuple(sorted(correct))
        containers = set(placed.values())
        todo = {o: tuple(r for r in rs if r in containers) for o, rs in todo.items()}
        todo = {o: rs for o, rs in todo.items() if rs}
        if placed:
            rooms[room] = RoomScenario(room, placed, todo, right)
    return list(rooms.values())
