"""`tidyplan place` puts objects nobody rated where the person's arrangement and the experts say."""

import json

import pytest
import yaml

from tidyplan.cli import main
from tidyplan.preferences import Ratings


@pytest.fixture()
def kitchen(tmp_path):
    arr = tmp_path / "kitchen.yaml"
    arr.write_text("fridge: [milk, cheese]\npantry: [pasta, cereal]\ncutlery drawer: [fork]\nbookshelf: []\n")
    return arr


def test_place_without_a_model_uses_the_experts(kitchen, capsys):
    assert main(["place", "--arrangement", str(kitchen), "--objects", "yogurt, rice, spoon, cookbook",
                 "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"yogurt": "fridge", "rice": "pantry", "spoon": "cutlery drawer",
                                                   "cookbook": "bookshelf"}


def test_an_object_no_expert_knows_gets_the_sizes_guess_with_a_low_confidence(kitchen, capsys):
    # WordNet and the attribute trees, without the embedding expert (which knows every worded name)
    args = ["place", "--arrangement", str(kitchen), "--objects", "yogurt,xqzzy blorf", "--experts",
            "wordnet,colour,condition", "--json", "--details"]
    assert main(args) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["yogurt"]["container"] == "fridge" and out["yogurt"]["source"] == "experts"
    blorf = out["xqzzy blorf"]
    assert blorf["source"] == "container sizes" and "no expert knows it" in blorf["how"]
    assert blorf["container"] in ("fridge", "pantry")  # the two fullest containers
    assert blorf["confidence"] < out["yogurt"]["confidence"]


def test_min_confidence_leaves_unsure_objects_unplaced(kitchen, capsys):
    assert main(["place", "--arrangement", str(kitchen), "--objects", "yogurt,xqzzy blorf", "--all",
                 "--experts", "wordnet,colour,condition", "--min-confidence", "0.4"]) == 4
    captured = capsys.readouterr()
    out = yaml.safe_load(captured.out)
    assert out["yogurt"] == "fridge" and out["xqzzy blorf"] is None and out["milk"] == "fridge"
    assert "cannot place 'xqzzy blorf'" in captured.err and "below the minimum 0.4" in captured.err
    assert main(["place", "--arrangement", str(kitchen), "--objects", "yogurt", "--min-confidence", "2"]) == 3


def test_explain_shows_each_experts_weight_and_vote(kitchen, capsys):
    assert main(["place", "--arrangement", str(kitchen), "--objects", "yogurt", "--explain"]) == 0
    err = capsys.readouterr().err
    assert "yogurt: fridge (confidence" in err
    for voter in ("embedding", "wordnet", "household", "size"):
        assert f"  {voter} (weights" in err


def test_the_paper_method_is_selectable(kitchen, capsys):
    assert main(["place", "--arrangement", str(kitchen), "--objects", "yogurt,rice", "--method", "paper",
                 "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"yogurt": "fridge", "rice": "pantry"}


def test_place_with_a_model_places_an_object_nobody_rated(tmp_path, capsys):
    # a tiny crowd that keeps baking things apart from drinks; nobody rated cake mix
    records = []
    for u in range(12):
        records += [(f"u{u}", "flour", "sugar", 1), (f"u{u}", "coffee", "tea", 1), (f"u{u}", "flour", "tea", 0),
                    (f"u{u}", "sugar", "coffee", 0), (f"u{u}", "flour", "coffee", 0), (f"u{u}", "sugar", "tea", 0)]
    survey = tmp_path / "survey.csv"
    Ratings.from_records(records).to_csv(survey)
    model = tmp_path / "model.json"
    assert main(["fit", str(survey), "-o", str(model)]) == 0
    arr = tmp_path / "shelves.yaml"
    arr.write_text("shelf_1: [flour]\nshelf_2: [tea]\n")
    capsys.readouterr()
    assert main(["place", "--model", str(model), "--arrangement", str(arr), "--objects", "sugar,cake mix,coffee",
                 "--experts", "groceries", "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"sugar": "shelf_1", "cake mix": "shelf_1", "coffee": "shelf_2"}
    assert main(["place", "--model", str(model), "--arrangement", str(arr), "--objects", "cake mix",
                 "--experts", "nonsense"]) == 3


def test_extend_adds_rows_for_a_new_object_and_keeps_the_survey(tmp_path, capsys):
    import itertools

    groups = [{"flour", "sugar", "pancake mix"}, {"coffee", "tea"}]
    everything = sorted(set().union(*groups))
    records = [(f"u{u}", a, b, int(any({a, b} <= g for g in groups)))
               for u in range(5) for a, b in itertools.combinations(everything, 2) if (a, b) != ("coffee", "flour")]
    survey = tmp_path / "survey.csv"
    Ratings.from_records(records).to_csv(survey)
    out = tmp_path / "extended.csv"
    assert main(["extend", "--objects", "cake mix", str(survey), "--experts", "groceries", "-o", str(out),
                 "--quiet"]) == 0  # --objects before the survey: one value an option, the survey stays positional
    extended = Ratings.from_csv(out)
    assert ("cake mix", "flour") in extended.pairs and ("coffee", "flour") in extended.pairs
    original = Ratings.from_csv(survey)
    for u in original.users:
        mine = extended.user_ratings(u)
        assert all(mine[p] == v for p, v in original.user_ratings(u).items())
    assert extended.user_ratings("u0")[("cake mix", "flour")] == 1.0  # baking goes with baking, for these users
    assert extended.user_ratings("u0")[("coffee", "flour")] == 0.0  # known apart, never rated together
    assert "9 -> " in capsys.readouterr().err


def test_objects_come_comma_separated_one_an_argument_or_in_repeated_options(kitchen, capsys):
    assert main(["place", "--arrangement", str(kitchen), "--objects", "yogurt, rice", "cookbook", "--objects",
                 "spoon", "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"yogurt": "fridge", "rice": "pantry", "cookbook": "bookshelf",
                                                   "spoon": "cutlery drawer"}


@pytest.mark.parametrize("objects, message", [
    (["Milk"], "--objects names 'Milk', which the arrangement spells 'milk'"),  # against the arrangement
    (["rice, Rice"], "--objects names 'rice' and 'Rice' differ only in case"),  # within the list
    (["pe\x1b[31mar"], "--objects name 'pe\\x1b[31mar' holds a control character"),
    ([" , ,"], "--objects lists no object to place"),
])
def test_objects_are_named_as_every_reader_names_them(kitchen, capsys, objects, message):
    assert main(["place", "--arrangement", str(kitchen), "--objects", *objects]) == 3
    captured = capsys.readouterr()
    assert captured.out == "" and message in captured.err


def test_an_object_already_placed_or_spelt_in_another_unicode_form_is_the_same_object(tmp_path, capsys):
    arr = tmp_path / "cafe.yaml"
    arr.write_text("shelf: [caf\u00e9 beans]\nfridge: [milk]\n", encoding="utf-8")
    # "cafe" + a combining acute accent is the precomposed name after NFC: one object, already placed
    assert main(["place", "--arrangement", str(arr), "--objects", "cafe\u0301 beans, milk", "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"caf\u00e9 beans": "shelf", "milk": "fridge"}


def test_an_empty_model_path_is_an_error_not_no_model(kitchen, capsys):
    assert main(["place", "--arrangement", str(kitchen), "--objects", "yogurt", "--model", ""]) == 3
    captured = capsys.readouterr()
    assert captured.out == "" and "an empty path names no model file" in captured.err
    homes = kitchen.with_name("homes.yaml")
    homes.write_text("arrangement: {fridge: [milk]}\nnew: {cheese: fridge}\n")
    assert main(["evaluate", "homes", "--homes", str(homes), "--model", "", "--quiet"]) == 3
    assert "an empty path names no model file" in capsys.readouterr().err
    assert main(["place", "--arrangement", "", "--objects", "yogurt"]) == 3  # any reader, not only --model
    assert "an empty path names no arrangement" in capsys.readouterr().err
