"""Homes of a user's own: the homes file reader and `tidyplan evaluate homes` on it."""

import json
import unicodedata

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tidyplan.cli import main
from tidyplan.errors import InputError
from tidyplan.scenarios.homes import Case, parse_homes, read_homes, write_homes

TWO_HOMES = """\
homes:
  alice:
    arrangement:
      fridge: [milk, butter]
      pantry: [rice, pasta]
      laundry basket: [dirty sock]
    new:
      yogurt: fridge
      couscous: pantry
      dirty shirt: laundry basket
  bob:
    arrangement: {toy box: [teddy bear, toy car], bookshelf: [novel, atlas]}
    new:
      doll: toy box
      dictionary: [bookshelf, toy box]
"""


def test_a_file_of_homes_reads_as_cases_with_every_right_container(tmp_path):
    path = tmp_path / "mine.yaml"
    path.write_text(TWO_HOMES, encoding="utf-8")
    alice, bob = read_homes(path)
    assert alice == Case("alice", {"fridge": ["milk", "butter"], "pantry": ["rice", "pasta"],
                                   "laundry basket": ["dirty sock"]},
                         {"yogurt": {"fridge"}, "couscous": {"pantry"}, "dirty shirt": {"laundry basket"}})
    assert bob.truth == {"doll": {"toy box"}, "dictionary": {"bookshelf", "toy box"}}


def test_a_directory_holds_one_home_per_file_named_by_its_stem(tmp_path):
    (tmp_path / "b_kitchen.yaml").write_text("arrangement: {fridge: [milk]}\nnew: {cheese: Fridge}\n")
    (tmp_path / "a_attic.yml").write_text("arrangement: {trunk: [quilt], shelf: []}\nnew: {blanket: trunk}\n")
    (tmp_path / "notes.txt").write_text("not a home")
    homes = read_homes(tmp_path)
    assert [h.name for h in homes] == ["a_attic", "b_kitchen"]
    assert homes[0].arrangement == {"trunk": ["quilt"], "shelf": []}
    assert homes[1].truth == {"cheese": {"fridge"}}  # a container's name in another case is that container


@pytest.mark.parametrize("text, message", [
    ("arrangement: {fridge: [milk]}\nnew: {cheese: freezer}\n",
     r"h.yaml:2: home 'h': new object 'cheese': no container 'freezer' in the arrangement \(it has 'fridge'\)"),
    ("arrangement: {fridge: [milk]}\nnew: {Milk: fridge}\n", r":2: .*'Milk' is already placed \(as 'milk' in 'fridge'\)"),
    ("arrangement: {fridge: [milk]}\nnew:\n  cheese: fridge\n  Cheese: fridge\n", r":4: .*'Cheese' listed twice"),
    ("arrangement: {fridge: [milk]}\nnew: {}\n", r":2: home 'h': new: expected a mapping .* at least one object"),
    ("arrangement: {fridge: [milk]}\n", r":1: home 'h': no new: \(a home gives both\)"),
    ("arrangement: {fridge: [milk]}\nnew: {cheese: fridge}\nnotes: x\n", r":3: home 'h': unknown key 'notes'"),
    ("arrangement: {fridge: [milk, milk]}\nnew: {cheese: fridge}\n", r":1: home 'h': object 'milk' is in two"),
    ("arrangement: {}\nnew: {cheese: fridge}\n", r":1: home 'h': the arrangement has no containers"),
    ("arrangement: {fridge: [milk]}\nnew: {cheese: }\n", r":2: .*'cheese': expected a container's name or a list"),
    ("arrangement: {fridge: [milk]}\nnew: {cheese: [fridge, {x: 1}]}\n", r":2: .*expected a container's name"),
    ("homes: {a: {arrangement: {x: [y]}, new: {z: x}}}\nextra: 1\n", r":2: a file of several homes: unknown key 'extra'"),
    ("homes: []\n", r":1: homes: expected a mapping"),
    ("alice: {arrangement: {x: [y]}, new: {z: x}}\n",  # several homes without the homes: above them
     r":1: unknown key 'alice': a home file gives arrangement: and new:, a file of several homes gives homes:"),
    ("- a\n", r":1: expected a mapping"),
    ("", r"h.yaml: empty homes file"),
    ("arrangement: {Fridge: [milk], fridge: [ham]}\nnew: {cheese: Fridge}\n",
     r":1: home 'h': container names 'Fridge' and 'fridge' differ only in case"),
    ("arrangement: {fridge: [milk]}\nnew: {cheese: \"fri\\x1bdge\"}\n", r":2: .*container name .* holds a control"),
])
def test_faults_are_named_with_file_line_and_value(tmp_path, text, message):
    path = tmp_path / "h.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(InputError, match=message):
        read_homes(path)


