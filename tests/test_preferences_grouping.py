"""Probing, spectral grouping with the eigengap, placing among fixed containers, baselines: the paper's claims."""

from itertools import combinations

import numpy as np
import pytest

from tidyplan.errors import InputError, UnknownObjectError
from tidyplan.preferences import PreferenceModel, Ratings, pair_key, probes_from_arrangement
from tidyplan.preferences.baselines import BASELINES, PairMeanModel, random_container
from tidyplan.preferences.grouping import (arrange, assignment_from_groups, eigengap_estimate, place,
                                          rating_graph, spectral_partition)
from tidyplan.preferences.probing import PROBING, ProbeSession, cluster_pairs, random_probes, select_probes

OBJECTS = ["salt", "pepper", "spices", "vinegar", "pasta", "rice", "corn", "beans", "tea", "coffee", "sugar", "flour"]
# Two organising tastes over the same twelve things (synthetic).
TASTES = {
    "by use": [["salt", "pepper", "spices", "vinegar"], ["pasta", "rice", "corn", "beans"],
               ["tea", "coffee", "sugar", "flour"]],
    "by form": [["salt", "sugar", "flour", "spices"], ["pepper", "tea", "coffee"], ["pasta", "rice"],
                ["corn", "beans", "vinegar"]],
}


def same_box(taste):
    where = {o: i for i, g in enumerate(TASTES[taste]) for o in g}
    return lambda a, b: 1.0 if where[a] == where[b] else 0.0


def crowd(n_users=240, per_user=30, flip=0.08, seed=0) -> Ratings:
    """A synthetic survey: half the crowd follows each taste, rates a random subset, answers noisily."""
    rng = np.random.default_rng(seed)
    pairs = list(combinations(OBJECTS, 2))
    records = []
    for u in range(n_users):
        taste = list(TASTES)[u % 2]
        together = same_box(taste)
        for i in rng.choice(len(pairs), per_user, replace=False):
            a, b = pairs[i]
            r = together(a, b)
            if rng.random() < flip:
                r = 1.0 - r
            records.append((f"{taste} {u}", a, b, r))
    return Ratings.from_records(records)


@pytest.fixture(scope="module")
def model():
    return PreferenceModel(k=3, reg=0.01, seed=0).fit(crowd())


def as_sets(groups):
    return {frozenset(g) for g in groups}


@pytest.mark.parametrize("taste", list(TASTES))
def test_a_user_of_one_taste_gets_that_tastes_arrangement_back(model, taste):
    # The user shows how she keeps 7 of the 12 things; the robot arranges all 12 for her.
    shown = ["salt", "pepper", "pasta", "rice", "tea", "sugar", "corn"]
    arrangement = {f"shelf_{i}": [o for o in g if o in shown] for i, g in enumerate(TASTES[taste])}
    probes = probes_from_arrangement(arrangement)
    rating = model.rating_function(probes)
    groups = arrange(OBJECTS, rating, max_containers=6, seed=0)
    assert as_sets(groups) == as_sets(TASTES[taste])


def test_eigengap_picks_the_number_of_groups_and_fewer_containers_merge(model):
    rating = same_box("by form")
    result = spectral_partition(rating_graph(OBJECTS, rating), max_containers=6)
    assert result.estimated == 4 and result.used == 4
    assert np.allclose(result.eigenvalues[:4], 0.0, atol=1e-9)  # four components: four zero eigenvalues
    fewer = arrange(OBJECTS, rating, max_containers=2, seed=0)
    assert len(fewer) == 2  # only two containers: all are used, groups merge whole
    for group in TASTES["by form"]:
        assert any(set(group) <= set(g) for g in fewer)


def test_conflicting_preferences_still_give_a_partition():
    # pasta-rice and pasta-sauce liked, rice-sauce not: the paper's example of inconsistent ratings.
    liked = {pair_key("pasta", "rice"): 0.9, pair_key("pasta", "tomato sauce"): 0.9,
             pair_key("rice", "tomato sauce"): 0.1, pair_key("tea", "coffee"): 1.0}
    objects = ["pasta", "rice", "tomato sauce", "tea", "coffee"]
    groups = arrange(objects, lambda a, b: liked.get(pair_key(a, b), 0.0), max_containers=6)
    assert sorted(o for g in groups for o in g) == sorted(objects)
    assert {"tea", "coffee"} in [set(g) for g in groups]


def test_isolated_objects_get_containers_of_their_own():
    objects = ["a", "b", "c", "d"]
    rating = lambda x, y: 1.0 if {x, y} == {"a", "b"} else 0.0  # noqa: E731
    assert as_sets(arrange(objects, rating, 6)) == {frozenset("ab"), frozenset("c"), frozenset("d")}
    assert eigengap_estimate(np.array([0.0])) == 1
    assert arrange(["only"], rating, 3) == [["only"]]


def test_same_seed_same_arrangement(model):
    rating = model.rating_function({pair_key("salt", "pepper"): 1.0, pair_key("salt", "tea"): 0.0})
    assert arrange(OBJECTS, rating, 5, seed=3) == arrange(OBJECTS, rating, 5, seed=3)


