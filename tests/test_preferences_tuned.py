"""Our engine (tidyplan.preferences.tuned) and the second synthetic crowd it is measured on."""

import numpy as np
import pytest

from tidyplan.errors import InputError
from tidyplan.preferences import PreferenceModel, Ratings
from tidyplan.preferences.selection import macro_f
from tidyplan.preferences.tuned import TunedPreferenceModel, best_cutoffs
from tidyplan.scenarios import pantry


def test_best_cutoffs_recover_the_classes_of_separable_predictions():
    rng = np.random.default_rng(0)
    truth = rng.choice([0.0, 0.5, 1.0], size=600)
    # predictions of each class in its own band, shifted so that nearest rounding would be wrong
    pred = np.where(truth == 0, rng.uniform(0.0, 0.3, 600), np.where(truth == 0.5, rng.uniform(0.32, 0.42, 600),
                                                                      rng.uniform(0.45, 0.7, 600)))
    (lo, hi), score = best_cutoffs(truth, pred, (0.0, 0.5, 1.0))
    assert score == pytest.approx(1.0) and 0.29 < lo <= 0.32 and 0.41 < hi <= 0.45
    classes = np.array([0.0, 0.5, 1.0])[np.searchsorted([lo, hi], pred, side="right")]
    assert macro_f(truth, classes) == pytest.approx(1.0)
    (cut,), score2 = best_cutoffs(truth[truth != 0.5], pred[truth != 0.5], (0.0, 1.0))
    assert score2 == pytest.approx(1.0) and 0.29 < cut <= 0.45
    with pytest.raises(ValueError):
        best_cutoffs(truth, pred, (0.0, 0.25, 0.5, 1.0))


@pytest.fixture(scope="module")
def crowd():
    c = pantry.crowd(seed=3, n_users=400)
    return c, Ratings.from_records(c.records)


def test_pantry_crowd_is_seeded_synthetic_and_has_an_oracle(crowd):
    c, ratings = crowd
    again = pantry.crowd(seed=3, n_users=400)
    assert again.records == c.records and len(c.oracle) == len(c.records)
    shares = np.bincount((ratings.values * 2).astype(int)) / len(ratings)
    assert 0.4 < shares[0] < 0.65 and 0.15 < shares[1] < 0.35 and 0.1 < shares[2] < 0.35
    assert all(30 <= n <= 40 for n in np.bincount(ratings.cols))
    with pytest.raises(InputError, match="noise"):
        pantry.crowd(seed=0, n_users=5, answer={"noise": 1})


def test_tuned_model_learns_cutoffs_and_shrinks_new_users(crowd):
    _, ratings = crowd
    tuned = TunedPreferenceModel(seed=1).fit(ratings)
    paper = PreferenceModel(seed=1).fit(ratings)
    # the same factorisation underneath (the paper's objective), plus what was learned on top
    assert np.allclose(tuned.pair_bias_, paper.pair_bias_) and tuned.user_reg_ == 0.5
    assert set(tuned.cutoffs_) == {4, 8, 12, 16, 20}
    assert all(0 <= lo < hi <= 1 for lo, hi in tuned.cutoffs_.values())
    probes = dict(list(ratings.user_ratings(ratings.users[0]).items())[:12])
    b_tuned, t_tuned = tuned.fit_new_user(probes)
    b_paper, t_paper = paper.fit_new_user(probes)
    assert np.linalg.norm(t_tuned) < np.linalg.norm(t_paper)  # the user ridge shrinks the factors
    values = np.array([0.0, 0.2, 0.3, 0.5, 0.7, 0.9, 1.0])
    classes = tuned.classify(values, (0.0, 0.5, 1.0), n_probes=12)
    assert set(classes) <= {0.0, 0.5, 1.0} and np.all(np.diff(classes) >= 0)
    # classes other than the fitted ones: nearest rounding
    assert list(tuned.classify(np.array([0.2, 0.8]), (0.0, 1.0))) == [0.0, 1.0]


def test_tuned_model_can_choose_its_user_ridge(crowd):
    _, ratings = crowd
    model = TunedPreferenceModel(user_reg=None, user_regs=(0.05, 1.0), probe_counts=(12,)).fit(ratings)
    assert model.user_reg_ in (0.05, 1.0) and set(model.cutoffs_) == {12}
    with pytest.raises(InputError, match="user_reg"):
        TunedPreferenceModel(user_reg=0.0).fit(ratings)
