"""The paper's baselines: pair-mean prediction (Baseline-I/II) and a random container (Baseline-III)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Iterable, Mapping, Sequence

import numpy as np

from tidyplan.errors import InputError, UnknownObjectError
from tidyplan.preferences.ratings import Pair, Ratings, pair_key


class PairMeanModel:
    """Predicts every user's rating of a pair as its mean rating over all users who rated it.

    Same prediction interface as PreferenceModel (`predict`, `predict_new_user`, `rating_function`,
    `knows`, `split_known`), so experiments can swap one for the other. Probes are not used to
    predict (that is the baseline); `rating_function` still returns a probed pair's known rating.
    """

    def fit(self, ratings: Ratings) -> "PairMeanModel":
        """Learn the pair means; returns self."""
        sums = np.bincount(ratings.rows, weights=ratings.values, minlength=len(ratings.pairs))
        counts = np.bincount(ratings.rows, minlength=len(ratings.pairs))
        self.pair_mean_ = sums / counts
        self.pairs_ = list(ratings.pairs)
        self.pair_index_ = dict(ratings.pair_index)
        self.users_ = list(ratings.users)
        return self

    def _rows(self, pairs: Iterable[tuple[str, str]]) -> np.ndarray:
        out = []
        for p in pairs:
            key = pair_key(*p)
            if key not in self.pair_index_:
                raise UnknownObjectError(f"no user rated the pair {key}; the model cannot predict it")
            out.append(self.pair_index_[key])
        return np.asarray(out, dtype=np.int64)

    def knows(self, pair: tuple[str, str]) -> bool:
        return pair_key(*pair) in self.pair_index_

    def split_known(self, probes: Mapping[tuple[str, str], float]) -> tuple[dict[Pair, float], dict[Pair, float]]:
        known, unknown = {}, {}
        for p, v in probes.items():
            key = pair_key(*p)
            (known if key in self.pair_index_ else unknown)[key] = v
        return known, unknown

    def predict(self, user: str, pairs: Iterable[tuple[str, str]]) -> np.ndarray:
        """The pair means of `pairs` (the same for every user)."""
        return self.pair_mean_[self._rows(pairs)]

    def predict_new_user(self, probes: Mapping[tuple[str, str], float], pairs: Iterable[tuple[str, str]]) -> np.ndarray:
        """The pair means of `pairs`; the probes do not change them."""
        return self.pair_mean_[self._rows(pairs)]

    def rating_function(self, probes: Mapping[tuple[str, str], float],
                        fallback: Callable[[str, str], float] | None = None) -> Callable[[str, str], float]:
        """rating(a, b): the probe where known, else the pair mean, else `fallback` (or UnknownObjectError)."""
        given = {pair_key(*p): float(v) for p, v in probes.items()}

        def rating(a: str, b: str) -> float:
            key = pair_key(a, b)
            if key in given:
                return given[key]
            i = self.pair_index_.get(key)
            if i is not None:
                return float(self.pair_mean_[i])
            if fallback is not None:
                return float(fallback(a, b))
            raise UnknownObjectError(f"no user rated the pair {key}; the model cannot predict it")

        return rating


def random_container(objects: Iterable[str], containers: Sequence[str], seed: int = 0) -> dict[str, str]:
    """Baseline-III: each object on a container drawn uniformly at random (no prediction at all)."""
    containers = list(containers)
    if not containers:
        raise InputError("no containers to place objects in")
    rng = np.random.default_rng(seed)
    return {o: containers[int(rng.integers(len(containers)))] for o in objects}


@dataclass(frozen=True)
class Baseline:
    """A baseline as the paper defines it: how probes are chosen and how ratings or containers follow."""

    name: str
    probing: str | None  # a key of tidyplan.preferences.probing.PROBING, None if it asks nothing
    predictor: str  # "pair-mean" or "random-container"
    description: str


BASELINES: dict[str, Baseline] = {
    "Baseline-I": Baseline("Baseline-I", "active", "pair-mean",
                           "our probing (k-means over pair factors), then each unknown pair's mean rating "
                           "over all users who rated it"),
    "Baseline-II": Baseline("Baseline-II", "random", "pair-mean",
                            "random probes, then each unknown pair's mean rating over all users"),
    "Baseline-III": Baseline("Baseline-III", None, "random-container",
                             "no prediction: each object on a random container"),
}
