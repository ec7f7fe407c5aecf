"""The synthetic scenarios have the shape of the paper's data: sizes, rating shares, containers used."""

from __future__ import annotations

import collections

import numpy as np
import pytest

from tidyplan.errors import InputError
from tidyplan.preferences import Ratings
from tidyplan.scenarios import groceries as g
from tidyplan.scenarios import toys as t
from tidyplan.scenarios.tastes import partition_to


@pytest.fixture(scope="module")
def survey():
    return g.survey_records(seed=0)


def test_groceries_survey_has_the_papers_size(survey):
    records, pairs = survey
    users = collections.Counter(r[0] for r in records)
    per_pair = collections.Counter((r[1], r[2]) for r in records)
    assert len(users) == 1284
    assert len(pairs) == len(per_pair) == 179
    assert min(users.values()) >= 28 and max(users.values()) <= 36
    assert abs(len(records) - g.PAPER_RATINGS) < 0.03 * g.PAPER_RATINGS
    assert {o for p in per_pair for o in p} == set(g.SURVEY_OBJECTS)
    assert g.NEW_OBJECT not in {o for p in per_pair for o in p}  # nobody rated cake mix


def test_groceries_rating_shares_are_near_the_papers(survey):
    records, _ = survey
    counts = collections.Counter(r[3] for r in records)
    shares = {name: counts[v] / len(records) for name, v in (("no", 0.0), ("maybe", 0.5), ("yes", 1.0))}
    print("synthetic groceries shares:", {k: round(v, 3) for k, v in shares.items()}, "paper:", g.PAPER_SHARES)
    for name, paper in g.PAPER_SHARES.items():
        assert abs(shares[name] - paper) < 0.03, (name, shares[name], paper)


def test_groceries_crowd_disagrees_like_a_crowd(survey):
    """Several tastes: many pairs get both clear yes and clear no answers (multi-modal pairs)."""
    records, _ = survey
    by_pair = collections.defaultdict(list)
    for _, a, b, r in records:
        by_pair[(a, b)].append(r)
    split = [p for p, v in by_pair.items() if 0.2 < np.mean(np.array(v) == 1.0) and 0.2 < np.mean(np.array(v) == 0.0)]
    assert len(split) >= 10
    # Pairs that every taste files together (salt and pepper, ...) are rated high by nearly everyone.
    objects = sorted(g.SURVEY_OBJECTS)
    fines = [taste.labels(objects)[0] for taste in g.TASTES.values()]
    agreed = [(a, b) for a, b in by_pair if all(f[objects.index(a)] == f[objects.index(b)] for f in fines)]
    assert agreed and all(np.mean(by_pair[p]) > 0.7 for p in agreed)


def test_groceries_participants_use_four_to_six_shelves():
    arrangements = g.participants(seed=0)
    assert len(arrangements) == 15
    used = collections.Counter(len(a) for a in arrangements)
    assert used == {4: 4, 5: 3, 6: 8}
    for a in arrangements:
        assert set(a) <= set(g.SHELVES)
        placed = [o for objs in a.values() for o in objs]
        assert sorted(placed) == sorted(g.SHELF_OBJECTS) and all(a.values())


def test_same_seed_same_scenario_other_seed_other():
    assert g.survey_records(seed=3, n_users=50) == g.survey_records(seed=3, n_users=50)
    assert g.participants(seed=3) == g.participants(seed=3)
    assert g.survey_records(seed=3, n_users=50)[0] != g.survey_records(seed=4, n_users=50)[0]
    assert t.participants(seed=3) == t.participants(seed=3)
    assert t.participants(seed=3) != t.participants(seed=4)


def test_toys_participants_and_bootstrapped_matrix_match_the_paper():
    arrangements, tastes = t.participants(seed=0)
    assert len(arrangements) == 15
    assert collections.Counter(len(a) for a in arrangements) == {4: 4, 5: 7, 6: 4}
    for a in arrangements:
        assert sorted(o for objs in a.values() for o in objs) == sorted(t.TOYS) and set(a) <= set(t.BOXES)
    # Several block tastes are present, among them "all blocks in one box".
    assert len({name.split(", ")[1] for name in tastes}) == 4
    together = [a for a, name in zip(arrangements, tastes) if name.endswith("all blocks together")]
    assert any(set(t.BLOCKS) <= set(objs) for a in together for objs in a.values())
    records = t.bootstrap_records(arrangements, seed=0)
    users = collections.Counter(r[0] for r in records)
    assert len(users) == 750 and set(users.values()) == {78}
    assert len({(r[1], r[2]) for r in records}) == 325
    assert len(records) / (325 * 750) == pytest.approx(0.24, abs=0.005)  # 76 % missing
    # The scenario's fast builder gives exactly what the checked reader makes of the same records.
    fast, checked = t.bootstrap_ratings(arrangements, seed=0), Ratings.from_records(records)
    assert fast.pairs == checked.pairs and fast.users == checked.users
    for key in ("rows", "cols", "values"):
        assert np.array_equal(getattr(fast, key), getattr(checked, key))


def test_partition_to_reaches_every_container_count_and_rejects_impossible_ones():
    rng = np.random.default_rng(0)
    taste = t.taste("by kind", "blocks by colour")
    for k in range(1, 8):
        groups = partition_to(taste, k, rng)
        assert len(groups) == k and sorted(o for g_ in groups for o in g_) == sorted(t.TOYS)
    with pytest.raises(InputError):
        partition_to(taste, 0, rng)
