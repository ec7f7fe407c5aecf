"""Our engine in the model JSON (format version 2) and on the command line (`tidyplan fit --tuned`).

Real fits on a small synthetic crowd (tidyplan.scenarios.pantry, SYNTHETIC data), no mocks."""

import copy
import csv
import json
import math
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings, strategies as st

from tidyplan.cli import main
from tidyplan.errors import InputError
from tidyplan.preferences import PreferenceModel, Ratings
from tidyplan.preferences.model import MODEL_VERSION, TUNED_MODEL_VERSION
from tidyplan.preferences.tuned import CUTOFF_MAX, TunedPreferenceModel, rating_classes
from tidyplan.scenarios import pantry


@pytest.fixture(scope="module")
def ratings():
    return Ratings.from_records(pantry.crowd(seed=5, n_users=240).records)


@pytest.fixture(scope="module")
def tuned(ratings):
    return TunedPreferenceModel(seed=2).fit(ratings)


@pytest.fixture(scope="module")
def tuned_doc(tuned, tmp_path_factory):
    path = tmp_path_factory.mktemp("tuned") / "tuned.json"
    tuned.save(path)
    return json.loads(path.read_text())


def _probes(ratings, n=12, user=0):
    return dict(list(ratings.user_ratings(ratings.users[user]).items())[:n])


def test_a_saved_tuned_model_loads_as_itself_and_predicts_and_classifies_identically(tuned, ratings, tmp_path):
    path = tmp_path / "model.json"
    tuned.save(path)
    doc = json.loads(path.read_text())
    assert doc["version"] == TUNED_MODEL_VERSION and set(doc["tuned"]) == {"user_reg", "classes", "cutoffs"}
    loaded = PreferenceModel.load(path)
    assert type(loaded) is TunedPreferenceModel and loaded.engine_kind == "tuned"
    assert TunedPreferenceModel.load(path).cutoffs_ == tuned.cutoffs_
    assert loaded.user_reg_ == tuned.user_reg_ and loaded.classes_ == tuned.classes_ == (0.0, 0.5, 1.0)
    assert loaded.cutoffs_ == tuned.cutoffs_ and set(loaded.cutoffs_) == {4, 8, 12, 16, 20}
    assert np.array_equal(loaded.pair_factors_, tuned.pair_factors_) and loaded.mu_ == tuned.mu_
    for n in (4, 12, 20):
        probes = _probes(ratings, n, user=3)
        pairs = list(loaded.pairs_)
        a, b = tuned.predict_new_user(probes, pairs), loaded.predict_new_user(probes, pairs)
        assert np.array_equal(a, b)  # bit for bit: the floats round-trip exactly
        assert np.array_equal(tuned.classify(a, None, n), loaded.classify(b, None, n))
    # saving what was loaded writes the same bytes
    again = tmp_path / "again.json"
    loaded.save(again)
    assert again.read_bytes() == path.read_bytes()


def test_the_papers_model_files_still_load_as_the_papers_model(fitted_files, ratings, tmp_path):
    _, _, model_path, _ = fitted_files
    assert json.loads(model_path.read_text())["version"] == MODEL_VERSION
    model = PreferenceModel.load(model_path)
    assert type(model) is PreferenceModel and model.engine_kind == "paper"
    with pytest.raises(InputError, match="not a tuned one") as err:
        TunedPreferenceModel.load(model_path)
    assert str(err.value).startswith(str(model_path))
    # a version-1 file written by hand (as older tidyplan wrote them) loads too
    old = tmp_path / "old.json"
    old.write_text('{"format":"tidyplan.preference_model","version":1,"k":1,"reg":0.01,"seed":0,"engine":"local",'
                   '"mu":0.5,"pairs":[["rice","tea"]],"users":["alice"],"pair_bias":[0.1],"user_bias":[0.0],'
                   '"pair_factors":[[0.2]],"user_factors":[[0.3]]}')
    assert type(PreferenceModel.load(old)) is PreferenceModel


def _set(path, value):
    def change(doc):
        node = doc
        for key in path[:-1]:
            node = node[key]
        node[path[-1]] = value
    return change


