"""The sparse object-pair x user ratings matrix, its survey CSV format, and arrangement files as probes."""

from __future__ import annotations

import csv
import os
from itertools import combinations
from typing import Iterable, Iterator, Mapping

import numpy as np

from tidyplan.atomic import atomic_open
from tidyplan.errors import InputError, UnknownObjectError
from tidyplan.inputs import csv_rows, parse_yaml, read_text
from tidyplan.naming import case_clash, case_key, object_name

Pair = tuple[str, str]

CSV_HEADER = ("user", "object_a", "object_b", "rating")

# Survey answers and the ratings they stand for (the paper's groceries survey: no/maybe/yes -> 0/0.5/1).
RATING_WORDS = {"no": 0.0, "maybe": 0.5, "yes": 1.0}
RATING_VALUES = (0.0, 0.5, 1.0)


def pair_key(a: str, b: str) -> Pair:
    """The canonical, order-free key of the pair {a, b} (names as `tidyplan.naming.object_name` gives
    them); InputError when a == b, or when they differ only in case."""
    a, b = object_name(a), object_name(b)
    if a == b:
        raise InputError(f"pair of an object with itself: {a!r}")
    if case_key(a) == case_key(b):
        raise InputError(f"pair of two names that differ only in case: {a!r} and {b!r}")
    return (a, b) if a < b else (b, a)


def parse_rating(text: object) -> float:
    """0, 0.5 or 1 from `0`/`0.5`/`1`/`no`/`maybe`/`yes` (or the floats); InputError otherwise."""
    if isinstance(text, (int, float, np.floating, np.integer)) and not isinstance(text, bool):
        value = float(text)
    else:
        word = str(text).strip().lower()
        if word in RATING_WORDS:
            return RATING_WORDS[word]
        try:
            value = float(word)
        except ValueError:
            raise InputError(f"unknown rating {str(text)[:40]!r} (expected 0, 0.5, 1, no, maybe or yes)") from None
    if value not in RATING_VALUES:
        shown = repr(text[:40]) if isinstance(text, str) else repr(text)
        raise InputError(f"unknown rating {shown} (expected 0, 0.5, 1, no, maybe or yes)")
    return value


def _shown(row: list[str], limit: int = 80) -> str:
    """A CSV row quoted for an error message, cut short (a field may be huge)."""
    text = ",".join(row)
    return repr(text if len(text) <= limit else text[:limit] + "...")


def _format_rating(value: float) -> str:
    return {0.0: "0", 0.5: "0.5", 1.0: "1"}.get(float(value), repr(float(value)))


