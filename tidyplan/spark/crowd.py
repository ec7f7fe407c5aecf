"""Synthetic crowds (not survey data): many users each grouping objects by one of a few tastes, at any size."""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from tidyplan.preferences.ratings import Ratings


@dataclass(frozen=True)
class Crowd:
    """Ratings as COO arrays over `pairs` x `users`, with a held-out split (`train` mask).

    Synthetic: each user follows one of `n_tastes` random partitions of the objects and rates
    ~`per_user` random pairs 1 (same group) or 0, with some "maybe" (0.5) and flipped answers.
    """

    pairs: list[tuple[str, str]]
    users: list[str]
    rows: np.ndarray
    cols: np.ndarray
    values: np.ndarray
    train: np.ndarray

    def ratings(self, train: bool = True) -> Ratings:
        """The training (or held-out) ratings as a compact Ratings (ids re-numbered in sorted order)."""
        mask = self.train if train else ~self.train
        rows, cols = self.rows[mask], self.cols[mask]
        pair_ids, new_rows = np.unique(rows, return_inverse=True)
        user_ids, new_cols = np.unique(cols, return_inverse=True)
        return Ratings([self.pairs[i] for i in pair_ids], [self.users[j] for j in user_ids],
                       new_rows, new_cols, self.values[mask])

    def write_parquet(self, path: str | os.PathLike, train: bool = True) -> None:
        """The (training) ratings as a Parquet table user, object_a, object_b, rating (one file, atomic)."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        from tidyplan.atomic import atomic_open

        mask = self.train if train else ~self.train
        a = np.array([p[0] for p in self.pairs], dtype=object)
        b = np.array([p[1] for p in self.pairs], dtype=object)
        users = np.array(self.users, dtype=object)
        rows, cols = self.rows[mask], self.cols[mask]
        # Dictionary-encoded names keep a 10^7-row table small in memory and on disk.
        table = pa.table({
            "user": pa.DictionaryArray.from_arrays(pa.array(cols.astype(np.int32)), pa.array(users)),
            "object_a": pa.DictionaryArray.from_arrays(pa.array(rows.astype(np.int32)), pa.array(a)),
            "object_b": pa.DictionaryArray.from_arrays(pa.array(rows.astype(np.int32)), pa.array(b)),
            "rating": pa.array(self.values[mask]),
        })
        with atomic_open(path, "wb") as fh:
            pq.write_table(table, fh, row_group_size=1 << 20)


def make_crowd(n_ratings: int, *, n_objects: int = 80, per_user: int = 30, n_tastes: int = 6,
               groups: tuple[int, int] = (4, 8), maybe: float = 0.05, flip: float = 0.05, held_out: float = 0.05,
               seed: int = 0) -> Crowd:
    """About `n_ratings` ratings from n_ratings/per_user users over all pairs of `n_objects` objects.

    Each user rates ~`per_user` distinct pairs (drawn with replacement, repeats dropped). A share
    `held_out` of ratings is set aside for testing, never a user's or a pair's last training rating.
    """
    rng = np.random.default_rng(seed)
    objects = [f"item {o:03d}" for o in range(n_objects)]
    ia, ib = np.triu_indices(n_objects, k=1)
    pairs = [(objects[a], objects[b]) for a, b in zip(ia, ib)]
    m = len(pairs)
    n_users = max(2, int(round(n_ratings / per_user)))
    tastes = np.stack([rng.integers(0, rng.integers(groups[0], groups[1] + 1), n_objects) for _ in range(n_tastes)])
    taste_of = rng.integers(0, n_tastes, n_users)
    cols = np.repeat(np.arange(n_users, dtype=np.int64), per_user)
    rows = rng.integers(0, m, cols.size)
    key = np.unique(cols * m + rows)  # distinct (user, pair), sorted by user
    cols, rows = key // m, key % m
    taste = taste_of[cols]
    together = tastes[taste, ia[rows]] == tastes[taste, ib[rows]]
    values = together.astype(np.float64)
    u = rng.random(values.size)
    values[u < flip] = 1.0 - values[u < flip]
    values[(u >= flip) & (u < flip + maybe)] = 0.5
    held = rng.random(values.size) < held_out
    for index in (cols, rows):  # keep at least one training rating per user and per pair
        train_count = np.bincount(index[~held], minlength=index.max() + 1)
        lonely = train_count[index] == 0
        if lonely.any():
            first = np.unique(index[lonely], return_index=True)[1]
            held[np.flatnonzero(lonely)[first]] = False
    users = [f"user {j:07d}" for j in range(n_users)]
    return Crowd(pairs, users, rows.astype(np.int64), cols.astype(np.int64), values, ~held)
