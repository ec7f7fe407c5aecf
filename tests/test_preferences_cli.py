"""The preference verbs end to end: fit a survey, predict a new user, arrange and place her things."""

import csv
import json

import yaml

from tidyplan.cli import main
from tidyplan.preferences import PreferenceModel

from test_preferences_grouping import OBJECTS, TASTES


def test_fit_writes_a_loadable_model(fitted_files, capsys):
    _, survey, model, _ = fitted_files
    loaded = PreferenceModel.load(model)
    assert loaded.k == 3 and loaded.reg == 0.01 and sorted(loaded.objects_) == sorted(OBJECTS)
    assert main(["fit", str(survey), "-o", str(model.parent / "m2.json"), "--k", "2", "--engine", "lbfgs",
                 "--max-iter", "20"]) == 0
    assert "fitted K=2" in capsys.readouterr().out


def test_predict_writes_a_csv_of_ratings(fitted_files, capsys):
    root, _, model, _ = fitted_files
    probes = root / "probes.csv"
    probes.write_text("object_a,object_b,rating\nsalt,pepper,yes\nsalt,sugar,no\ntea,coffee,1\npasta,rice,1\n")
    pairs = root / "pairs.csv"
    pairs.write_text("spices,salt\nsugar,flour\nrice,corn\n")
    assert main(["predict", str(model), "--probes", str(probes), "--pairs", str(pairs), "--round"]) == 0
    rows = list(csv.reader(capsys.readouterr().out.splitlines()))
    assert rows == [["object_a", "object_b", "rating"], ["salt", "spices", "1"], ["flour", "sugar", "1"],
                    ["corn", "rice", "1"]]


def test_arrange_gives_the_users_whole_arrangement(fitted_files, capsys):
    _, _, model, arr = fitted_files
    others = [o for o in OBJECTS if o not in {"salt", "pepper", "pasta", "rice", "tea", "sugar"}]
    assert main(["arrange", str(model), "--arrangement", str(arr), "--objects", ",".join(others)]) == 0
    assignment = yaml.safe_load(capsys.readouterr().out)
    assert sorted(assignment) == sorted(OBJECTS)
    groups = {}
    for obj, container in assignment.items():
        groups.setdefault(container, set()).add(obj)
    assert set(map(frozenset, groups.values())) == set(map(frozenset, TASTES["by use"]))
    assert assignment["salt"] == "shelf_1" and assignment["pasta"] == "shelf_2"  # names carried over


def test_arrange_into_fewer_containers(fitted_files, capsys):
    _, _, model, arr = fitted_files
    assert main(["arrange", str(model), "--arrangement", str(arr), "--objects", "coffee,corn", "--containers", "2"]) == 0
    assert len(set(yaml.safe_load(capsys.readouterr().out).values())) <= 2


def test_arrange_takes_objects_before_its_model_and_in_repeated_options(fitted_files, capsys):
    # --objects takes one value a time here, so that the MODEL after it stays the positional argument
    _, _, model, arr = fitted_files
    assert main(["arrange", "--objects", "coffee", "--objects", "corn", str(model), "--arrangement", str(arr),
                 "--containers", "2"]) == 0
    assert {"coffee", "corn"} <= set(yaml.safe_load(capsys.readouterr().out))
    assert main(["arrange", str(model), "--arrangement", str(arr), "--objects", "Salt"]) == 3
    assert "--objects names 'Salt', which the arrangement spells 'salt'" in capsys.readouterr().err


def test_place_keeps_the_containers_and_writes_json(fitted_files, capsys):
    # `--experts none`: the collaborative model alone (the experts' own tests cover the default).
    _, _, model, arr = fitted_files
    assert main(["place", "--model", str(model), "--arrangement", str(arr), "--objects", "spices,corn,coffee",
                 "--json", "--experts", "none"]) == 0
    assert json.loads(capsys.readouterr().out) == {"spices": "shelf_1", "corn": "shelf_2", "coffee": "shelf_3"}
    assert main(["place", "--model", str(model), "--arrangement", str(arr), "--objects", "beans", "--all",
                 "--experts", "none"]) == 0
    out = yaml.safe_load(capsys.readouterr().out)
    assert out["beans"] == "shelf_2" and out["salt"] == "shelf_1" and len(out) == 7


def test_unknown_object_and_bad_files_fail_with_clear_messages(fitted_files, capsys, tmp_path):
    _, _, model, arr = fitted_files
    assert main(["place", "--model", str(model), "--arrangement", str(arr), "--objects", "cake mix",
                 "--experts", "none"]) == 4
    assert "tidyplan place: error: nobody rated 'cake mix'" in capsys.readouterr().err
    bad = tmp_path / "bad.csv"
    bad.write_text("user,object_a,object_b,rating\nann,salt,pepper,perhaps\n")
    assert main(["fit", str(bad), "-o", str(tmp_path / "m.json")]) == 3
    assert f"{bad}:2: unknown rating 'perhaps'" in capsys.readouterr().err
    assert not (tmp_path / "m.json").exists()
    twice = tmp_path / "twice.yaml"
    twice.write_text("a: [salt]\nb: [salt]\n")
    assert main(["arrange", str(model), "--arrangement", str(twice)]) == 3
    assert "object 'salt' is in two containers" in capsys.readouterr().err
    assert main(["fit", str(bad), "-o", str(tmp_path / "m.json"), "--engine", "nope"]) == 3  # bad file first
    good = fitted_files[1]
    assert main(["fit", str(good), "-o", str(tmp_path / "m.json"), "--engine", "nope"]) == 40
    assert "unknown fit engine 'nope'" in capsys.readouterr().err