def test_names_are_text_and_one_spelling_of_a_name_is_one_container(tmp_path):
    path = tmp_path / "h.yaml"
    path.write_text("arrangement: {null: [milk], 'no': [sock], caf\u00e9: [tea]}\n"
                    "new: {cheese: null, shoe: no, coffee: \"cafe\u0301\"}\n", encoding="utf-8")
    (home,) = read_homes(path)
    assert home.truth == {"cheese": {"null"}, "shoe": {"no"}, "coffee": {"caf\u00e9"}}  # NFD reads as NFC


def test_write_homes_checks_every_home_before_writing_any(tmp_path):
    good = Case("a", {"box": ["sock"]}, {"shoe": {"box"}})
    for bad, message in ((Case("A", {"box": ["x"]}, {"y": {"box"}}), "two homes called 'A'"),
                         (Case("b", {"box": ["x"]}, {"y": {"bin"}}), "no container 'bin'"),
                         (Case("c/d", {"box": ["x"]}, {"y": {"box"}}), "cannot be a file name")):
        with pytest.raises(InputError, match=message):
            write_homes([good, bad], tmp_path / "out")
        assert not (tmp_path / "out").exists()


def test_two_homes_of_one_name_and_an_empty_directory_are_named(tmp_path):
    with pytest.raises(InputError, match="no home files"):
        read_homes(tmp_path)
    (tmp_path / "x.yaml").write_text("homes: {kitchen: {arrangement: {a: [b]}, new: {c: a}}}\n")
    (tmp_path / "kitchen.yaml").write_text("arrangement: {a: [b]}\nnew: {c: a}\n")
    with pytest.raises(InputError, match=r"x.yaml: home 'kitchen' is given twice \(also in .*kitchen.yaml\)"):
        read_homes(tmp_path)


NAMES = st.text(st.characters(codec="utf-8", exclude_categories=("Cc", "Cs", "Zl", "Zp")), min_size=1,
                max_size=8).map(lambda s: unicodedata.normalize("NFC", s).strip()).filter(bool)


@st.composite
def cases(draw):
    names = draw(st.lists(NAMES, min_size=3, max_size=12, unique_by=str.casefold))
    k = draw(st.integers(1, min(4, len(names) - 1)))
    containers, objects = names[:k], names[k:]
    cut = draw(st.integers(0, len(objects) - 1))
    placed, new = objects[:cut], objects[cut:]
    arrangement = {c: [] for c in containers}
    for o in placed:
        arrangement[draw(st.sampled_from(containers))].append(o)
    truth = {o: set(draw(st.lists(st.sampled_from(containers), min_size=1, max_size=3))) for o in new}
    return Case(draw(st.from_regex(r"[a-z][a-z0-9_]{0,8}", fullmatch=True)), arrangement, truth)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(cases(), min_size=1, max_size=3, unique_by=lambda c: c.name))
def test_written_homes_read_back_the_same(tmp_path_factory, homes):
    out = tmp_path_factory.mktemp("homes")
    write_homes(homes, out)
    assert read_homes(out) == sorted(homes, key=lambda c: c.name)


def test_a_home_name_that_is_no_file_name_is_refused_before_writing(tmp_path):
    with pytest.raises(InputError, match="cannot be a file name"):
        write_homes([Case("../up", {"a": ["b"]}, {"c": {"a"}})], tmp_path)
    assert not list(tmp_path.iterdir())


