"""The paper's R': a ratings matrix extended with expert-generated rows for pairs no user rated."""

from __future__ import annotations

import itertools
import sys
from dataclasses import dataclass

import numpy as np

from tidyplan.preferences.experts.expert import Expert
from tidyplan.preferences.experts.mixture import MixtureOfExperts

RATING_CLASSES = np.array([0.0, 0.5, 1.0])


@dataclass(frozen=True)
class Extension:
    """The extended `ratings`, the `new_pairs` that got rows, and how many ratings were generated."""

    ratings: object  # tidyplan.preferences.Ratings
    new_pairs: list[tuple[str, str]]
    generated: int
    abstained: int


def unrated_pairs(ratings, new_objects=()) -> list[tuple[str, str]]:
    """Every pair among the matrix's objects and `new_objects` that has no row yet."""
    from tidyplan.preferences.ratings import pair_key

    objects = sorted(set(ratings.objects) | set(new_objects))
    have = set(ratings.pairs)
    return [p for p in (pair_key(a, b) for a, b in itertools.combinations(objects, 2)) if p not in have]


# 0.4: floor on WUP (depths in edges, root 0: stricter than with root 1); 0.6: floor on an expert's confidence
# w = exp(-error), whose error comes from those WUP values, so it moves with the depth convention too.
def extend_ratings(ratings, experts: list[Expert], pairs=None, new_objects=(), *,
                   confidence_threshold: float = 0.6, min_similarity: float = 0.4,
                   quiet: bool = True) -> Extension:
    """R' = R plus, for each user column, the mixture's rating of each pair in `pairs` (default: all
    unrated pairs among the objects and `new_objects`), rounded to 0/0.5/1 like survey answers.

    Each user's own known ratings drive her predictions (the paper's per-column use of the experts);
    where every expert abstains for a user the cell stays empty. A pair that no user gets a rating
    for gets no row.
    """
    from tidyplan.preferences import Ratings

    pairs = unrated_pairs(ratings, new_objects) if pairs is None else [tuple(p) for p in pairs]
    objects = sorted(set(ratings.objects) | {o for p in pairs for o in p})
    records = list(ratings.records())
    generated = abstained = 0
    for n, user in enumerate(ratings.users):
        known = ratings.user_ratings(user)
        mixture = MixtureOfExperts(experts, confidence_threshold, min_similarity).fit(known, objects)
        pred = mixture.predict(pairs)
        ok = ~np.isnan(pred)
        abstained += int((~ok).sum())
        rounded = RATING_CLASSES[np.abs(pred[ok, None] - RATING_CLASSES[None, :]).argmin(axis=1)]
        for (a, b), r in zip((p for p, good in zip(pairs, ok) if good), rounded):
            records.append((user, a, b, float(r)))
            generated += 1
        if not quiet and (n + 1) % 200 == 0:
            print(f"[extend] {n + 1}/{len(ratings.users)} users", file=sys.stderr, flush=True)
    extended = Ratings.from_records(records)
    new_pairs = [p for p in extended.pairs if p not in set(ratings.pairs)]
    return Extension(extended, new_pairs, generated, abstained)
