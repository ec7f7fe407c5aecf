"""Shared steps of the paper's protocols: pick probes, hide the rest, predict with CF or a baseline."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tidyplan.errors import InputError

Pair = tuple[str, str]


@dataclass(frozen=True)
class TestUser:
    """A held-out user: the probes we let the method see and the ratings it must predict."""

    user: str
    probes: dict[Pair, float]
    hidden: dict[Pair, float]


def fit(ratings, k: int = 3, reg: float = 0.01, seed: int = 0):
    """A PreferenceModel fitted to `ratings` (the engine of tidyplan.preferences)."""
    from tidyplan.preferences import PreferenceModel

    return PreferenceModel(k=k, reg=reg, seed=seed).fit(ratings)


def random_probes(known: dict[Pair, float], n: int, rng: np.random.Generator) -> list[Pair]:
    """`n` of the user's known pairs chosen uniformly (CF-rand, Baseline-II, CF-rand')."""
    pairs = sorted(known)
    return [pairs[i] for i in rng.choice(len(pairs), size=min(n, len(pairs)), replace=False)]


def factor_probes(model, known: dict[Pair, float], n: int, rng: np.random.Generator) -> list[Pair]:
    """`n` of the user's known pairs chosen by the paper's probing: k-means over pair factor vectors.

    Only pairs the user actually rated can be asked (the survey answers are the oracle), so the
    clustering runs over those of them the model knows; pairs it does not know fill up at random.
    """
    from tidyplan.preferences.probing import select_probes

    candidates = [p for p in sorted(known) if model.knows(p)]
    chosen = list(select_probes(model, min(n, len(candidates)), candidates=candidates,
                                seed=int(rng.integers(2**31))))
    if len(chosen) < n:
        rest = [p for p in sorted(known) if p not in set(chosen)]
        chosen += [rest[i] for i in rng.choice(len(rest), size=min(n - len(chosen), len(rest)), replace=False)]
    return chosen


def split_user(known: dict[Pair, float], probe_pairs: list[Pair], user: str) -> TestUser:
    """The user's known ratings split into the chosen probes and the hidden remainder."""
    chosen = set(probe_pairs)
    return TestUser(user, {p: known[p] for p in probe_pairs}, {p: v for p, v in known.items() if p not in chosen})


def with_users(ratings, tests: list[TestUser], prefix: str = "test:"):
    """`ratings` with one extra column per test user holding only that user's probes."""
    for t in tests:
        ratings = ratings.with_user(prefix + t.user, t.probes)
    return ratings


def pair_means(ratings) -> dict[Pair, float]:
    """Mean rating of each pair over all users who rated it (Baselines I and II predict this)."""
    sums = np.bincount(ratings.rows, weights=ratings.values, minlength=len(ratings.pairs))
    counts = np.bincount(ratings.rows, minlength=len(ratings.pairs))
    return {p: float(s / c) for p, s, c in zip(ratings.pairs, sums, counts)}


def predict_batch(model, t: TestUser, prefix: str = "test:") -> tuple[list[Pair], np.ndarray]:
    """CF / CF-rand: the hidden pairs the batch model knows and its predictions for the test column."""
    pairs = [p for p in t.hidden if model.knows(p)]
    return pairs, model.predict(prefix + t.user, pairs) if pairs else np.zeros(0)


def predict_fixed(model, t: TestUser) -> tuple[list[Pair], np.ndarray]:
    """CF-rand': the user's bias and factors from probes alone, pair biases and factors fixed."""
    known, _ = model.split_known(t.probes)
    pairs = [p for p in t.hidden if model.knows(p)]
    if not known or not pairs:
        return [], np.zeros(0)
    return pairs, model.predict_new_user(known, pairs)


def predict_means(means: dict[Pair, float], t: TestUser) -> tuple[list[Pair], np.ndarray]:
    """Baseline-I/II: each hidden pair's mean rating over all users who rated it."""
    pairs = [p for p in t.hidden if p in means]
    return pairs, np.array([means[p] for p in pairs])


def choose_users(ratings, n: int, min_ratings: int, rng: np.random.Generator, exclude=()) -> list[str]:
    """`n` random users with more than `min_ratings` ratings; InputError if there are not enough."""
    counts = np.bincount(ratings.cols, minlength=len(ratings.users))
    skip = set(exclude)
    eligible = [u for u, c in zip(ratings.users, counts) if c > min_ratings and u not in skip]
    if len(eligible) < n:
        raise InputError(f"need {n} users with more than {min_ratings} ratings, the matrix has {len(eligible)}")
    return [eligible[i] for i in rng.choice(len(eligible), size=n, replace=False)]