class Ratings:
    """Known ratings r_ij of pairs i by users j, as COO arrays with id maps.

    Every pair and user listed has at least one rating (the matrix is kept compact), so
    `len(pairs)` is M and `len(users)` is N of the paper. Instances are treated as immutable:
    `with_user` and `subset_users` return new ones.
    """

    def __init__(self, pairs: list[Pair], users: list[str], rows, cols, values):
        self.pairs = [pair_key(*p) for p in pairs]
        self.users = list(users)
        self.rows = np.asarray(rows, dtype=np.int64)
        self.cols = np.asarray(cols, dtype=np.int64)
        self.values = np.asarray(values, dtype=np.float64)
        if not (self.rows.shape == self.cols.shape == self.values.shape) or self.rows.ndim != 1:
            raise ValueError("rows, cols and values must be 1-d arrays of one length")
        if not np.isfinite(self.values).all():
            raise ValueError("ratings must be finite numbers")
        self.pair_index = {p: i for i, p in enumerate(self.pairs)}
        self.user_index = {u: j for j, u in enumerate(self.users)}
        if len(self.pair_index) != len(self.pairs) or len(self.user_index) != len(self.users):
            raise ValueError("duplicate pair or user in the id maps")
        if len(self.rows):
            if self.rows.min() < 0 or self.rows.max() >= len(self.pairs):
                raise ValueError("row index out of range")
            if self.cols.min() < 0 or self.cols.max() >= len(self.users):
                raise ValueError("column index out of range")
        if np.unique(self.rows).size != len(self.pairs) or np.unique(self.cols).size != len(self.users):
            raise ValueError("every pair and user in the id maps needs at least one rating")

    # -- construction -------------------------------------------------------------------------
    @classmethod
    def from_records(cls, records: Iterable[tuple], *, path: str | None = None) -> "Ratings":
        """Ratings from (user, object_a, object_b, rating) tuples.

        A repeated (user, pair) with the same value is kept once; with two different values it is an
        InputError naming both. Ratings may be numbers or the words no/maybe/yes.
        """
        return cls._build(((None, rec) for rec in records), path=path)

    @classmethod
    def _build(cls, numbered: Iterable[tuple[int | None, tuple]], *, path: str | None) -> "Ratings":
        pair_index: dict[Pair, int] = {}
        user_index: dict[str, int] = {}
        seen: dict[tuple[int, int], tuple[float, int | None]] = {}
        rows: list[int] = []
        cols: list[int] = []
        values: list[float] = []
        for line, record in numbered:
            try:
                user, a, b, raw = record
            except (TypeError, ValueError):
                raise InputError(f"expected (user, object_a, object_b, rating), got {record!r}",
                                 path=path, line=line) from None
            try:
                user = object_name(str(user), what="user id")
                pair = pair_key(a, b)
                value = parse_rating(raw)
            except InputError as exc:
                raise InputError(str(exc), path=path, line=line) from None
            i = pair_index.setdefault(pair, len(pair_index))
            j = user_index.setdefault(user, len(user_index))
            if (i, j) in seen:
                old_value, old_line = seen[(i, j)]
                if old_value != value:
                    where = f" (line {old_line})" if old_line is not None else ""
                    raise InputError(
                        f"user {user!r} rates pair {pair} twice with two values: "
                        f"{_format_rating(old_value)}{where} and {_format_rating(value)}",
                        path=path, line=line)
                continue
            seen[(i, j)] = (value, line)
            rows.append(i)
            cols.append(j)
            values.append(value)
        if not rows:
            raise InputError("no ratings", path=path)
        clash = case_clash(o for p in pair_index for o in p)
        if clash is not None:
            raise InputError(f"object names {clash[0]!r} and {clash[1]!r} differ only in case; spell them the "
                             "same (one object) or differently (two)", path=path)
        return cls(list(pair_index), list(user_index), rows, cols, values)

    @classmethod
    def from_csv(cls, path: str | os.PathLike) -> "Ratings":
        """Read a survey CSV with header `user,object_a,object_b,rating`; InputError names file and line."""
        path = os.fspath(path)
        return cls.from_csv_text(read_text(path, what="survey CSV"), path=path)

    @classmethod
    def from_csv_text(cls, text: str, *, path: str = "<csv>") -> "Ratings":
        """Parse survey CSV text (see `from_csv`); `path` is only used in error messages."""
        rows = ((n, row) for n, row in csv_rows(text, path=path) if any(cell.strip() for cell in row))
        first = next(rows, None)  # blank lines carry no rating
        if first is None:
            raise InputError("empty file (expected the header user,object_a,object_b,rating)", path=path)
        line, header = first
        if tuple(cell.strip().lower() for cell in header) != CSV_HEADER:
            raise InputError(f"expected the header user,object_a,object_b,rating, got {_shown(header)}",
                             path=path, line=line)

        def numbered() -> Iterator[tuple[int, tuple]]:
            for n, row in rows:
                if len(row) != 4:
                    raise InputError(f"expected 4 fields user,object_a,object_b,rating, got {len(row)}: "
                                     f"{_shown(row)}", path=path, line=n)
                yield n, tuple(row)

        return cls._build(numbered(), path=path)

    # -- views --------------------------------------------------------------------------------
    def __len__(self) -> int:
        return int(self.values.size)

    def __repr__(self) -> str:
        return f"Ratings({len(self.pairs)} pairs x {len(self.users)} users, {len(self)} ratings)"

    @property
    def objects(self) -> list[str]:
        """Sorted names of all objects that occur in a rated pair."""
        return sorted({o for p in self.pairs for o in p})

    @property
    def shape(self) -> tuple[int, int]:
        return len(self.pairs), len(self.users)

    def to_csr(self):
        """The pairs x users matrix as scipy.sparse CSR (missing entries are absent, not zero)."""
        import scipy.sparse as sp

        return sp.csr_matrix((self.values, (self.rows, self.cols)), shape=self.shape)

    def _user_col(self, user: str) -> int:
        try:
            return self.user_index[user]
        except KeyError:
            raise UnknownObjectError(f"unknown user {user!r}") from None

    def user_ratings(self, user: str) -> dict[Pair, float]:
        """The known ratings of `user` as {pair: rating}; UnknownObjectError for an unknown user."""
        j = self._user_col(user)
        mask = self.cols == j
        return {self.pairs[i]: float(v) for i, v in zip(self.rows[mask], self.values[mask])}

    def records(self) -> Iterator[tuple[str, str, str, float]]:
        """All ratings as (user, object_a, object_b, rating), ordered by user then pair."""
        order = np.lexsort((self.rows, self.cols))
        for k in order:
            a, b = self.pairs[self.rows[k]]
            yield self.users[self.cols[k]], a, b, float(self.values[k])

    def with_user(self, user: str, ratings: Mapping[tuple[str, str], object]) -> "Ratings":
        """A new Ratings with `user`'s column extended by `ratings` (lifelong learning).

        A new user is appended; for a known user the given ratings are added to hers and, for a pair
        she had rated before, the new observation replaces the old one.
        """
        user = str(user).strip()
        if not user:
            raise InputError("empty user id")
        new = {pair_key(*p): parse_rating(v) for p, v in ratings.items()}
        if not new and user not in self.user_index:
            raise InputError(f"no ratings for new user {user!r}")
        pairs = list(self.pairs)
        pair_index = dict(self.pair_index)
        for p in new:
            pair_index.setdefault(p, len(pairs))
            if pair_index[p] == len(pairs):
                pairs.append(p)
        users = list(self.users)
        j = self.user_index.get(user, len(users))
        if j == len(users):
            users.append(user)
        new_rows = np.array([pair_index[p] for p in new], dtype=np.int64)
        keep = ~((self.cols == j) & np.isin(self.rows, new_rows))
        return Ratings(pairs, users,
                       np.concatenate([self.rows[keep], new_rows]),
                       np.concatenate([self.cols[keep], np.full(len(new_rows), j, dtype=np.int64)]),
                       np.concatenate([self.values[keep], np.array(list(new.values()), dtype=np.float64)]))

    def records_unsorted(self) -> Iterator[tuple[str, str, str, float]]:
        """All ratings as (user, object_a, object_b, rating) in storage order."""
        for i, j, v in zip(self.rows.tolist(), self.cols.tolist(), self.values.tolist()):
            a, b = self.pairs[i]
            yield self.users[j], a, b, v

    def subset_users(self, users: Iterable[str]) -> "Ratings":
        """The ratings of just `users` (in their given order); pairs none of them rated are dropped."""
        users = list(users)
        cols = [self._user_col(u) for u in users]
        if len(set(cols)) != len(cols):
            raise InputError("duplicate user in subset")
        new_col = np.full(len(self.users), -1, dtype=np.int64)
        new_col[cols] = np.arange(len(cols))
        mask = new_col[self.cols] >= 0
        rows = self.rows[mask]
        kept_pairs, new_rows = np.unique(rows, return_inverse=True)
        return Ratings([self.pairs[i] for i in kept_pairs], users, new_rows, new_col[self.cols[mask]],
                       self.values[mask])

    def to_csv(self, path: str | os.PathLike) -> None:
        """Write the survey CSV (header user,object_a,object_b,rating; ratings 0/0.5/1) atomically.

        InputError (and nothing written) if a rating is not 0, 0.5 or 1: the file could not be read back.
        """
        off_scale = ~np.isin(self.values, RATING_VALUES)
        if off_scale.any():
            k = int(np.flatnonzero(off_scale)[0])
            raise InputError(f"rating {self.values[k]!r} of user {self.users[self.cols[k]]!r} for pair "
                             f"{self.pairs[self.rows[k]]} is not 0, 0.5 or 1; the survey CSV holds only those",
                             path=os.fspath(path))
        with atomic_open(path, "w") as fh:
            writer = csv.writer(fh, lineterminator="\n")
            writer.writerow(CSV_HEADER)
            for user, a, b, v in self.records():
                writer.writerow((user, a, b, _format_rating(v)))


