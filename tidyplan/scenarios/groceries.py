"""The synthetic groceries scenario: a crowdsourced shelf survey and 15 participants' shelf arrangements."""

from __future__ import annotations

from itertools import combinations

import numpy as np

from tidyplan.errors import InputError
from tidyplan.scenarios.tastes import Taste, check_tastes, deviate, move_objects, partition_to

SURVEY_OBJECTS = [
    "beans", "bread", "candy", "cereal", "coffee", "corn", "flour", "honey", "jam", "maple syrup",
    "olive oil", "pancake mix", "pasta", "pepper", "rice", "salt", "spices", "sugar", "tea",
    "tomato sauce", "tuna", "vinegar",
]
NEW_OBJECT = "cake mix"  # nobody in the survey rated it (the paper's experts filled its pairs)
SHELF_OBJECTS = [
    "cake mix", "flour", "sugar", "olive oil", "pepper", "salt", "spices", "vinegar", "cereal",
    "coffee", "tea", "corn", "pasta", "rice", "tomato sauce", "tuna", "beans",
]
SHELVES = [f"shelf_{i}" for i in range(1, 7)]

# Paper, Table "NoMaybeYes" and section VI-B: the survey's size and shape.
N_USERS = 1284
N_SURVEYED_PAIRS = 179
RATINGS_PER_USER = (28, 36)
PAPER_SHARES = {"no": 0.479, "maybe": 0.292, "yes": 0.229}
PAPER_RATINGS = 37597
# Paper: four participants used four shelves, three used five, eight used six.
SHELVES_USED = [4] * 4 + [5] * 3 + [6] * 8


def _t(name, *groups):
    return Taste(name, tuple((family, tuple(tuple(f) for f in fines)) for family, fines in groups))


TASTES: dict[str, Taste] = {
    "store aisle": _t(
        "store aisle",
        ("meal", [["beans", "corn", "tuna", "tomato sauce"], ["pasta", "rice"]]),
        ("sweet", [["flour", "sugar", "cake mix", "pancake mix"]]),
        ("sweet", [["cereal", "bread"], ["honey", "jam", "maple syrup"]]),
        ("drink", [["coffee", "tea"]]),
        ("season", [["salt", "pepper", "spices"], ["olive oil", "vinegar"]]),
        ("sweet", [["candy"]]),
    ),
    "meal": _t(
        "meal",
        ("morning", [["cereal", "honey", "jam", "maple syrup", "pancake mix", "bread"], ["coffee", "tea", "sugar"]]),
        ("baking", [["flour", "cake mix", "candy"]]),
        ("dinner", [["pasta", "rice", "tomato sauce"], ["beans", "corn", "tuna"]]),
        ("dinner", [["olive oil", "vinegar", "salt", "pepper", "spices"]]),
    ),
    "sweet or savoury": _t(
        "sweet or savoury",
        ("sweet", [["sugar", "honey", "jam", "maple syrup", "candy"], ["flour", "cake mix", "pancake mix", "cereal", "bread"]]),
        ("drink", [["coffee", "tea"]]),
        ("savoury", [["salt", "pepper", "spices", "olive oil", "vinegar"]]),
        ("savoury", [["pasta", "rice", "tomato sauce"], ["beans", "corn", "tuna"]]),
    ),
    "frequency of use": _t(
        "frequency of use",
        ("daily", [["coffee", "tea", "sugar", "bread", "cereal"], ["salt", "pepper", "olive oil"]]),
        ("weekly", [["pasta", "rice", "tomato sauce", "tuna"], ["honey", "jam", "spices", "beans"]]),
        ("rare", [["flour", "cake mix", "pancake mix", "maple syrup"], ["candy", "corn", "vinegar"]]),
    ),
    "packaging": _t(
        "packaging",
        ("can", [["beans", "corn", "tuna", "tomato sauce"]]),
        ("jar", [["honey", "jam", "maple syrup"], ["olive oil", "vinegar"]]),
        ("box", [["cereal", "pasta", "rice", "pancake mix", "cake mix"], ["flour", "sugar"], ["bread", "candy"]]),
        ("small", [["salt", "pepper", "spices"], ["coffee", "tea"]]),
    ),
}
# Share of the crowd whose main taste each is.
TASTE_WEIGHTS = {"store aisle": 0.34, "meal": 0.24, "sweet or savoury": 0.16, "frequency of use": 0.10,
                 "packaging": 0.16}

check_tastes(TASTES, SURVEY_OBJECTS + [NEW_OBJECT])