def test_place_puts_new_objects_with_their_kind_and_keeps_containers():
    rating = same_box("by use")
    fixed = {"shelf_1": ["salt", "pepper"], "shelf_2": ["pasta", "rice"], "shelf_3": ["tea"], "shelf_4": []}
    placed = place(["spices", "corn", "coffee", "sugar"], fixed, rating)
    assert placed == {"spices": "shelf_1", "corn": "shelf_2", "coffee": "shelf_3", "sugar": "shelf_3"}
    assert fixed["shelf_1"] == ["salt", "pepper"]  # the caller's arrangement is not modified


def test_place_opens_an_empty_container_for_objects_nobody_wants():
    rating = same_box("by use")
    fixed = {"shelf_1": ["salt", "pepper"], "shelf_2": [], "shelf_3": []}
    placed = place(["tea", "coffee", "pasta"], fixed, rating)
    assert placed["tea"] == placed["coffee"] != "shelf_1"
    assert placed["pasta"] not in {"shelf_1", placed["tea"]}
    with pytest.raises(InputError, match="already in container 'shelf_1'"):
        place(["salt"], fixed, rating)
    with pytest.raises(InputError, match="no containers"):
        place(["salt"], {}, rating)


def test_groups_take_the_names_of_the_containers_they_overlap():
    previous = {"shelf_a": ["salt", "pepper"], "shelf_b": ["tea"]}
    out = assignment_from_groups([["tea", "coffee"], ["salt", "pepper", "spices"], ["rice"]], previous=previous)
    assert out == {"tea": "shelf_b", "coffee": "shelf_b", "salt": "shelf_a", "pepper": "shelf_a",
                   "spices": "shelf_a", "rice": "container_1"}


def test_active_probes_cover_the_spread_of_pair_factors(model):
    chosen = select_probes(model, 8, seed=0)
    assert len(chosen) == len(set(chosen)) == 8
    labels = cluster_pairs(model, 8, model.pairs_, seed=0)
    by_pair = dict(zip(model.pairs_, labels))
    assert len({by_pair[p] for p in chosen}) == 8  # one pair per k-means cluster
    assert select_probes(model, 8, seed=0) == chosen  # seeded
    only = model.pairs_[:5]
    assert sorted(select_probes(model, 8, candidates=only)) == sorted(only)
    assert len(random_probes(model, 8, seed=1)) == 8 and set(PROBING) == {"active", "random"}
    with pytest.raises(UnknownObjectError):
        select_probes(model, 2, candidates=[("salt", "unobtainium"), ("salt", "tea"), ("tea", "rice")])


def test_probe_session_asks_new_pairs_each_round_and_learns_the_user(model):
    truth = same_box("by form")
    session = ProbeSession(model, "active", seed=0)
    for _ in range(4):
        pairs = session.next_pairs(3)
        assert len(pairs) == 3 and not set(pairs) & set(session.probes)
        session.answer_all({p: truth(*p) for p in pairs})
    assert len(session.probes) == 12
    pred = model.predict_new_user(session.probes, model.pairs_)
    exact = np.array([truth(*p) for p in model.pairs_])
    assert np.mean(np.abs(np.round(pred) - exact)) < 0.1


def test_pair_mean_baseline_ignores_the_user(model):
    ratings = crowd()
    base = PairMeanModel().fit(ratings)
    pair = pair_key("salt", "pepper")
    user_col = ratings.cols[ratings.rows == ratings.pair_index[pair]]
    values = ratings.values[ratings.rows == ratings.pair_index[pair]]
    assert base.predict_new_user({pair_key("salt", "tea"): 1.0}, [pair])[0] == pytest.approx(values.mean())
    assert len(user_col) > 0
    rating = base.rating_function({pair: 0.0})
    assert rating("salt", "pepper") == 0.0  # a probe is known, not predicted
    # Two tastes disagree on salt-pepper: the mean sits between them, CF follows the user.
    assert 0.2 < values.mean() < 0.8
    cf = model.predict_new_user(probes_from_arrangement({"a": ["salt", "spices"], "b": ["pepper", "tea"]}), [pair])
    assert cf[0] < 0.3
    assert set(BASELINES) == {"Baseline-I", "Baseline-II", "Baseline-III"}


def test_random_container_baseline_is_seeded_and_uses_given_containers():
    a = random_container(OBJECTS, ["s1", "s2", "s3"], seed=4)
    assert a == random_container(OBJECTS, ["s1", "s2", "s3"], seed=4)
    assert set(a) == set(OBJECTS) and set(a.values()) <= {"s1", "s2", "s3"}


def test_random_probe_session_and_bad_requests(model):
    session = ProbeSession(model, "random", candidates=model.pairs_[:10], seed=1)
    asked = []
    while True:
        pairs = session.next_pairs(4)
        if not pairs:
            break
        asked += pairs
        session.answer_all({p: 0 for p in pairs})
    assert sorted(asked) == sorted(model.pairs_[:10])  # every candidate once, then nothing more
    with pytest.raises(InputError, match="unknown probing strategy"):
        ProbeSession(model, "clever")
    with pytest.raises(InputError, match="at least 1"):
        select_probes(model, 0)