# -- arrangements ---------------------------------------------------------------------------------
def read_arrangement(path: str | os.PathLike) -> dict[str, list[str]]:
    """Read a YAML arrangement {container: [objects]}; InputError names file, line and value.

    Scalars are read as text (so an object called `no` or `1` stays a name); an empty container may be
    written `[]` or left empty. An object in two containers is an error.
    """
    path = os.fspath(path)
    return parse_arrangement(read_text(path, what="arrangement"), path=path)


def parse_arrangement(text: str, *, path: str = "<arrangement>") -> dict[str, list[str]]:
    """Parse arrangement YAML text (see `read_arrangement`)."""
    root = parse_yaml(text, path=path).root
    if root is None:
        raise InputError("empty arrangement file (expected a mapping container: [objects])", path=path)
    return arrangement_from_node(root, path=path)


def arrangement_from_node(root, *, path: str) -> dict[str, list[str]]:
    """The arrangement {container: [objects]} that a parsed YAML node holds (a whole file's root, or
    a part of a larger file: `tidyplan.scenarios.homes`); InputError names file, line and value."""
    import yaml

    if not isinstance(root, yaml.MappingNode):
        raise InputError("expected a mapping container: [objects]", path=path, line=root.start_mark.line + 1)
    arrangement: dict[str, list[str]] = {}
    where: dict[str, tuple[str, int]] = {}
    spelt: dict[str, str] = {}  # container by case_key
    spelt_objects: dict[str, str] = {}  # object by case_key (a dict: a scan per object would be quadratic)
    for key_node, value_node in root.value:
        line = key_node.start_mark.line + 1
        if not isinstance(key_node, yaml.ScalarNode):
            raise InputError("a container name must be a non-empty text", path=path, line=line)
        try:
            container = object_name(str(key_node.value), what="container name")
        except InputError as exc:
            raise InputError(str(exc), path=path, line=line) from None
        if container in arrangement:
            raise InputError(f"container {container!r} listed twice", path=path, line=line)
        twin = spelt.setdefault(case_key(container), container)
        if twin != container:
            raise InputError(f"container names {twin!r} and {container!r} differ only in case; spell them the "
                             "same (one container) or differently (two)", path=path, line=line)
        items: list[str] = []
        if isinstance(value_node, yaml.ScalarNode) and value_node.tag.endswith(":null"):
            pass  # `shelf_3:` with nothing after it: an empty container
        elif isinstance(value_node, yaml.SequenceNode):
            for item in value_node.value:
                item_line = item.start_mark.line + 1
                if not isinstance(item, yaml.ScalarNode) or not str(item.value).strip():
                    raise InputError(f"container {container!r}: an object must be a non-empty name",
                                     path=path, line=item_line)
                try:
                    name = object_name(str(item.value))
                except InputError as exc:
                    raise InputError(str(exc), path=path, line=item_line) from None
                clash = spelt_objects.setdefault(case_key(name), name)
                if clash != name:
                    raise InputError(f"object names {clash!r} (line {where[clash][1]}) and {name!r} differ only "
                                     "in case; spell them the same (one object) or differently (two)",
                                     path=path, line=item_line)
                if name in where:
                    other, other_line = where[name]
                    raise InputError(f"object {name!r} is in two containers: {other!r} (line {other_line}) "
                                     f"and {container!r}", path=path, line=item_line)
                where[name] = (container, item_line)
                items.append(name)
        else:
            raise InputError(f"container {container!r}: expected a list of objects",
                             path=path, line=value_node.start_mark.line + 1)
        arrangement[container] = items
    return arrangement