def _drop(path):
    def change(doc):
        node = doc
        for key in path[:-1]:
            node = node[key]
        del node[path[-1]]
    return change


CORRUPTIONS = {
    "user_reg zero": (_set(("tuned", "user_reg"), 0), "tuned.user_reg"),
    "user_reg negative": (_set(("tuned", "user_reg"), -0.5), "tuned.user_reg"),
    "user_reg a string": (_set(("tuned", "user_reg"), "0.5"), "tuned.user_reg"),
    "user_reg a boolean": (_set(("tuned", "user_reg"), True), "tuned.user_reg"),
    "user_reg null": (_set(("tuned", "user_reg"), None), "tuned.user_reg"),
    "cut-offs decreasing": (_set(("tuned", "cutoffs", "12"), [0.6, 0.3]), "tuned.cutoffs['12']"),
    "cut-offs equal": (_set(("tuned", "cutoffs", "12"), [0.4, 0.4]), "tuned.cutoffs['12']"),
    "cut-off below 0": (_set(("tuned", "cutoffs", "4"), [-0.1, 0.5]), "tuned.cutoffs['4']"),
    "cut-off above the grid": (_set(("tuned", "cutoffs", "20"), [0.3, 1.5]), "tuned.cutoffs['20']"),
    "one cut-off for three classes": (_set(("tuned", "cutoffs", "8"), [0.3]), "tuned.cutoffs['8']"),
    "cut-off not a number": (_set(("tuned", "cutoffs", "8"), [0.3, "0.6"]), "tuned.cutoffs['8']"),
    "cut-offs not a list": (_set(("tuned", "cutoffs", "8"), 0.3), "tuned.cutoffs['8']"),
    "probe count not a number": (_set(("tuned", "cutoffs", "twelve"), [0.3, 0.6]), "tuned.cutoffs key 'twelve'"),
    "probe count zero": (_set(("tuned", "cutoffs", "0"), [0.3, 0.6]), "tuned.cutoffs key '0'"),
    "probe count padded": (_set(("tuned", "cutoffs", "012"), [0.3, 0.6]), "tuned.cutoffs key '012'"),
    "cutoffs a list": (_set(("tuned", "cutoffs"), [[0.3, 0.6]]), "tuned.cutoffs"),
    "classes decreasing": (_set(("tuned", "classes"), [1.0, 0.5, 0.0]), "tuned.classes"),
    "classes empty": (_set(("tuned", "classes"), []), "tuned.classes"),
    "classes with NaN-like text": (_set(("tuned", "classes"), [0, "maybe", 1]), "tuned.classes"),
    "four classes with cut-offs": (_set(("tuned", "classes"), [0, 0.25, 0.5, 1]), "tuned.cutoffs"),
    "unknown key": (_set(("tuned", "temperature"), 1.0), "tuned.temperature"),
    "missing user_reg": (_drop(("tuned", "user_reg")), "tuned.user_reg"),
    "missing cutoffs": (_drop(("tuned", "cutoffs")), "tuned.cutoffs"),
    "tuned not an object": (_set(("tuned",), [0.5]), "tuned must be an object"),
    "version 2 without tuned": (_drop(("tuned",)), "missing key 'tuned'"),
    "version 1 with tuned": (_set(("version",), 1), "unknown key 'tuned'"),
    "version 3": (_set(("version",), 3), "unsupported model version 3"),
    "a paper field broken too": (_set(("mu",), "half"), "mu must be a number"),
}


@pytest.mark.parametrize("name", sorted(CORRUPTIONS))
def test_each_corrupt_tuned_field_is_an_input_error_naming_the_file_and_the_field(tuned_doc, tmp_path, name):
    change, field = CORRUPTIONS[name]
    doc = copy.deepcopy(tuned_doc)
    change(doc)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(doc))
    with pytest.raises(InputError) as err:
        PreferenceModel.load(path)
    message = str(err.value)
    assert message.startswith(str(path)) and field in message, message


def _valid_cutoffs(cuts) -> bool:
    return (isinstance(cuts, list) and len(cuts) == 2 and all(type(c) in (int, float) for c in cuts)
            and all(0 <= c <= CUTOFF_MAX for c in cuts) and cuts[0] < cuts[1])