def test_evaluate_homes_scores_every_method_on_the_users_homes(tmp_path, capsys):
    path = tmp_path / "mine.yaml"
    path.write_text(TWO_HOMES, encoding="utf-8")
    out = tmp_path / "out"
    assert main(["evaluate", "homes", "--homes", str(path), "--quiet", "--out", str(out)]) == 0
    doc = json.loads((out / "homes.json").read_text())
    rows = doc["data"]["placements"]
    assert {(r["home"], r["object"]) for r in rows} == {("alice", "yogurt"), ("alice", "couscous"),
                                                        ("alice", "dirty shirt"), ("bob", "doll"),
                                                        ("bob", "dictionary")}
    ours = doc["data"]["tidyplan place (learned, all experts)"]
    assert ours["n"] == 5 and ours["accuracy"] == sum(r["right"] for r in rows) / 5
    # each row's verdict is its container against the file's right containers
    assert all(r["right"] == (r["container"] in r["right containers"]) for r in rows)
    # bob's two containers hold two objects each; the tie goes to the later name, the toy box: right for both
    assert doc["data"]["most-filled container"]["per_case"]["bob"] == [2, 2]
    assert (out / "homes_per_home.png").stat().st_size > 1000 and (out / "homes_confidence.png").exists()
    printed = capsys.readouterr()
    assert "Per home" in printed.out
    # its paper rows are the paper's method run here, and --protocol, which it ignores, is not named
    assert "run here on the same data, not figures the paper reports" in printed.out
    assert "figures Abdo et al. report" not in printed.out and doc["paper_rows"] in printed.out
    assert "evaluate homes: running" in printed.err and "--protocol" not in printed.err


def test_evaluate_homes_matches_the_household_experiment_on_the_same_homes(tmp_path):
    from tidyplan.experiments.housekeep import OURS, default_experts, default_voters, household_cases, score
    from tidyplan.preferences.experts.placement import place_objects

    cases = household_cases("dev")[:4]
    write_homes(cases, tmp_path / "homes")
    assert main(["evaluate", "homes", "--homes", str(tmp_path / "homes"), "--quiet", "--out", str(tmp_path)]) == 0
    got = json.loads((tmp_path / "homes.json").read_text())["data"][OURS]["accuracy"]
    experts, voters = list(default_experts().values()), default_voters()
    want = score(cases, lambda c: place_objects(c.arrangement, list(c.truth), experts,
                                                container_voters=voters).assignment)["accuracy"]
    assert got == pytest.approx(want)


def test_an_expert_named_twice_counts_once_and_two_of_one_name_are_refused(tmp_path, capsys):
    from tidyplan.preferences.experts.registry import resolve_experts

    names = [e.name for e in resolve_experts(["household", "embedding"])]
    assert names.count("embedding") == 1
    tree = "name: t\ntree:\n  food: [milk]\n"
    for d in ("a", "b"):
        (tmp_path / d).mkdir()
        (tmp_path / d / "tree.yaml").write_text(tree)
    homes = tmp_path / "mine.yaml"
    homes.write_text(TWO_HOMES, encoding="utf-8")
    specs = f"yaml:{tmp_path / 'a' / 'tree.yaml'},yaml:{tmp_path / 'b' / 'tree.yaml'}"
    assert main(["evaluate", "homes", "--homes", str(homes), "--experts", specs, "--quiet",
                 "--out", str(tmp_path / "out")]) == InputError.exit_code
    assert "are both called 'tree'" in capsys.readouterr().err


def test_evaluate_homes_options_that_do_not_apply_are_errors(tmp_path, capsys):
    path = tmp_path / "mine.yaml"
    path.write_text(TWO_HOMES, encoding="utf-8")
    assert main(["evaluate", "homes", "--quiet"]) == InputError.exit_code
    assert "needs --homes PATH" in capsys.readouterr().err
    assert main(["evaluate", "household", "--homes", str(path), "--quiet"]) == InputError.exit_code
    assert "--homes only applies to `tidyplan evaluate homes`" in capsys.readouterr().err
    assert main(["evaluate", "homes", "--homes", str(path), "--experts", "nonsense", "--quiet",
                 "--out", str(tmp_path)]) == InputError.exit_code
    assert "nonsense" in capsys.readouterr().err
    assert main(["evaluate", "homes", "--homes", str(tmp_path / "missing.yaml"), "--quiet"]) == InputError.exit_code
    assert "missing.yaml" in capsys.readouterr().err