def probes_from_arrangement(arrangement: Mapping[str, Iterable[str]]) -> dict[Pair, float]:
    """The paper's probing equation: 1 for two objects in one container, 0 for two in different ones."""
    container_of: dict[str, str] = {}
    for container, objects in arrangement.items():
        for obj in objects:
            obj = str(obj).strip()
            if obj in container_of and container_of[obj] != container:
                raise InputError(f"object {obj!r} is in two containers: {container_of[obj]!r} and {container!r}")
            container_of[obj] = container
    probes: dict[Pair, float] = {}
    for a, b in combinations(sorted(container_of), 2):
        probes[pair_key(a, b)] = 1.0 if container_of[a] == container_of[b] else 0.0
    return probes


def read_pairs_csv(path: str | os.PathLike, *, with_rating: bool | None = None) -> dict[Pair, float | None]:
    """Read `object_a,object_b[,rating]` rows (a header line is optional); InputError names file and line.

    `with_rating=True` requires a rating on every row, False forbids it, None allows either.
    """
    path = os.fspath(path)
    rows = [(n, r) for n, r in csv_rows(read_text(path, what="pairs CSV"), path=path) if any(c.strip() for c in r)]
    if not rows:
        raise InputError("empty file (expected rows object_a,object_b[,rating])", path=path)
    first = [c.strip().lower() for c in rows[0][1]]
    if first[:2] == ["object_a", "object_b"]:
        rows = rows[1:]
    out: dict[Pair, float | None] = {}
    for n, row in rows:
        if len(row) not in (2, 3):
            raise InputError(f"expected object_a,object_b[,rating], got {_shown(row)}", path=path, line=n)
        if with_rating is True and len(row) == 2:
            raise InputError(f"missing rating in {_shown(row)}", path=path, line=n)
        if with_rating is False and len(row) == 3:
            raise InputError(f"unexpected rating in {_shown(row)}", path=path, line=n)
        try:
            pair = pair_key(row[0], row[1])
            value = parse_rating(row[2]) if len(row) == 3 else None
        except InputError as exc:
            raise InputError(str(exc), path=path, line=n) from None
        if pair in out and out[pair] != value:
            raise InputError(f"pair {pair} given twice with two values", path=path, line=n)
        out[pair] = value
    if not out:
        raise InputError("no pairs", path=path)
    clash = case_clash(o for p in out for o in p)
    if clash is not None:
        raise InputError(f"object names {clash[0]!r} and {clash[1]!r} differ only in case; spell them the same "
                         "(one object) or differently (two)", path=path)
    return out
