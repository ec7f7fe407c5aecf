"""The synthetic toys scenario: 15 participants' box arrangements of 26 toys and the bootstrapped matrix."""

from __future__ import annotations

import numpy as np

from tidyplan.scenarios.tastes import Taste, check_tastes, move_objects, partition_to

PLUSH = ["teddy bear", "plush rabbit", "plush dog", "plush elephant"]
FIGURES = ["superhero figure", "robot figure", "knight figure", "pirate figure"]
VEHICLES = ["toy car", "toy truck", "race car", "fire truck"]
BOOKS = ["picture book", "comic book", "puzzle book"]
# Building blocks: name -> (size, colour, function).
BLOCKS = {
    "small red brick": ("small", "red", "brick"),
    "large red brick": ("large", "red", "brick"),
    "small blue brick": ("small", "blue", "brick"),
    "large blue brick": ("large", "blue", "brick"),
    "large yellow brick": ("large", "yellow", "brick"),
    "red wheel block": ("small", "red", "vehicle"),
    "blue car base block": ("large", "blue", "vehicle"),
    "yellow window block": ("small", "yellow", "misc"),
    "red door block": ("large", "red", "misc"),
}
TOYS = PLUSH + FIGURES + ["ball"] + VEHICLES + ["flashlight"] + BOOKS + list(BLOCKS)
BOXES = [f"box_{i}" for i in range(1, 7)]
N_PARTICIPANTS = 15
# Paper: four people used four boxes, seven used five, four used all six.
BOXES_USED = [4] * 4 + [5] * 7 + [6] * 4
# Paper: 78 of each participant's 325 ratings sampled, 50 times per participant -> 325 x 750.
BOOTSTRAP_SAMPLE = 78
BOOTSTRAP_REPEATS = 50

# Mean number of toys a participant files differently from their taste (personal quirks).
PERSONAL_MOVES = 0.8

# How people file everything but the blocks: (family, fine groups) per coarse group.
OTHER_STYLES = {
    "by kind": [("soft", [PLUSH]), ("figure", [FIGURES]), ("move", [VEHICLES, ["ball"]]),
                ("quiet", [BOOKS, ["flashlight"]])],
    "characters together": [("figure", [PLUSH, FIGURES]), ("move", [VEHICLES + ["ball"]]),
                            ("quiet", [BOOKS + ["flashlight"]])],
    "play time": [("soft", [PLUSH, ["picture book", "flashlight"]]), ("figure", [FIGURES, ["comic book"]]),
                  ("move", [VEHICLES, ["ball"]]), ("quiet", [["puzzle book"]])],
    "outdoor and indoor": [("move", [VEHICLES + ["ball", "flashlight"]]), ("soft", [PLUSH]),
                           ("figure", [FIGURES]), ("quiet", [BOOKS])],
    "big and small": [("big", [["teddy bear", "plush elephant", "toy truck", "fire truck", "ball"]]),
                      ("small", [["plush rabbit", "plush dog", "toy car", "race car"], FIGURES, ["flashlight"]]),
                      ("quiet", [BOOKS])],
}


def _by(attribute: int) -> list[list[str]]:
    values = list(dict.fromkeys(v[attribute] for v in BLOCKS.values()))
    return [[b for b, v in BLOCKS.items() if v[attribute] == value] for value in values]


# How people file the blocks (paper, Fig. toys: all blocks in one box; split by function; ...).
BLOCK_STYLES = {
    "all blocks together": [("block", [list(BLOCKS)])],
    "blocks by function": [("block", [g]) for g in _by(2)],
    "blocks by colour": [("block", [g]) for g in _by(1)],
    "blocks by size": [("block", [g]) for g in _by(0)],
}
BLOCK_STYLE_COUNTS = {"all blocks together": 5, "blocks by function": 4, "blocks by colour": 3,
                      "blocks by size": 3}


def taste(other: str, blocks: str) -> Taste:
    """The toys taste that files non-blocks by `other` and blocks by `blocks`."""
    groups = OTHER_STYLES[other] + BLOCK_STYLES[blocks]
    return Taste(f"{other}, {blocks}", tuple((f, tuple(tuple(x) for x in fines)) for f, fines in groups))


for _o in OTHER_STYLES:
    for _b in BLOCK_STYLES:
        check_tastes({"t": taste(_o, _b)}, TOYS)


def participants(seed: int = 0) -> tuple[list[dict[str, list[str]]], list[str]]:
    """15 synthetic participants' box arrangements (4-6 of box_1..box_6) and each one's taste name."""
    rng = np.random.default_rng([seed, 26])
    styles = [s for s, n in BLOCK_STYLE_COUNTS.items() for _ in range(n)]
    styles = [styles[i] for i in rng.permutation(len(styles))]
    arrangements, names = [], []
    for k, blocks in zip(rng.permutation(BOXES_USED), styles):
        other = list(OTHER_STYLES)[rng.integers(len(OTHER_STYLES))]
        t = taste(other, blocks)
        groups = move_objects(partition_to(t, int(k), rng), int(rng.poisson(PERSONAL_MOVES)), rng)
        boxes = sorted((str(b) for b in rng.choice(BOXES, size=len(groups), replace=False)), key=BOXES.index)
        arrangements.append({b: sorted(g) for b, g in zip(boxes, groups)})
        names.append(t.name)
    return arrangements, names


def bootstrap_records(arrangements, seed: int = 0, sample: int = BOOTSTRAP_SAMPLE,
                      repeats: int = BOOTSTRAP_REPEATS):
    """Records `(user, a, b, rating)` of the bootstrapped matrix: `repeats` draws of `sample` ratings each."""
    from tidyplan.preferences.ratings import probes_from_arrangement

    rng = np.random.default_rng([seed, 750])
    records = []
    for p, arrangement in enumerate(arrangements):
        column = sorted(probes_from_arrangement(arrangement).items())
        for r in range(repeats):
            user = f"participant_{p + 1:02d}#{r + 1:02d}"
            for i in rng.choice(len(column), size=sample, replace=False):
                (a, b), rating = column[i]
                records.append((user, a, b, rating))
    return records


def bootstrap_ratings(arrangements, seed: int = 0, sample: int = BOOTSTRAP_SAMPLE,
                      repeats: int = BOOTSTRAP_REPEATS):
    """The bootstrapped matrix as Ratings: the same as `Ratings.from_records(bootstrap_records(...))`
    (same pair and user order), without re-checking the names and values we generated (6x faster)."""
    from tidyplan.preferences.ratings import Ratings

    pairs: dict = {}
    users: dict = {}
    rows, cols, values = [], [], []
    for user, a, b, rating in bootstrap_records(arrangements, seed, sample, repeats):
        rows.append(pairs.setdefault((a, b), len(pairs)))
        cols.append(users.setdefault(user, len(users)))
        values.append(float(rating))
    return Ratings(list(pairs), list(users), rows, cols, values)