CUT = st.one_of(st.floats(-2, 3), st.floats(allow_nan=False), st.integers(-3, 3), st.text(max_size=3), st.none(),
                st.booleans())


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(key=st.sampled_from(["4", "12", "7", "0", "-3", "1e1", " 12", "x"]),
       cuts=st.one_of(st.lists(CUT, max_size=4), CUT))
@example(key="4", cuts=[0.5, math.inf])  # found by CI-like runs: json.dumps writes Infinity, not JSON
def test_generated_cutoffs_load_exactly_when_they_are_valid(tuned_doc, tmp_path, key, cuts):
    doc = copy.deepcopy(tuned_doc)
    doc["tuned"]["cutoffs"][key] = cuts
    path = tmp_path / "gen.json"
    path.write_text(json.dumps(doc))
    valid = key in ("4", "12", "7") and _valid_cutoffs(cuts)
    if valid:
        model = PreferenceModel.load(path)
        assert model.cutoffs_[int(key)] == tuple(float(c) for c in cuts)
        return
    with pytest.raises(InputError) as err:
        PreferenceModel.load(path)
    if any(isinstance(c, float) and math.isinf(c) for c in (cuts if isinstance(cuts, list) else [cuts])):
        # json.dumps wrote Infinity, which is not JSON: the reader refuses it where it stands
        assert re.match(rf"{re.escape(str(path))}:1: model file refused: -?Infinity is not a JSON number$",
                        str(err.value)), str(err.value)
        return
    assert str(err.value).startswith(str(path)) and "tuned.cutoffs" in str(err.value)


def test_a_tuned_model_classifies_by_its_cutoffs_where_rounding_would_not(tuned):
    lo, hi = tuned.cutoffs_[12]
    assert (lo, hi) != (0.25, 0.75)  # learned, not the rounding boundaries
    points = [v for v in ((lo + 0.25) / 2, (hi + 0.75) / 2) if abs(v - 0.25) > 1e-9 and abs(v - 0.75) > 1e-9]
    tuned_classes = rating_classes(tuned, points, 12)
    rounded = np.round(np.array(points) * 2) / 2
    assert np.any(tuned_classes != rounded)
    assert list(tuned_classes) == list(np.array([0.0, 0.5, 1.0])[np.searchsorted([lo, hi], points, side="right")])
    # the nearest learned probe count: 10 -> 8 (a tie goes to the smaller), 13 -> 12, 100 -> 20
    assert tuned.cutoffs_for(10)[0] == 8 and tuned.cutoffs_for(13)[0] == 12 and tuned.cutoffs_for(100)[0] == 20
    paper = PreferenceModel(seed=2)
    assert list(rating_classes(paper, [0.2, 0.3, 0.7, 0.8])) == [0.0, 0.5, 0.5, 1.0]