def test_evaluate_homes_splits_the_placements_by_what_they_stand_on(tmp_path):
    path = tmp_path / "mine.yaml"
    path.write_text(TWO_HOMES + """\
  carol:
    arrangement: {toys: [], books: [novel], crate: []}
    new: {teddy bear: toys, atlas: books, doll: [toys, books]}
  dan:
    arrangement: {fridge: [milk, butter], shelf: [book, vase], bottom cabinet: [bleach, detergent]}
    new: {yogurt: fridge}
""", encoding="utf-8")
    out = tmp_path / "out"
    assert main(["evaluate", "homes", "--homes", str(path), "--quiet", "--out", str(out)]) == 0
    data = json.loads((out / "homes.json").read_text())["data"]
    kinds, rows = data["by_kind"], data["placements"]
    # carol's home gives no leave-one-out example (a container of one object gives none); the others do
    assert kinds["homes of fewer than 3 leave-one-out examples"]["homes"] == 1
    assert kinds["homes of fewer than 3 leave-one-out examples"]["placements"] == 3
    assert kinds["homes of 3 or more"]["placements"] == 6
    # the teddy bear is right only in the empty toys; the doll is right in the books too, which hold a novel
    assert kinds["new objects right only in empty containers"]["placements"] == 1
    assert kinds["new objects right in a container that holds objects"]["placements"] == 8
    # dan's containers are one of the crowd's rooms (a kitchen's): only there does it speak
    heard = kinds["placements a container voter (the crowd) speaks in"]
    assert (heard["homes"], heard["placements"]) == (1, 1)
    assert kinds["placements no container voter speaks in"]["placements"] == 8
    # each kind's figures are its placements' own
    for kind, members in (("homes of 3 or more", [r for r in rows if r["home"] != "carol"]),
                          ("new objects right only in empty containers", [r for r in rows if r["object"] == "teddy bear"])):
        assert kinds[kind]["learned"] == pytest.approx(sum(r["right"] for r in members) / len(members))
        assert kinds[kind]["mean confidence"] == pytest.approx(sum(r["confidence"] for r in members) / len(members))
    assert kinds["new objects right only in empty containers"]["most-filled container"] == 0.0  # never empty


def test_evaluate_homes_hears_a_fitted_model_as_place_does(tmp_path, fitted_files):
    # a home of the survey's people, sorted by form (one of its two tastes); the model knows every pair
    _, _, model, _ = fitted_files
    path = tmp_path / "pantry.yaml"
    path.write_text("arrangement:\n  jar: [salt, sugar]\n  tin: [pepper, tea]\n  bag: [pasta]\n"
                    "  crate: [corn, beans]\nnew: {flour: jar, coffee: tin, rice: bag, vinegar: crate}\n")
    out = tmp_path / "out"
    assert main(["evaluate", "homes", "--homes", str(path), "--model", str(model), "--experts", "household",
                 "--quiet", "--out", str(out)]) == 0
    doc = json.loads((out / "homes.json").read_text())
    assert doc["config"]["model"] == str(model)
    data = doc["data"]
    alone = data["learned, collaborative model alone (and container sizes)"]
    assert alone["n"] == 4 and "learned, without the collaborative model" in data
    sources = {r["object"]: r["source"] for r in data["placements"]}
    assert set(sources.values()) <= {"collaborative model", "collaborative model and experts"}
    # the same placements as `tidyplan place --model` on that arrangement
    from tidyplan.preferences import PreferenceModel
    from tidyplan.preferences.experts.placement import place_objects
    from tidyplan.preferences.experts.registry import resolve_voters

    experts, voters = resolve_voters(["household"])
    arrangement = {"jar": ["salt", "sugar"], "tin": ["pepper", "tea"], "bag": ["pasta"], "crate": ["corn", "beans"]}
    placed = place_objects(arrangement, ["flour", "coffee", "rice", "vinegar"], experts,
                           PreferenceModel.load(model), container_voters=voters)
    assert {r["object"]: r["container"] for r in data["placements"]} == placed.assignment
    assert main(["evaluate", "homes", "--homes", str(path), "--model", str(tmp_path / "none.json"),
                 "--quiet", "--out", str(out)]) == InputError.exit_code
    assert main(["evaluate", "household", "--model", str(model), "--quiet"]) == InputError.exit_code