# The answer model. A person's sense of a pair is its affinity under their (personally deviated) taste,
# 1 / 0.5 / 0, plus their leaning and answer noise; they say "no" below their lower threshold, "yes"
# above the upper one and "maybe" in between. Crowd workers who are unsure answer "maybe" freely, so
# each person's maybe band has its own width; a few answer at random. Tuned so that the shares land
# near the paper's 47.9 / 29.2 / 22.9 % and, on the paper's protocol, CF and the pair-mean baselines
# land in the paper's range (the noise levels were tuned by hand against those two targets).
ANSWER = {
    "lean_sd": 0.08,          # person's tendency to rate pairs high or low
    "noise_sd": (0.08, 0.22),  # per-person answer noise, uniform in this range
    "low": 0.085,             # mean lower threshold
    "band": (0.15, 0.75),     # per-person width of the maybe band, uniform in this range
    "random_share": (0.0, 0.10),  # per-person share of answers given at random
    "lumpers": 0.4,           # share of people who think one level up (coarse groups together)
    "moves": 0.5,             # mean number of objects a person files differently from their taste
}


def _survey_pairs(rng: np.random.Generator) -> list[tuple[str, str]]:
    pairs = list(combinations(sorted(SURVEY_OBJECTS), 2))
    keep = np.sort(rng.choice(len(pairs), size=N_SURVEYED_PAIRS, replace=False))
    return [pairs[i] for i in keep]


def survey_records(seed: int = 0, n_users: int = N_USERS, answer: dict | None = None):
    """Synthetic survey answers `(user, a, b, rating)` (0 / 0.5 / 1) and the surveyed pairs, from `seed`.

    `answer` overrides entries of the answer model ANSWER (e.g. less noise for a crowd of clean tastes).
    """
    unknown = set(answer or {}) - set(ANSWER)
    if unknown:
        raise InputError(f"unknown answer-model settings {sorted(unknown)} (known: {', '.join(ANSWER)})")
    cfg = {**ANSWER, **(answer or {})}
    rng = np.random.default_rng(seed)
    objects = sorted(SURVEY_OBJECTS)
    index = {o: i for i, o in enumerate(objects)}
    pairs = _survey_pairs(rng)
    pa = np.array([index[a] for a, _ in pairs])
    pb = np.array([index[b] for _, b in pairs])
    # Some pairs were in more survey versions than others (paper: 81 to 526 ratings per pair).
    weight = rng.uniform(0.45, 1.6, size=len(pairs)) * np.where(rng.random(len(pairs)) < 0.1, 2.2, 1.0)
    weight /= weight.sum()
    names = list(TASTE_WEIGHTS)
    taste_p = np.array([TASTE_WEIGHTS[n] for n in names])
    labels = {n: TASTES[n].labels(objects) for n in names}
    lo, hi = RATINGS_PER_USER
    records = []
    for j in range(n_users):
        user = f"worker_{j + 1:04d}"
        fine, coarse, family = deviate(labels[names[rng.choice(len(names), p=taste_p)]],
                                       int(rng.poisson(cfg["moves"])), rng)
        if rng.random() < cfg["lumpers"]:  # thinks in bigger groups: one level up the taste
            fine, coarse = coarse, family
        count = min(hi, lo + int(rng.poisson(1.3)))
        asked = rng.choice(len(pairs), size=count, replace=False, p=weight)
        a, b = pa[asked], pb[asked]
        affinity = np.where(fine[a] == fine[b], 1.0, np.where(coarse[a] == coarse[b], 0.5, 0.0))
        sense = (affinity + rng.normal(0, cfg["lean_sd"])
                 + rng.normal(0, rng.uniform(*cfg["noise_sd"]), size=count))
        low = cfg["low"] + rng.normal(0, 0.05)
        high = low + rng.uniform(*cfg["band"])
        rating = np.where(sense < low, 0.0, np.where(sense < high, 0.5, 1.0))
        random = rng.random(count) < rng.uniform(*cfg["random_share"])
        rating[random] = rng.choice([0.0, 0.5, 1.0], size=int(random.sum()))
        records.extend((user, objects[x], objects[y], float(r)) for x, y, r in zip(a, b, rating))
    return records, pairs


def participants(seed: int = 0) -> list[dict[str, list[str]]]:
    """15 synthetic participants' arrangements of the 17 items on shelf_1..shelf_6 (4-6 shelves used)."""
    rng = np.random.default_rng([seed, 17])
    names = list(TASTE_WEIGHTS)
    taste_p = np.array([TASTE_WEIGHTS[n] for n in names])
    arrangements = []
    for k in rng.permutation(SHELVES_USED):
        taste = TASTES[names[rng.choice(len(names), p=taste_p)]].restricted(SHELF_OBJECTS)
        groups = move_objects(partition_to(taste, int(k), rng), int(rng.poisson(0.6)), rng)
        shelves = sorted((str(s) for s in rng.choice(SHELVES, size=len(groups), replace=False)),
                         key=SHELVES.index)
        arrangements.append({s: sorted(g) for s, g in zip(shelves, groups)})
    return arrangements
