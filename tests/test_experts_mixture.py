"""The expert prediction and the mixture follow the paper's equations on a tiny example."""

import math

import numpy as np
import pytest

from tidyplan.preferences.experts.expert import Expert, expert_predictions
from tidyplan.preferences.experts.mixture import MixtureOfExperts
from tidyplan.preferences.experts.yaml_tree import parse_yaml_hierarchy

# rho: x~y 0.5, new~x 0.5, new~y 0.5, everything with z 0 (depths: categories 1, leaves 2)
E1 = parse_yaml_hierarchy("name: e1\ntree:\n  root:\n    a: [x, y, new]\n    b: [z]\n")
# a second opinion: new is filed beside z
E2 = parse_yaml_hierarchy("name: e2\ntree:\n  root:\n    a: [x, y]\n    b: [z, new]\n")
KNOWN = {("x", "y"): 1.0, ("x", "z"): 0.5, ("y", "z"): 0.0}


def paper_equation(rho, known, new, k):
    """r(o*, o_k) = rho_*k + sum_l rho_*l (r(o_l, o_k) - rho_lk) / sum_l rho_*l, l with r(o_l, o_k) known."""
    ls = [l for (a, b) in known for l in (a, b) if k in (a, b) and l != k]
    num = sum(rho(new, l) * (known[tuple(sorted((l, k)))] - rho(l, k)) for l in ls)
    den = sum(rho(new, l) for l in ls)
    return rho(new, k) + num / den


def test_expert_prediction_is_the_papers_equation():
    e = Expert("e1", E1)
    m = MixtureOfExperts([e]).fit(KNOWN, ["new"])
    got = m.predict_experts([("new", "z"), ("new", "x")])[0]
    # by hand: (new, z) = 0 + (0.5*(0.5-0) + 0.5*(0-0)) / 1 = 0.25 ; (new, x) = 0.5 + 0.5*(1-0.5)/0.5 = 1
    assert got == pytest.approx([0.25, 1.0])
    rho = lambda a, b: e.similarity(a, b)  # noqa: E731
    assert got == pytest.approx([paper_equation(rho, KNOWN, "new", "z"), paper_equation(rho, KNOWN, "new", "x")])


def test_confidence_is_exp_of_leave_one_out_error_and_zeroed_below_threshold():
    e = Expert("e1", E1)
    m = MixtureOfExperts([e]).fit(KNOWN, ["new"])
    # leave-one-out on the user's ratings: (x,y) abstains (all weights 0), (x,z) -> 0 (err .5), (y,z) -> .5 (err .5)
    assert m.errors_[0] == pytest.approx(0.5)
    assert m.weights_[0] == pytest.approx(math.exp(-0.5))  # 0.607, just above the paper's 0.6
    assert MixtureOfExperts([e], confidence_threshold=0.61).fit(KNOWN, ["new"]).weights_[0] == 0.0


def test_mixture_is_the_confidence_weighted_mean_of_experts():
    e1, e2 = Expert("e1", E1), Expert("e2", E2)
    m = MixtureOfExperts([e1, e2], confidence_threshold=0.0).fit(KNOWN, ["new"])
    pairs = [("new", "x"), ("new", "y"), ("new", "z")]
    P = m.predict_experts(pairs)
    w = m.weights_
    for j in range(len(pairs)):
        ok = ~np.isnan(P[:, j])
        expected = np.sum(w[ok] * P[ok, j]) / np.sum(w[ok])
        assert m.predict(pairs)[j] == pytest.approx(np.clip(expected, 0, 1))


def test_expert_abstains_when_the_new_object_is_unknown_or_unlike_everything():
    far = parse_yaml_hierarchy("tree:\n  root:\n    a: [x, y]\n    b: [z]\n    c: [new]\n")
    m = MixtureOfExperts([Expert("far", far), Expert("none", E1)]).fit(KNOWN, ["new", "unknown thing"])
    assert np.isnan(m.predict_experts([("new", "x")])[0, 0])  # all rho(new, l) = 0 < 0.4
    assert np.isnan(m.predict([("unknown thing", "x")])[0])  # nobody can ground it


def test_both_objects_known_but_never_rated_together_uses_both_similarities():
    # the paper's example: {sugar, coffee} from {flour, coffee} and {sugar, tea}
    h = parse_yaml_hierarchy("tree:\n  shop:\n    baking: [sugar, flour]\n    drinks: [coffee, tea]\n")
    known = {("coffee", "flour"): 0.0, ("sugar", "tea"): 1.0, ("flour", "sugar"): 1.0, ("coffee", "tea"): 1.0}
    e = Expert("h", h)
    objs = ["coffee", "flour", "sugar", "tea"]
    S = e.similarity_matrix(objs)
    R = np.full((4, 4), np.nan)
    for (a, b), r in known.items():
        R[objs.index(a), objs.index(b)] = R[objs.index(b), objs.index(a)] = r
    P = expert_predictions(S, R)
    # rho(sugar,coffee)=0; terms: rho(sugar,flour)=.5 * (r(flour,coffee)=0 - 0) and rho(coffee,tea)=.5 * (r(sugar,tea)=1 - 0)
    assert P[objs.index("sugar"), objs.index("coffee")] == pytest.approx((0.5 * 0 + 0.5 * 1) / 1.0)
