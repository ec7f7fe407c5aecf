"""The Spark engine fits the same model as the local one, reads files by the same rules, and serves new users."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from tidyplan.errors import InputError
from tidyplan.preferences import PreferenceModel, Ratings, objective
from tidyplan.preferences.engines import fit_als
from tidyplan.preferences.synthetic import planted_ratings
from tidyplan.spark.crowd import make_crowd

pytest.importorskip("pyspark", reason="the Spark engine needs the tidyplan[spark] extra")
if shutil.which("java") is None:
    pytest.skip("the Spark engine needs Java 17+ (openjdk-17-jre-headless)", allow_module_level=True)


@pytest.fixture(scope="module")
def spark():
    """One local[2] session for the whole module (its start-up costs seconds)."""
    from tidyplan.spark.session import spark_session

    session, _ = spark_session("local[2]", partitions=2, conf={"spark.ui.showConsoleProgress": "false"})
    yield session
    session.stop()


@pytest.fixture(scope="module")
def planted():
    return planted_ratings(n_pairs=66, n_users=120, per_user=(12, 18), noise=0.1, seed=0).ratings


@pytest.fixture(scope="module")
def fits(spark, planted):
    """The same data fitted on Spark and locally (both stopping at 1e-4, and local also fully converged)."""
    from tidyplan.spark.engine import fit_model

    on_spark = fit_model(planted, tol=1e-4, seed=0).model
    local = PreferenceModel(tol=1e-4, seed=0).fit(planted)
    converged = PreferenceModel(seed=0).fit(planted)
    return on_spark, local, converged


def test_spark_takes_the_local_engines_steps_to_the_same_objective(fits, planted):
    on_spark, local, converged = fits
    assert on_spark.n_iter_ == local.n_iter_ and on_spark.converged_
    # Judged by the one shared objective, not by the engine's own bookkeeping.
    assert objective(on_spark, planted) == pytest.approx(objective(local, planted), rel=1e-9)
    assert on_spark.loss_ == pytest.approx(objective(on_spark, planted), rel=1e-9)
    assert objective(on_spark, planted) == pytest.approx(objective(converged, planted), rel=1e-3)
    np.testing.assert_allclose(on_spark.pair_factors_, local.pair_factors_, atol=1e-7)
    np.testing.assert_allclose(on_spark.user_bias_, local.user_bias_, atol=1e-7)
    assert on_spark.pairs_ == local.pairs_ and on_spark.users_ == local.users_


def test_held_out_predictions_agree_with_the_local_fit(fits, planted):
    on_spark, local, converged = fits
    rated = {(j, i) for i, j in zip(planted.rows.tolist(), planted.cols.tolist())}
    for j, user in enumerate(planted.users[:30]):
        unrated = [p for i, p in enumerate(planted.pairs) if (j, i) not in rated]
        assert unrated
        predicted = on_spark.predict(user, unrated)
        np.testing.assert_allclose(predicted, local.predict(user, unrated), atol=1e-6)
        # Against the fully converged local fit: far closer than the 0.5 between rating classes.
        np.testing.assert_allclose(predicted, converged.predict(user, unrated), atol=0.01)


def test_a_spark_fitted_model_saves_loads_and_serves_new_users(fits, tmp_path):
    on_spark, local, _ = fits
    on_spark.save(tmp_path / "model.json")
    loaded = PreferenceModel.load(tmp_path / "model.json")
    assert loaded.engine == "spark" and loaded.users_ == on_spark.users_
    np.testing.assert_array_equal(loaded.user_factors_, on_spark.user_factors_)
    probes = {p: 1.0 if n % 3 == 0 else 0.0 for n, p in enumerate(on_spark.pairs_[:12])}
    targets = on_spark.pairs_[12:40]
    new = loaded.predict_new_user(probes, targets)
    assert new.shape == (28,) and np.all((new >= 0) & (new <= 1))
    np.testing.assert_allclose(new, local.predict_new_user(probes, targets), atol=1e-6)


QUIRKY_CSV = """User,Object_A,Object_B,Rating
ann, salt ,pepper,yes
ann,sugar,salt,no

