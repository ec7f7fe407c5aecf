"""Shared steps of the paper's protocols: pick probes, hide the rest, predict with CF or a baseline."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tidyplan.errors import InputError

Pair = tuple[str, str]

PROTOCOLS = ("paper", "ours")
"""`paper`: the paper's protocol as written (training set, partitioning, thresholds, run counts, the
paper-faithful engine); `ours`: tidyplan's departures, each stated in the experiment's docstring."""


def check_protocol(protocol: str) -> str:
    """`protocol` if it is one of PROTOCOLS; InputError naming the known ones otherwise."""
    if protocol not in PROTOCOLS:
        raise InputError(f"unknown protocol {protocol!r} (known: {', '.join(PROTOCOLS)})")
    return protocol


def run_count(runs: int | None, protocol: str, paper: int, ours: int) -> int:
    """The runs to do: `runs` if given, else the paper's count under "paper" and our default otherwise."""
    if runs is not None:
        return int(runs)
    return paper if check_protocol(protocol) == "paper" else ours


@dataclass(frozen=True)
class TestUser:
    """A held-out user: the probes we let the method see and the ratings it must predict."""

    user: str
    probes: dict[Pair, float]
    hidden: dict[Pair, float]


def engine_name(protocol: str) -> str:
    """What predicts under `protocol`: the paper's model (K, lambda as given, nearest-class rounding) or ours."""
    if protocol == "ours":
        return "ours: tidyplan.preferences.tuned.TunedPreferenceModel (cut-offs learned for macro-F, user ridge)"
    return "paper: biased MF, exact minimiser of eq. 7, nearest-class rounding"


def fit(ratings, k: int = 3, reg: float = 0.01, seed: int = 0, tol: float | None = None, protocol: str = "paper"):
    """A model fitted to `ratings`: the paper's PreferenceModel (K=k, lambda=reg) under "paper", our tuned
    engine under "ours" (which chooses its own settings where the data allow; k and reg are its start)."""
    from tidyplan.preferences import PreferenceModel

    extra = {} if tol is None else {"tol": tol}
    if check_protocol(protocol) == "ours":
        from tidyplan.preferences.tuned import TunedPreferenceModel

        return TunedPreferenceModel(k=k, reg=reg, seed=seed, **extra).fit(ratings)
    return PreferenceModel(k=k, reg=reg, seed=seed, **extra).fit(ratings)


def classify(model, values, classes, n_probes: int | None = None) -> np.ndarray:
    """`values` predicted by `model` turned into rating classes: by the model's own `classify` (cut-offs
    learned for `n_probes` probes) if it has one, else rounded to the nearest class as the paper does."""
    from tidyplan.experiments.metrics import round_to_classes

    if hasattr(model, "classify"):
        return model.classify(np.asarray(values, dtype=float), classes, n_probes)
    return round_to_classes(values, classes)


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


def pair_means(ratings):
    """The pair-mean model of Baselines I and II (each pair's mean over all users who rated it)."""
    from tidyplan.preferences.baselines import PairMeanModel

    return PairMeanModel().fit(ratings)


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


def predict_means(means, t: TestUser) -> tuple[list[Pair], np.ndarray]:
    """Baseline-I/II: each hidden pair's mean rating over all users who rated it (`pair_means`)."""
    pairs = [p for p in t.hidden if means.knows(p)]
    return pairs, means.predict_new_user(t.probes, pairs) if pairs else np.zeros(0)


def choose_users(ratings, n: int, min_ratings: int, rng: np.random.Generator, exclude=()) -> list[str]:
    """`n` random users with more than `min_ratings` ratings; InputError if there are not enough."""
    counts = np.bincount(ratings.cols, minlength=len(ratings.users))
    skip = set(exclude)
    eligible = [u for u, c in zip(ratings.users, counts) if c > min_ratings and u not in skip]
    if len(eligible) < n:
        raise InputError(f"need {n} users with more than {min_ratings} ratings, the matrix has {len(eligible)}")
    return [eligible[i] for i in rng.choice(len(eligible), size=n, replace=False)]