@pytest.fixture(scope="module")
def cli_files(ratings, tmp_path_factory):
    root = tmp_path_factory.mktemp("cli")
    survey = root / "survey.csv"
    ratings.to_csv(survey)
    tuned_path, paper_path = root / "tuned.json", root / "paper.json"
    assert main(["fit", str(survey), "-o", str(tuned_path), "--tuned", "--seed", "2"]) == 0
    assert main(["fit", str(survey), "-o", str(paper_path), "--seed", "2"]) == 0
    probes = root / "probes.csv"
    with open(probes, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(("object_a", "object_b", "rating"))
        for (a, b), v in _probes(ratings, 12, user=7).items():
            w.writerow((a, b, v))
    pairs = root / "pairs.csv"
    model = PreferenceModel.load(paper_path)
    pairs.write_text("object_a,object_b\n" + "".join(f"{a},{b}\n" for a, b in model.pairs_))
    return root, survey, tuned_path, paper_path, probes, pairs


def test_fit_tuned_then_predict_uses_the_cutoffs_for_the_probes_given(cli_files, capsys):
    root, _, tuned_path, paper_path, probes, pairs = cli_files
    model = PreferenceModel.load(tuned_path)
    assert isinstance(model, TunedPreferenceModel) and model.cutoffs_
    capsys.readouterr()
    assert main(["predict", str(tuned_path), "--probes", str(probes), "--pairs", str(pairs), "--json"]) == 0
    values = json.loads(capsys.readouterr().out)
    assert values["engine_kind"] == "tuned" and values["probes_used"] == 12 and "cutoffs" not in values
    assert main(["predict", str(tuned_path), "--probes", str(probes), "--pairs", str(pairs), "--json", "--round"]) == 0
    out = capsys.readouterr()
    classes = json.loads(out.out)
    lo, hi = model.cutoffs_[12]
    assert classes["cutoffs"] == {"probes": 12, "cutoffs": [lo, hi]} and "cut-offs for P=12" in out.err
    v = np.array([r["rating"] for r in values["ratings"]])
    c = np.array([r["rating"] for r in classes["ratings"]])
    assert np.array_equal(c, np.array([0.0, 0.5, 1.0])[np.searchsorted([lo, hi], v, side="right")])
    assert np.any(c != np.round(v * 2) / 2)  # the cut-offs decide some pairs differently from rounding
    # the paper's model: its own engine kind, nearest rounding, and predictions that differ (its user solve)
    assert main(["predict", str(paper_path), "--probes", str(probes), "--pairs", str(pairs), "--json", "--round"]) == 0
    paper = json.loads(capsys.readouterr().out)
    assert paper["engine_kind"] == "paper" and "cutoffs" not in paper
    assert set(r["rating"] for r in paper["ratings"]) <= {0.0, 0.5, 1.0}
    # CSV output gives the same classes
    out_csv = root / "classes.csv"
    assert main(["predict", str(tuned_path), "--probes", str(probes), "--pairs", str(pairs), "--round",
                 "-o", str(out_csv)]) == 0
    rows = list(csv.DictReader(out_csv.open()))
    assert [float(r["rating"]) for r in rows] == list(c)


def test_fit_tuned_then_probe_writes_classes_by_the_cutoffs(cli_files, capsys, tmp_path):
    _, _, tuned_path, _, _, _ = cli_files
    model = PreferenceModel.load(tuned_path)
    questions = tmp_path / "q.csv"
    assert main(["probe", "--model", str(tuned_path), "-P", "8", "--questions", str(questions)]) == 0
    rows = list(csv.reader(questions.open()))[1:]
    assert len(rows) == 8
    answered = tmp_path / "a.csv"
    answered.write_text("object_a,object_b,rating\n" + "".join(f"{a},{b},{('no', 'maybe', 'yes')[i % 3]}\n"
                                                               for i, (a, b, _) in enumerate(rows)))
    capsys.readouterr()
    plain, rounded = tmp_path / "r.csv", tmp_path / "c.csv"
    assert main(["probe", "--model", str(tuned_path), "-P", "8", "--answers", str(answered),
                 "--ratings", str(plain)]) == 0
    assert "tuned engine: user ridge 0.5" in capsys.readouterr().err
    assert main(["probe", "--model", str(tuned_path), "-P", "8", "--answers", str(answered),
                 "--ratings", str(rounded), "--round"]) == 0
    assert "cut-offs for P=8" in capsys.readouterr().err
    lo, hi = model.cutoffs_[8]
    for p, c in zip(csv.DictReader(plain.open()), csv.DictReader(rounded.open())):
        assert (p["object_a"], p["object_b"], p["source"]) == (c["object_a"], c["object_b"], c["source"])
        if p["source"] == "predicted":
            assert float(c["rating"]) == [0.0, 0.5, 1.0][int(np.searchsorted([lo, hi], float(p["rating"]),
                                                                             side="right"))]
        else:
            assert float(c["rating"]) == float(p["rating"])


def test_fit_tuned_refuses_spark(cli_files, tmp_path, capsys):
    _, survey, _, _, _, _ = cli_files
    code = main(["fit", str(survey), "-o", str(tmp_path / "m.json"), "--tuned", "--engine", "spark"])
    assert code != 0 and "--tuned is not available with --engine spark" in capsys.readouterr().err
    assert not (tmp_path / "m.json").exists()