bob,pepper,salt,1
bob,salt,pepper,1
bob,"tea, green",coffee,maybe
cat,coffee,"tea, green",0.5
cat,sugar,pepper,0
ann,coffee,sugar,1.0
"""


def test_spark_reads_csv_and_parquet_by_the_local_readers_rules(spark, tmp_path):
    from tidyplan.spark.readers import read_ratings

    path = tmp_path / "quirky.csv"
    path.write_text(QUIRKY_CSV, encoding="utf-8")
    local = Ratings.from_csv(path)
    table = read_ratings(spark, str(path))
    assert table.pairs == tuple(local.pairs)  # trimmed, canonical, in order of first appearance
    assert table.n_ratings == len(local) == 7  # bob's repeated (salt, pepper) kept once
    assert table.mu == pytest.approx(local.values.mean())
    user_of = {row["j"]: row["user"] for row in table.users.collect()}
    assert [user_of[j] for j in sorted(user_of)] == local.users
    got = {(table.pairs[r["i"]], user_of[r["j"]]): r["r"] for r in table.data.collect()}
    want = {(local.pairs[i], local.users[j]): v for i, j, v in zip(local.rows, local.cols, local.values)}
    assert got == want
    table.unpersist()

    crowd = make_crowd(600, n_objects=10, per_user=12, seed=3)
    crowd.write_parquet(tmp_path / "crowd.parquet")
    crowd.ratings().to_csv(tmp_path / "crowd.csv")
    from_csv = Ratings.from_csv(tmp_path / "crowd.csv")
    parquet = read_ratings(spark, str(tmp_path / "crowd.parquet"))
    assert parquet.n_ratings == len(from_csv) and parquet.n_users == len(from_csv.users)
    assert set(parquet.pairs) == set(from_csv.pairs)
    assert parquet.mu == pytest.approx(from_csv.values.mean())
    parquet.unpersist()


def test_fit_from_a_file_path_matches_the_local_fit_of_the_same_file(tmp_path):
    from tidyplan.spark.engine import fit_model

    crowd = make_crowd(600, n_objects=10, per_user=12, seed=3)
    crowd.ratings().to_csv(tmp_path / "crowd.csv")
    local_ratings = Ratings.from_csv(tmp_path / "crowd.csv")
    spark_fit = fit_model(str(tmp_path / "crowd.csv"), tol=0.0, max_iter=2)
    local = fit_als(local_ratings, tol=0.0, max_iter=2)
    assert spark_fit.model.users_ == list(local_ratings.users)
    assert objective(spark_fit.model, local_ratings) == pytest.approx(local.loss, rel=1e-9)


def _local_error(path) -> str:
    with pytest.raises(InputError) as info:
        Ratings.from_csv(path)
    return str(info.value)


@pytest.mark.parametrize("bad_line, what", [
    ("ann,salt,salt,1", "pair of an object with itself"),
    ("ann,salt,tea,perhaps", "unknown rating 'perhaps'"),
    ("ann,salt,pepper,0", "twice with two values"),
    ("ann,salt,tea", "expected 4 fields"),
])
def test_bad_csv_fails_with_the_local_readers_error(spark, tmp_path, bad_line, what):
    from tidyplan.spark.readers import read_ratings

    path = tmp_path / "bad.csv"
    path.write_text("user,object_a,object_b,rating\nann,salt,pepper,1\nbob,salt,sugar,0\n" + bad_line + "\n",
                    encoding="utf-8")
    with pytest.raises(InputError) as info:
        read_ratings(spark, str(path))
    assert what in str(info.value) and str(info.value) == _local_error(path)
    assert f"{path}:4:" in str(info.value)  # file and line, as the local reader says


def test_bad_parquet_fails_with_named_errors(spark, tmp_path):
    import pyarrow as pa
    import pyarrow.parquet as pq

    from tidyplan.spark.readers import read_ratings

    missing = tmp_path / "missing.parquet"
    pq.write_table(pa.table({"user": ["ann"], "object_a": ["salt"], "rating": [1.0]}), missing)
    with pytest.raises(InputError, match="missing column.*object_b") as info:
        read_ratings(spark, str(missing))
    assert str(missing) in str(info.value)

    unknown = tmp_path / "unknown.parquet"
    pq.write_table(pa.table({"user": ["ann", "bob"], "object_a": ["salt", "salt"], "object_b": ["pepper", "tea"],
                             "rating": [1.0, 0.3]}), unknown)
    with pytest.raises(InputError, match=r"unknown rating 0\.3") as info:
        read_ratings(spark, str(unknown))
    assert str(unknown) in str(info.value)

    selfpair = tmp_path / "self.parquet"
    pq.write_table(pa.table({"user": ["ann"], "object_a": ["salt"], "object_b": [" salt"], "rating": ["yes"]}),
                   selfpair)
    with pytest.raises(InputError, match="pair of an object with itself: 'salt'"):
        read_ratings(spark, str(selfpair))


def test_cli_fits_parquet_on_spark_and_the_model_serves_like_any_other(spark, tmp_path, capsys):
    from tidyplan.cli import main

    crowd = make_crowd(600, n_objects=10, per_user=12, seed=3)
    crowd.write_parquet(tmp_path / "crowd.parquet")
    out = tmp_path / "model.json"
    code = main(["fit", str(tmp_path / "crowd.parquet"), "--engine", "spark", "--master", "local[2]",
                 "--partitions", "2", "--tol", "1e-2", "-o", str(out)])
    assert code == 0, capsys.readouterr().err
    assert "on Spark (local[2])" in capsys.readouterr().out
    model = PreferenceModel.load(out)
    assert model.engine == "spark" and len(model.users_) == len(set(crowd.users))
    user = model.users_[0]
    assert model.predict(user, model.pairs_[:5]).shape == (5,)
