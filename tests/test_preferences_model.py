"""The biased factorisation: exactly the paper's objective, minimised; planted structure recovered; new users."""

import numpy as np
import pytest
from scipy.optimize import minimize

from tidyplan.errors import InputError, UnknownObjectError
from tidyplan.preferences import ModelArrays, PreferenceModel, Ratings, objective, rmse
from tidyplan.preferences.engines import ENGINES, EngineError, fit_lbfgs, loss_and_gradient
from tidyplan.preferences.model import solve_new_user
from tidyplan.preferences.synthetic import planted_ratings


@pytest.fixture(scope="module")
def planted():
    # A quarter of the groceries survey's size keeps the suite fast; same per-user density.
    return planted_ratings(n_pairs=120, n_users=320, per_user=(28, 36), k=3, noise=0.05, seed=3)


def test_objective_regularises_each_parameter_once_per_rating():
    # Two users, two pairs, three ratings: pair 0 rated twice, user 0 rated twice.
    ratings = Ratings(pairs=[("a", "b"), ("a", "c")], users=["u", "v"], rows=[0, 0, 1], cols=[0, 1, 0],
                      values=[1.0, 0.0, 0.5])
    arrays = ModelArrays(pairs=(("a", "b"), ("a", "c")), users=("u", "v"), mu=0.5,
                         pair_bias=np.array([0.1, -0.2]), user_bias=np.array([0.3, 0.0]),
                         pair_factors=np.array([[1.0], [2.0]]), user_factors=np.array([[0.5], [-1.0]]), reg=0.2)
    e = [1.0 - (0.5 + 0.1 + 0.3 + 0.5), 0.0 - (0.5 + 0.1 + 0.0 - 1.0), 0.5 - (0.5 - 0.2 + 0.3 + 1.0)]
    penalty = sum([0.1 ** 2 + 0.3 ** 2 + 1.0 + 0.25,    # rating (pair 0, user u)
                   0.1 ** 2 + 0.0 ** 2 + 1.0 + 1.0,     # rating (pair 0, user v)
                   0.2 ** 2 + 0.3 ** 2 + 4.0 + 0.25])   # rating (pair 1, user u)
    assert objective(arrays, ratings) == pytest.approx(sum(x * x for x in e) + 0.1 * penalty, rel=1e-12)


def test_gradient_matches_finite_differences(planted):
    ratings = planted.ratings.subset_users(planted.ratings.users[:40])
    m, n = ratings.shape
    k = 2
    rng = np.random.default_rng(0)
    theta = rng.normal(0, 0.2, m + n + (m + n) * k)
    n_pair = np.bincount(ratings.rows, minlength=m).astype(float)
    n_user = np.bincount(ratings.cols, minlength=n).astype(float)
    args = (ratings, 0.4, k, 0.3, n_pair, n_user)
    _, grad = loss_and_gradient(theta, *args)
    for q in rng.choice(len(theta), 12, replace=False):
        step = np.zeros_like(theta)
        step[q] = 1e-6
        fd = (loss_and_gradient(theta + step, *args)[0] - loss_and_gradient(theta - step, *args)[0]) / 2e-6
        assert grad[q] == pytest.approx(fd, rel=1e-5, abs=1e-6)


def test_fast_fit_reaches_the_minimum_of_a_converged_lbfgs():
    data = planted_ratings(n_pairs=60, n_users=150, per_user=(20, 30), k=3, noise=0.1, seed=4)
    fast = PreferenceModel(k=3, reg=0.01, seed=0).fit(data.ratings)
    reference = fit_lbfgs(data.ratings, k=3, reg=0.01, seed=0, tol=0.0, max_iter=20000)
    ref_loss = objective(reference.arrays, data.ratings)
    assert fast.converged_
    assert fast.loss_ == pytest.approx(objective(fast, data.ratings), rel=1e-9)  # engine's own bookkeeping
    # Both reach the same minimum of the same objective (to a part in a million).
    assert abs(fast.loss_ - ref_loss) <= 1e-6 * ref_loss


