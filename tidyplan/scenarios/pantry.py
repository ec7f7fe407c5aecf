"""A second synthetic grocery crowd ("pantry"): other tastes, blended, and another answer model.

It exists to measure the preference engine on data it was not tuned on: the engine is tuned on the
`groceries` crowd (tidyplan.scenarios.groceries) and reported on this one, with seeds never looked at.
What differs from `groceries`:

- tastes: five other ways of organising the same 22 item types (by cuisine, by shelf life, by what
  is cooked together, by container, by morning/evening), and each person *blends* two of them with a
  personal weight instead of following one with a few objects moved;
- answers: an ordinal-logit model instead of a person-specific "maybe" band: a person's sense of a
  pair is the blended affinity plus a pair effect every person shares (some pairs simply look alike),
  their leaning and logistic noise; two thresholds per person drawn from one of three answer styles
  (decisive: almost never "maybe"; hedging: "maybe" often; middle), and some careless answers;
- the survey: 30-40 ratings per person (the paper's had 28-36), pairs asked with other frequencies.

`oracle` ratings are what each person would answer without noise or careless answers (their blend,
leaning, shared pair effects and thresholds known): the limit any engine can reach from ratings.
Everything here is SYNTHETIC and generated from the seed; it is not the paper's data.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np

from tidyplan.errors import InputError
from tidyplan.scenarios.groceries import SURVEY_OBJECTS
from tidyplan.scenarios.tastes import Taste, check_tastes


def _t(name, *groups):
    return Taste(name, tuple((family, tuple(tuple(f) for f in fines)) for family, fines in groups))


TASTES: dict[str, Taste] = {
    "cuisine": _t(
        "cuisine",
        ("italian", [["pasta", "tomato sauce", "olive oil"], ["vinegar", "spices"]]),
        ("breakfast", [["cereal", "honey", "jam"], ["bread", "maple syrup", "pancake mix"]]),
        ("baking", [["flour", "sugar"], ["candy"]]),
        ("pantry", [["beans", "corn", "tuna"], ["rice", "salt", "pepper"]]),
        ("drinks", [["coffee", "tea"]]),
    ),
    "shelf life": _t(
        "shelf life",
        ("fresh", [["bread", "jam"], ["honey", "maple syrup"]]),
        ("long", [["beans", "corn", "tuna", "tomato sauce"], ["rice", "pasta", "flour", "sugar"]]),
        ("long", [["salt", "pepper", "spices", "vinegar", "olive oil"]]),
        ("treat", [["candy", "cereal", "pancake mix"], ["coffee", "tea"]]),
    ),
    "cooked together": _t(
        "cooked together",
        ("dinner", [["pasta", "tomato sauce"], ["rice", "beans", "corn"], ["tuna", "olive oil", "vinegar"]]),
        ("dinner", [["salt", "pepper", "spices"]]),
        ("sweet", [["pancake mix", "maple syrup", "flour", "sugar"], ["cereal", "honey"]]),
        ("sweet", [["bread", "jam"], ["candy"]]),
        ("drink", [["coffee", "tea"]]),
    ),
    "container": _t(
        "container",
        ("tin", [["beans", "corn", "tuna"], ["coffee", "tea", "candy"]]),
        ("bottle", [["olive oil", "vinegar", "maple syrup"], ["honey", "jam", "tomato sauce"]]),
        ("bag", [["flour", "sugar", "rice", "pasta"], ["bread", "cereal", "pancake mix"]]),
        ("shaker", [["salt", "pepper", "spices"]]),
    ),
    "time of day": _t(
        "time of day",
        ("morning", [["coffee", "tea", "sugar"], ["cereal", "bread", "jam", "honey"]]),
        ("morning", [["pancake mix", "maple syrup"]]),
        ("evening", [["pasta", "rice", "tomato sauce", "tuna"], ["beans", "corn"]]),
        ("evening", [["olive oil", "vinegar", "salt", "pepper", "spices"], ["flour", "candy"]]),
    ),
}
TASTE_WEIGHTS = {"cuisine": 0.3, "shelf life": 0.15, "cooked together": 0.25, "container": 0.15,
                 "time of day": 0.15}
check_tastes(TASTES, SURVEY_OBJECTS)

N_USERS = 1284
N_SURVEYED_PAIRS = 179
RATINGS_PER_USER = (30, 40)
# The answer model (see the module docstring); the crowd's class shares come out near 54 / 25 / 21 %.
ANSWER = {
    "blend": (0.55, 1.0),      # weight of a person's main taste, uniform; the rest is a second taste
    "pair_sd": 0.12,           # shared pair effect
    "lean_sd": 0.1,            # person's tendency to rate pairs high or low
    "noise_scale": (0.13, 0.28),  # logistic noise scale per person, uniform
    "careless": (0.04, 0.2),   # per-person share of answers given at random
    # answer styles: (share, lower threshold, width of the maybe band)
    "styles": ((0.3, 0.22, 0.06), (0.45, 0.2, 0.45), (0.25, 0.12, 0.75)),
}


@dataclass(frozen=True)
class Crowd:
    """Survey `records` (user, a, b, rating), the surveyed `pairs`, and the noise-free `oracle` ratings."""

    records: list[tuple[str, str, str, float]]
    pairs: list[tuple[str, str]]
    oracle: dict[tuple[str, tuple[str, str]], float]


def _affinity(taste: Taste, objects: list[str]) -> np.ndarray:
    fine, coarse, _ = taste.labels(objects)
    return np.where(fine[:, None] == fine[None, :], 1.0, np.where(coarse[:, None] == coarse[None, :], 0.5, 0.0))


def crowd(seed: int = 0, n_users: int = N_USERS, answer: dict | None = None) -> Crowd:
    """The pantry crowd generated from `seed` (all synthetic); `answer` overrides entries of ANSWER."""
    unknown = set(answer or {}) - set(ANSWER)
    if unknown:
        raise InputError(f"unknown answer-model settings {sorted(unknown)} (known: {', '.join(ANSWER)})")
    cfg = {**ANSWER, **(answer or {})}
    rng = np.random.default_rng([seed, 2024])
    objects = sorted(SURVEY_OBJECTS)
    all_pairs = list(combinations(range(len(objects)), 2))
    keep = np.sort(rng.choice(len(all_pairs), size=N_SURVEYED_PAIRS, replace=False))
    pairs = [all_pairs[i] for i in keep]
    pa = np.array([a for a, _ in pairs])
    pb = np.array([b for _, b in pairs])
    weight = rng.gamma(2.0, 1.0, size=len(pairs)) + 0.3
    weight /= weight.sum()
    pair_effect = rng.normal(0, cfg["pair_sd"], size=len(pairs))
    names = list(TASTE_WEIGHTS)
    taste_p = np.array([TASTE_WEIGHTS[n] for n in names])
    affinity = {n: _affinity(TASTES[n], objects)[pa, pb] for n in names}
    styles = cfg["styles"]
    style_p = np.array([s[0] for s in styles])
    lo, hi = RATINGS_PER_USER
    records, oracle = [], {}
    for j in range(n_users):
        user = f"shopper_{j + 1:04d}"
        main, second = rng.choice(len(names), size=2, replace=False, p=taste_p)
        w = rng.uniform(*cfg["blend"])
        blended = w * affinity[names[main]] + (1 - w) * affinity[names[second]]
        count = int(rng.integers(lo, hi + 1))
        asked = rng.choice(len(pairs), size=count, replace=False, p=weight)
        _, low, band = styles[rng.choice(len(styles), p=style_p)]
        low = low + rng.normal(0, 0.04)
        high = low + band * rng.uniform(0.7, 1.3)
        centre = blended[asked] + pair_effect[asked] + rng.normal(0, cfg["lean_sd"])
        sense = centre + rng.logistic(0, rng.uniform(*cfg["noise_scale"]), size=count)
        classify = lambda s: np.where(s < low, 0.0, np.where(s < high, 0.5, 1.0))  # noqa: E731
        rating = classify(sense)
        careless = rng.random(count) < rng.uniform(*cfg["careless"])
        rating[careless] = rng.choice([0.0, 0.5, 1.0], size=int(careless.sum()))
        for q, r, o in zip(asked, rating, classify(centre)):
            key = (objects[pa[q]], objects[pb[q]])
            records.append((user, key[0], key[1], float(r)))
            oracle[(user, key)] = float(o)
    return Crowd(records, [(objects[a], objects[b]) for a, b in pairs], oracle)
