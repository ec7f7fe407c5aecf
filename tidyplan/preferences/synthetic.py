"""Planted low-rank ratings (synthetic, not survey data) for tests and benchmarks of the factorisation."""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np

from tidyplan.preferences.ratings import Ratings


@dataclass(frozen=True)
class PlantedRatings:
    """Ratings drawn from known parameters: `ratings` observed with noise, `truth` the noiseless values."""

    ratings: Ratings
    truth: np.ndarray  # noiseless mu + b_i + b_j + s_i.t_j of every known rating, aligned with ratings.values
    mu: float
    pair_bias: np.ndarray
    user_bias: np.ndarray
    pair_factors: np.ndarray
    user_factors: np.ndarray
    noise: float

    def true_rating(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """The noiseless planted ratings at (pair row, user column) indices."""
        return (self.mu + self.pair_bias[rows] + self.user_bias[cols]
                + np.einsum("rk,rk->r", self.pair_factors[rows], self.user_factors[cols]))


def object_names(count: int) -> list[str]:
    """`count` synthetic object names, `object 0`, `object 1`, ..."""
    return [f"object {i}" for i in range(count)]


def planted_ratings(n_pairs: int = 179, n_users: int = 1284, per_user: tuple[int, int] = (28, 36), k: int = 3,
                    noise: float = 0.1, seed: int = 0, scale: float = 0.3) -> PlantedRatings:
    """Continuous ratings of a random rank-k model plus biases and Gaussian noise of std `noise`.

    Each user rates between per_user[0] and per_user[1] distinct pairs chosen uniformly. Sizes default
    to the groceries survey (179 pairs x 1,284 users, ~41,000 ratings). Values are not rounded to the
    0/0.5/1 scale, so that recovery can be checked against the noise level.
    """
    rng = np.random.default_rng(seed)
    n_objects = 2
    while n_objects * (n_objects - 1) // 2 < n_pairs:
        n_objects += 1
    pairs = list(combinations(object_names(n_objects), 2))[:n_pairs]
    lo, hi = per_user
    hi = min(hi, n_pairs)
    lo = min(lo, hi)
    pair_factors = rng.normal(0.0, scale, (n_pairs, k))
    user_factors = rng.normal(0.0, scale, (n_users, k))
    pair_bias = rng.normal(0.0, 0.1, n_pairs)
    user_bias = rng.normal(0.0, 0.05, n_users)
    counts = rng.integers(lo, hi + 1, n_users)
    cols = np.repeat(np.arange(n_users), counts)
    if n_users <= 20000:
        rows = np.concatenate([rng.choice(n_pairs, c, replace=False) for c in counts])
    else:
        # Vectorised for big crowds: draw with replacement and drop repeats (a few per cent fewer ratings
        # when per_user is small beside n_pairs).
        rows = rng.integers(0, n_pairs, counts.sum())
        key = cols * n_pairs + rows
        key = np.unique(key)
        cols, rows = key // n_pairs, key % n_pairs
    mu = 0.4
    truth = (mu + pair_bias[rows] + user_bias[cols]
             + np.einsum("rk,rk->r", pair_factors[rows], user_factors[cols]))
    values = truth + rng.normal(0.0, noise, len(rows))
    # Compact: every listed pair and user is rated (with these sizes all are, but keep the invariant).
    used_pairs, rows_c = np.unique(rows, return_inverse=True)
    used_users, cols_c = np.unique(cols, return_inverse=True)
    ratings = Ratings([pairs[i] for i in used_pairs], [f"user {j}" for j in used_users], rows_c, cols_c, values)
    return PlantedRatings(ratings, truth, mu, pair_bias[used_pairs], user_bias[used_users],
                          pair_factors[used_pairs], user_factors[used_users], noise)
