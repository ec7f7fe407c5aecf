"""The new-object experiments run from the registry and show the paper's claims on our data."""

import math

import numpy as np
import pytest

from tidyplan.experiments import EXPERIMENTS
from tidyplan.preferences.experts.extend import extend_ratings, unrated_pairs
from tidyplan.preferences.experts.registry import resolve_experts
from tidyplan.scenarios import load_scenario


@pytest.fixture(scope="module")
def toys():
    return load_scenario("toys", seed=0)


def test_mixture_beats_similarity_only_baselines_on_new_toys(toys):
    result = EXPERIMENTS["new-toys"](toys, users_per_object=20, quiet=True)
    mean = result.data["mean"]
    baselines = [v for m, v in mean.items() if m.endswith("'")]
    assert mean["E*"] > max(baselines)  # using the user's own ratings of similar pairs helps
    assert result.data["box"]["correct"] > 0.5 and result.plots
    # --protocol paper (the default): the participants' full columns, the paper's placement settings
    assert result.config["user_columns"] == 15 and result.config["placement"]["confidence_threshold"] == 0.6


def test_extended_matrix_gets_rows_for_the_new_object():
    scenario = load_scenario("groceries", seed=0)
    small = scenario.ratings.subset_users(scenario.ratings.users[:60])
    ext = extend_ratings(small, resolve_experts(["groceries"]), new_objects=["cake mix"])
    assert len(ext.ratings.pairs) > len(small.pairs)
    assert any("cake mix" in p for p in ext.new_pairs)
    assert set(small.pairs) <= set(ext.ratings.pairs) and ext.ratings.users == small.users
    assert set(np.unique(ext.ratings.values)) <= {0.0, 0.5, 1.0}  # generated like survey answers
    # the survey's own ratings are kept as they were
    u = small.users[0]
    assert {p: v for p, v in ext.ratings.user_ratings(u).items() if p in set(small.pairs)} == small.user_ratings(u)
    assert not set(unrated_pairs(ext.ratings)) & set(ext.new_pairs)


@pytest.mark.slow
def test_new_object_predictions_improve_with_users_who_rated_it():
    result = EXPERIMENTS["new-object-users"](None, runs=1, quiet=True, protocol="ours")
    cf = result.data["overall"]["CF"]
    assert math.isnan(cf[0]) and cf[-1] > cf[1]


@pytest.mark.slow
def test_shelving_trains_on_the_extended_matrix():
    result = EXPERIMENTS["shelving-experts"](None, runs=1, quiet=True, protocol="ours")
    assert result.experiment == "shelving-experts" and "extend" in result.config["training"]