def test_planted_low_rank_structure_is_recovered_on_held_out_ratings(planted):
    ratings = planted.ratings
    rng = np.random.default_rng(1)
    held = rng.random(len(ratings)) < 0.1
    train = Ratings(ratings.pairs, ratings.users, ratings.rows[~held], ratings.cols[~held], ratings.values[~held])
    model = PreferenceModel(k=3, reg=0.01, seed=0).fit(train)
    rows, cols = ratings.rows[held], ratings.cols[held]
    pred = np.array([model.predict(ratings.users[j], [ratings.pairs[i]], clip=False)[0] for i, j in zip(rows, cols)])
    held_rmse = float(np.sqrt(np.mean((pred - ratings.values[held]) ** 2)))
    truth_rmse = float(np.sqrt(np.mean((pred - planted.true_rating(rows, cols)) ** 2)))
    baseline = float(np.sqrt(np.mean((train.values.mean() - ratings.values[held]) ** 2)))
    # Held-out error close to the answer noise (0.05), far below predicting the mean.
    assert held_rmse < 1.6 * planted.noise
    assert truth_rmse < planted.noise
    assert baseline > 3 * held_rmse
    assert rmse(model, train) < planted.noise  # the paper's training RMSE


def test_predictions_are_ratings_in_unit_interval(planted):
    model = PreferenceModel().fit(planted.ratings)
    user = planted.ratings.users[0]
    pred = model.predict(user, model.pairs_)
    assert pred.shape == (len(model.pairs_),) and pred.min() >= 0.0 and pred.max() <= 1.0
    a, b = model.pairs_[0]
    assert model.predict(user, [(b, a)])[0] == pred[0]  # pair order does not matter
    with pytest.raises(UnknownObjectError, match="nobody|no user rated"):
        model.predict(user, [("object 0", "not an object")])
    with pytest.raises(UnknownObjectError, match="unknown user"):
        model.predict("stranger", model.pairs_[:1])


def test_same_seed_same_model_and_other_seed_same_minimum(planted):
    a = PreferenceModel(seed=7).fit(planted.ratings)
    b = PreferenceModel(seed=7).fit(planted.ratings)
    np.testing.assert_array_equal(a.pair_factors_, b.pair_factors_)
    np.testing.assert_array_equal(a.user_bias_, b.user_bias_)
    c = PreferenceModel(seed=8).fit(planted.ratings)
    assert not np.array_equal(a.pair_factors_, c.pair_factors_)
    assert c.loss_ == pytest.approx(a.loss_, rel=1e-6)


def test_save_load_round_trip_gives_identical_predictions(planted, tmp_path):
    model = PreferenceModel(k=2, reg=0.05, seed=1).fit(planted.ratings)
    path = tmp_path / "model.json"
    model.save(path)
    loaded = PreferenceModel.load(path)
    assert loaded.k == 2 and loaded.reg == 0.05 and loaded.pairs_ == model.pairs_ and loaded.users_ == model.users_
    user = model.users_[5]
    np.testing.assert_array_equal(loaded.predict(user, model.pairs_), model.predict(user, model.pairs_))
    probes = {p: 1.0 if i % 3 == 0 else 0.0 for i, p in enumerate(model.pairs_[:12])}
    np.testing.assert_array_equal(loaded.predict_new_user(probes, model.pairs_),
                                  model.predict_new_user(probes, model.pairs_))
    assert objective(loaded, planted.ratings) == objective(model, planted.ratings)
    assert path.read_text().startswith('{"format":"tidyplan.preference_model"')


