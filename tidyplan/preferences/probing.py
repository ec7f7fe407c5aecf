"""Which pairs to ask a new user about: the paper's k-means over pair factors, or random (Sec. III-C1)."""

from __future__ import annotations

from typing import Callable, Iterable, Mapping, Sequence

import numpy as np

from tidyplan.errors import InputError
from tidyplan.preferences.ratings import Pair, pair_key


def _candidates(model, candidates: Iterable[tuple[str, str]] | None) -> list[Pair]:
    if candidates is None:
        return list(model.pairs_)
    out, seen = [], set()
    for p in candidates:
        key = pair_key(*p)
        if key not in seen:
            seen.add(key)
            out.append(key)
    return out


def cluster_pairs(model, n_clusters: int, candidates: Sequence[Pair], seed: int = 0) -> np.ndarray:
    """k-means labels (one per candidate) of the candidates' pair factor vectors s_i, seeded."""
    from sklearn.cluster import KMeans

    factors = model.pair_factors_[model.pair_rows(candidates)]
    n_clusters = min(int(n_clusters), len(candidates))
    if n_clusters <= 1:
        return np.zeros(len(candidates), dtype=int)
    km = KMeans(n_clusters=n_clusters, n_init=4, random_state=int(seed) % (2 ** 32)).fit(factors)
    return km.labels_


def select_probes(model, n_probes: int, candidates: Iterable[tuple[str, str]] | None = None,
                  seed: int = 0) -> list[Pair]:
    """The paper's active probing: cluster the pair factors into `n_probes` groups, one random pair each.

    `candidates` limits the choice (e.g. to pairs a user can be asked about); they must be pairs the
    model knows (UnknownObjectError otherwise). Fewer candidates than `n_probes` returns them all.
    Order: clusters by their smallest member index, so the result is reproducible for a seed.
    """
    pool = _candidates(model, candidates)
    if n_probes < 1:
        raise InputError(f"number of probes must be at least 1, got {n_probes}")
    if len(pool) <= n_probes:
        return pool
    labels = cluster_pairs(model, n_probes, pool, seed)
    rng = np.random.default_rng(seed)
    chosen = []
    for label in sorted(set(labels.tolist()), key=lambda c: int(np.flatnonzero(labels == c)[0])):
        members = np.flatnonzero(labels == label)
        chosen.append(pool[int(members[rng.integers(len(members))])])
    # k-means can leave a cluster empty (duplicate points); top up at random so the count holds.
    if len(chosen) < n_probes:
        rest = [p for p in pool if p not in set(chosen)]
        chosen += [rest[i] for i in rng.choice(len(rest), n_probes - len(chosen), replace=False)]
    return chosen


def random_probes(model, n_probes: int, candidates: Iterable[tuple[str, str]] | None = None,
                  seed: int = 0) -> list[Pair]:
    """`n_probes` candidate pairs chosen uniformly at random (CF-rand, Baseline-II)."""
    pool = _candidates(model, candidates)
    if n_probes < 1:
        raise InputError(f"number of probes must be at least 1, got {n_probes}")
    rng = np.random.default_rng(seed)
    return [pool[i] for i in rng.choice(len(pool), min(n_probes, len(pool)), replace=False)]


# name -> select(model, n_probes, candidates=None, seed=0) -> list of pairs
PROBING: dict[str, Callable[..., list[Pair]]] = {
    "active": select_probes,
    "random": random_probes,
}


class ProbeSession:
    """Ask a new user pair by pair: `next_pairs(count)` gives the next pairs, `answer` records ratings.

    With strategy "active", the candidates are clustered into (answered + count) groups and the next
    pairs come from groups that no answered pair represents yet, so each round widens the spread of
    preferences covered; "random" draws uniformly among the unasked. `probes` holds the answers,
    ready for `model.predict_new_user`.
    """

    def __init__(self, model, strategy: str = "active", candidates: Iterable[tuple[str, str]] | None = None,
                 seed: int = 0):
        if strategy not in PROBING:
            raise InputError(f"unknown probing strategy {strategy!r} (known: {', '.join(PROBING)})")
        self.model = model
        self.strategy = strategy
        self.candidates = _candidates(model, candidates)
        self.seed = seed
        self.probes: dict[Pair, float] = {}
        self._round = 0

    def next_pairs(self, count: int = 1) -> list[Pair]:
        """Up to `count` not yet answered pairs to ask next (empty when every candidate is answered)."""
        unasked = [p for p in self.candidates if p not in self.probes]
        if not unasked or count < 1:
            return []
        rng = np.random.default_rng([int(self.seed), self._round])
        self._round += 1
        if self.strategy == "random" or len(unasked) <= count:
            return [unasked[i] for i in rng.choice(len(unasked), min(count, len(unasked)), replace=False)]
        n_clusters = min(len(self.probes) + count, len(self.candidates))
        labels = cluster_pairs(self.model, n_clusters, self.candidates, seed=int(rng.integers(2 ** 31)))
        covered = {int(labels[i]) for i, p in enumerate(self.candidates) if p in self.probes}
        picks = []
        for label in sorted(set(labels.tolist()) - covered):
            members = [i for i in np.flatnonzero(labels == label) if self.candidates[i] not in self.probes]
            if members:
                picks.append(self.candidates[members[int(rng.integers(len(members)))]])
        if len(picks) > count:
            picks = [picks[i] for i in sorted(rng.choice(len(picks), count, replace=False))]
        if len(picks) < count:
            rest = [p for p in unasked if p not in set(picks)]
            picks += [rest[i] for i in rng.choice(len(rest), min(count - len(picks), len(rest)), replace=False)]
        return picks

    def answer(self, pair: tuple[str, str], rating: float) -> None:
        """Record the user's rating of `pair`."""
        from tidyplan.preferences.model import _probe_value

        self.probes[pair_key(*pair)] = _probe_value(rating)

    def answer_all(self, answers: Mapping[tuple[str, str], float]) -> None:
        """Record several answers at once."""
        for pair, rating in answers.items():
            self.answer(pair, rating)
