"""Hostile input: every reader ends in a named one-line error or a valid result (issue 12).

The committed corpus in tests/hostile/ holds one file per root cause found in the hostile-input run
(cases.tsv says which reader reads it and what the error must say); the properties below throw
generated text at every reader.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys

import pytest

from readers import HOSTILE, READERS, hostile_cases, no_hang
from tidyplan.sim.errors import SceneError
from tidyplan.errors import InputError, TidyplanError

@pytest.mark.parametrize("name, reader, expected", hostile_cases(), ids=[c[0] for c in hostile_cases()])
def test_the_committed_hostile_corpus(name, reader, expected):
    path = HOSTILE / name
    with no_hang():
        if expected == "OK":
            READERS[reader](path)
            return
        with pytest.raises(TidyplanError) as err:
            READERS[reader](path)
    message = str(err.value)
    assert "\n" not in message.strip() or reader == "pddl", message
    assert message.startswith(str(path)), message  # names the file
    assert re.search(expected, message), message


@pytest.mark.parametrize("reader", sorted(READERS))
def test_a_folder_or_a_missing_file_is_a_named_error_for_every_reader(reader, tmp_path):
    with pytest.raises(InputError, match=r"is a folder, not a|unknown domain|not a file|no home files"):
        READERS[reader](tmp_path)
    with pytest.raises(InputError, match=r"no such file|unknown domain|not a file"):
        READERS[reader](tmp_path / "missing")


@pytest.mark.parametrize("reader", ["survey", "pddl", "simscene"])
def test_an_endless_device_is_refused_not_read_for_ever(reader):
    with no_hang(), pytest.raises(InputError, match="larger than"):
        READERS[reader]("/dev/zero")


@pytest.mark.skipif(os.geteuid() == 0, reason="root reads any file")
def test_an_unreadable_file_is_a_named_error(tmp_path):
    path = tmp_path / "s.csv"
    path.write_text("user,object_a,object_b,rating\n")
    path.chmod(0)
    with pytest.raises(InputError, match="permission denied"):
        READERS["survey"](path)


def test_a_huge_csv_field_is_a_named_error(tmp_path):
    for reader, header in (("survey", ""), ("pairs", "")):
        path = tmp_path / f"{reader}.csv"
        path.write_text(header + "x" * 200_000 + ",b,c,1\n")
        with pytest.raises(InputError, match=r":1: malformed CSV: field larger than field limit"):
            READERS[reader](path)


def test_a_cr_only_survey_reads_like_the_lf_one(tmp_path):
    from tidyplan.preferences import Ratings

    lf = Ratings.from_csv_text("user,object_a,object_b,rating\nalice,tea,rice,1\nbob,tea,rice,0\n")
    cr = Ratings.from_csv(HOSTILE / "survey-cr-only.csv")
    assert sorted(cr.records()) == sorted(lf.records())


def test_nfc_and_nfd_spellings_are_one_object():
    ratings = READERS["survey"](HOSTILE / "survey-nfd.csv")
    assert ratings.objects == ["café", "rice"] and len(ratings.pairs) == 1


def test_a_huge_capacity_is_as_many_slots_as_the_scene_has_objects():
    from tidyplan.planning import build_problem

    scene = READERS["scene"](HOSTILE / "scene-big-capacity.yaml")
    with no_hang():
        text = build_problem(scene, {"tea": "table"}, domain="tidy-capacity").pddl()
    assert "n1" in text and "n2 " not in text


def test_shelf_15_in_an_arrangement_is_refused_before_pybullet_sees_it():
    from tidyplan.sim.scene import scene_from_arrangement

    with pytest.raises(SceneError, match="at most 8 shelves"):
        scene_from_arrangement({"shelf_15": ["tea"]})


def test_a_scene_keeps_the_case_of_names_and_the_catalog_follows_it():
    from tidyplan.sim.catalog import load_catalog
    from tidyplan.sim.scene import scene_from_dict

    scene = scene_from_dict({"objects": {" Olive Oil ": "shelf_1"}})
    assert list(scene.objects) == ["Olive Oil"]
    catalog = load_catalog().with_objects(scene.objects)
    assert catalog["Olive Oil"].marker_id == load_catalog()["olive oil"].marker_id
    assert "olive oil" not in catalog  # one marker, one name: the scene's spelling


def test_a_placement_off_its_location_is_refused():
    from tidyplan.sim.catalog import load_catalog
    from tidyplan.sim.layout import object_spots
    from tidyplan.sim.scene import scene_from_dict

    scene = scene_from_dict({"objects": {"tea": "shelf_1"}, "placements": {"tea": {"u": 7.0, "v": 0.1}}})
    with pytest.raises(SceneError, match="placement of 'tea' .* is off shelf_1"):
        object_spots(scene, load_catalog())


def test_a_catalog_needing_more_markers_than_the_dictionary_holds_is_refused():
    from tidyplan.sim.catalog import load_catalog

    with pytest.raises(SceneError, match="ids left"):
        load_catalog().with_objects([f"thing {i}" for i in range(200)])


def test_a_nan_poisoned_cached_model_is_refitted(tmp_path):
    from tidyplan.episode import EpisodeConfig, fitted_model
    from tidyplan.preferences import Ratings

    ratings = Ratings.from_csv_text("user,object_a,object_b,rating\n"
                                    + "".join(f"u{j},tea,rice,{j % 2}\nu{j},tea,salt,1\n" for j in range(4)))
    config = EpisodeConfig(cache_dir=str(tmp_path))
    model, path, cached = fitted_model(config, ratings, progress=lambda m: None)
    assert not cached
    path.write_text(path.read_text().replace('"mu":', '"mu":NaN,"x":', 1))
    said = []
    again, _, cached = fitted_model(config, ratings, progress=said.append)
    assert not cached and "refitting" in said[0] and again.mu_ == model.mu_


def test_a_constant_json_lacks_is_refused_at_its_line_and_one_inside_a_string_is_not():
    from tidyplan.inputs import parse_json

    for text, line in (('{"a": 1,\n "b": [1,\n Infinity]}', 3), ('{"x": "NaN here \\" NaN",\n"y": NaN}', 2),
                       ('{"a": -Infinity}', 1)):
        with pytest.raises(InputError, match=rf"^f\.json:{line}: JSON file refused: -?\w+ is not a JSON number$"):
            parse_json(text, path="f.json")
    assert parse_json('{"x": "NaN and Infinity"}', path="f.json") == {"x": "NaN and Infinity"}


def test_reg_0_with_fewer_probes_than_k_plus_1_still_predicts():
    from tidyplan.preferences import PreferenceModel, Ratings

    rows = "".join(f"u{j},{a},{b},{(j + len(a)) % 2}\n" for j in range(6)
                   for a, b in [("tea", "rice"), ("tea", "salt"), ("rice", "salt"), ("jam", "tea")])
    model = PreferenceModel(k=3, reg=0.0).fit(Ratings.from_csv_text("user,object_a,object_b,rating\n" + rows))
    values = model.predict_new_user({("tea", "rice"): 1.0}, [("tea", "salt"), ("jam", "tea")])
    assert ((0 <= values) & (values <= 1)).all()


def test_episode_config_refuses_values_out_of_range():
    from tidyplan.episode import EpisodeConfig

    for bad in ({"seed": -1}, {"plan_timeout": float("nan")}, {"max_replans": -1}, {"reg": float("inf")},
                {"n_table": 0}):
        with pytest.raises(InputError, match=next(iter(bad))):
            EpisodeConfig(**bad)


@pytest.mark.parametrize("argv, option", [
    (["fit", "s.csv", "-o", "m.json", "--seed", "-1"], "--seed"),
    (["fit", "s.csv", "-o", "m.json", "--reg", "inf"], "--reg"),
    (["fit", "s.csv", "-o", "m.json", "--reg", "-0.5"], "--reg"),
    (["fit", "s.csv", "-o", "m.json", "--k", "100000000"], "--k"),
    (["fit", "s.csv", "-o", "m.json", "--k", "0"], "--k"),
    (["plan", "tidy", "p.pddl", "--timeout", "nan"], "--timeout"),
    (["plan", "tidy", "p.pddl", "--timeout", "0"], "--timeout"),
    (["episode", "--max-replans", "-1"], "--max-replans"),
    (["episode", "--seed", "-1"], "--seed"),
    (["perceive", "--arrangement", "a.yaml", "--seed", "-3"], "--seed"),
])
def test_numeric_options_out_of_range_are_one_line_errors_naming_the_option(argv, option, capsys):
    from tidyplan.cli import main

    with pytest.raises(SystemExit) as exit_:
        main(argv)
    assert exit_.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()[-1]
    assert f"argument {option}" in err


def test_plan_object_names_never_print_raw_escapes(tmp_path):
    from tidyplan.planning import NameMap
    from tidyplan.planning.errors import MalformedPDDLError

    with pytest.raises(MalformedPDDLError, match="control character"):
        NameMap.from_header('; tidyplan name tea = "\\u001b]0;owned\\u0007"\n', path="p.pddl")
    with pytest.raises(MalformedPDDLError, match="bad name header"):
        NameMap.from_header('; tidyplan name tea = "(pick tea shelf_1)\\n(place"\n', path="p.pddl")


def test_domain_problem_name_mismatch_exits_13_through_the_cli(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "tidyplan", "plan", "tidy", str(HOSTILE / "pddl-domain-mismatch.pddl")],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 13, proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and "Traceback" not in proc.stderr


def test_the_cli_bound_on_k_is_the_models():
    from tidyplan.cli.options import MAX_K
    from tidyplan.preferences.model import MAX_K as MODEL_MAX_K

    assert MAX_K == MODEL_MAX_K


def test_sim_restates_the_one_name_rule_exactly():
    from hypothesis import given, settings, strategies as st

    from tidyplan.sim import scene as sim_scene
    import tidyplan.naming

    def outcome(fn, raw):
        try:
            return fn(raw)
        except (InputError, SceneError):
            return "refused"

    @settings(max_examples=300, deadline=None)
    @given(st.text(alphabet=st.sampled_from("aAé\u0301 \t\n\x1b\u202e_-Ωω"), max_size=8))
    def agree(raw):
        assert outcome(sim_scene.object_name, raw) == outcome(tidyplan.naming.object_name, raw)

    agree()