def test_load_refuses_what_is_not_a_model(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(InputError, match=r"bad\.json:1: model file is not valid JSON"):
        PreferenceModel.load(bad)
    bad.write_text('{"format": "something else"}')
    with pytest.raises(InputError, match="not a tidyplan model"):
        PreferenceModel.load(bad)


def test_new_user_solve_is_the_exact_minimiser_of_the_papers_equation(planted):
    model = PreferenceModel().fit(planted.ratings)
    rng = np.random.default_rng(2)
    probe_rows = rng.choice(len(model.pairs_), 12, replace=False)
    values = rng.choice([0.0, 0.5, 1.0], 12)
    probes = {model.pairs_[i]: v for i, v in zip(probe_rows, values)}
    bias, factors = model.fit_new_user(probes)

    def new_user_loss(w):
        e = values - (model.mu_ + model.pair_bias_[probe_rows] + w[0] + model.pair_factors_[probe_rows] @ w[1:])
        return e @ e + model.reg / 2 * (w @ w)

    best = minimize(new_user_loss, np.zeros(4), method="BFGS", options={"gtol": 1e-12})
    np.testing.assert_allclose(np.r_[bias, factors], best.x, atol=1e-6)
    assert new_user_loss(np.r_[bias, factors]) <= best.fun + 1e-12


def test_a_known_users_own_ratings_as_probes_give_back_her_model(planted):
    # With pair parameters fixed, the new-user solve on all of a user's ratings lands near her batch fit.
    model = PreferenceModel().fit(planted.ratings)
    user = model.users_[11]
    probes = planted.ratings.user_ratings(user)
    pairs = list(probes)
    np.testing.assert_allclose(model.predict_new_user(probes, pairs, clip=False),
                               model.predict(user, pairs, clip=False), atol=0.02)


def test_new_user_input_errors(planted):
    model = PreferenceModel().fit(planted.ratings)
    with pytest.raises(InputError, match="no probe"):
        model.fit_new_user({})
    with pytest.raises(UnknownObjectError):
        model.fit_new_user({("object 0", "mystery"): 1.0})
    known, unknown = model.split_known({model.pairs_[0]: 1.0, ("object 0", "mystery"): 0.0})
    assert list(known) == [model.pairs_[0]] and list(unknown) == [("mystery", "object 0")]
    with pytest.raises(InputError, match="unknown rating 'perhaps'"):
        model.fit_new_user({model.pairs_[0]: "perhaps"})
    with pytest.raises(InputError, match="not a finite number"):
        model.fit_new_user({model.pairs_[0]: float("nan")})


def test_from_arrays_builds_a_fitted_model(planted):
    fitted = PreferenceModel().fit(planted.ratings)
    arr = fitted.to_arrays()
    rebuilt = PreferenceModel.from_arrays(pairs=arr.pairs, users=arr.users, mu=arr.mu, pair_bias=arr.pair_bias,
                                          user_bias=arr.user_bias, pair_factors=arr.pair_factors,
                                          user_factors=arr.user_factors, reg=arr.reg)
    assert objective(rebuilt, planted.ratings) == objective(fitted, planted.ratings)
    with pytest.raises(ValueError, match="shapes"):
        PreferenceModel.from_arrays(pairs=arr.pairs, users=arr.users, mu=arr.mu, pair_bias=arr.pair_bias[:-1],
                                    user_bias=arr.user_bias, pair_factors=arr.pair_factors,
                                    user_factors=arr.user_factors)


def test_every_registered_engine_minimises_the_same_objective():
    data = planted_ratings(n_pairs=40, n_users=80, per_user=(10, 15), k=2, noise=0.05, seed=5)
    losses = {}
    for name in ENGINES:
        if name == "spark":
            continue  # needs a Spark session; its own tests compare it with `objective`
        model = PreferenceModel(k=2, reg=0.05, seed=0, engine=name, tol=1e-12, max_iter=20000).fit(data.ratings)
        losses[name] = objective(model, data.ratings)
    best = min(losses.values())
    assert all(abs(v - best) <= 1e-6 * best for v in losses.values()), losses
    with pytest.raises(EngineError, match="unknown fit engine 'nope'"):
        PreferenceModel(engine="nope").fit(data.ratings)


def test_lifelong_refit_with_a_new_users_observed_ratings(planted):
    base = planted.ratings
    new = {p: 1.0 for p in base.pairs[:5]}
    grown = base.with_user("newcomer", new)
    model = PreferenceModel().fit(grown)
    assert "newcomer" in model.users_
    assert model.predict("newcomer", list(new)).mean() > model.predict(base.users[0], list(new)).mean() - 1.0
    assert len(model.users_) == len(base.users) + 1


@pytest.mark.parametrize("n_pairs, n_users", [(120, 320), (30, 400)])  # gathering, and streaming the users
def test_compiled_and_numpy_half_steps_agree(n_pairs, n_users):
    from tidyplan.preferences.engines import fit_als
    from tidyplan.preferences.kernels import ridge_rows_k3

    if ridge_rows_k3 is None:
        pytest.skip("numba is not importable here; only the numpy path runs")
    data = planted_ratings(n_pairs=n_pairs, n_users=n_users, per_user=(10, 20), k=3, noise=0.05, seed=8)
    a = fit_als(data.ratings, k=3, reg=0.01, seed=2, compiled=True)
    b = fit_als(data.ratings, k=3, reg=0.01, seed=2, compiled=False)
    assert a.n_iter == b.n_iter
    np.testing.assert_allclose(a.arrays.pair_factors, b.arrays.pair_factors, atol=1e-8)
    assert a.loss == pytest.approx(b.loss, rel=1e-12)


def test_unregularised_fit_with_singular_rows_stays_finite():
    # One user rates a single pair: with lambda = 0 her 4x4 system is singular (least squares fallback).
    ratings = Ratings.from_records([("a", "x", "y", 1), ("a", "x", "z", 0), ("b", "x", "y", 0.5), ("b", "y", "z", 1),
                                    ("c", "x", "z", 1)])
    model = PreferenceModel(k=3, reg=0.0, max_iter=50).fit(ratings)
    assert np.isfinite(model.pair_factors_).all() and np.isfinite(model.loss_)


def test_cross_validation_over_users_finds_the_planted_rank():
    from tidyplan.preferences.selection import compare_with_defaults, cross_validate, format_report

    data = planted_ratings(n_pairs=80, n_users=240, per_user=(30, 40), k=3, noise=0.05, seed=6)
    scores = cross_validate(data.ratings, ks=(1, 3), regs=(0.01,), folds=2, n_probes=12, seed=0)
    by_k = {s.k: s for s in scores}
    assert by_k[3].rmse < by_k[1].rmse  # held-out users: the true rank predicts better
    report = compare_with_defaults(data.ratings, ks=(1, 3), regs=(0.01, 0.1), folds=2, n_probes=12, seed=0)
    assert report.best.k == 3 and report.n_test_users + report.n_train_users == 240
    text = format_report(report)
    assert "paper    K=3 lambda=0.01" in text and ("does not beat" in text) == (not report.beats_default)


def test_rating_function_uses_probes_predictions_then_prior_or_error():
    ratings = Ratings.from_records([("a", "x", "y", 1), ("a", "y", "z", 0), ("b", "x", "y", 0), ("b", "w", "z", 1)])
    model = PreferenceModel(k=1, reg=0.1).fit(ratings)
    strict = model.rating_function({("y", "x"): 0.5})
    assert strict("x", "y") == 0.5  # the user's own probe wins
    assert 0.0 <= strict("z", "y") <= 1.0
    with pytest.raises(UnknownObjectError, match=r"no user rated the pair \('w', 'x'\)"):
        strict("x", "w")
    lenient = model.rating_function({("y", "x"): 0.5}, prior_for_unrated=True)
    assert lenient("x", "w") == pytest.approx(np.clip(model.mu_ + model.fit_new_user({("x", "y"): 0.5})[0], 0, 1))
    assert lenient.unrated == {("w", "x")}
    with pytest.raises(UnknownObjectError):
        lenient("x", "never seen")
    assert model.rating_function({}, fallback=lambda a, b: 0.25)("x", "w") == 0.25
