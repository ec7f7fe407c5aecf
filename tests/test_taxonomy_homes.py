"""Homes sorted by a store's category tree: built from any taxonomy file, scored, and refused by name."""

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tidyplan.cli import main
from tidyplan.errors import InputError
from tidyplan.experiments.taxonomy_homes import ENV, run, split_of, taxonomy_cases, top_category

# A category tree of our own in the taxonomy's format (not Google's file, which is not ours to ship).
KITCHEN = {
    "Cookware": ["frying pans", "woks", "stock pots", "saucepans", "roasting pans"],
    "Tableware": ["dinner plates", "soup bowls", "saucers", "serving platters", "gravy boats"],
    "Cutlery": ["forks", "spoons", "steak knives", "butter knives", "chopsticks"],
    "Cleaning Supplies": ["dish soap", "sponges", "scrub brushes", "bleach", "rubber gloves"],
}
GARDEN = {
    "Plants": ["tulip bulbs", "rose bushes", "herb seedlings", "ferns"],
    "Garden Tools": ["rakes", "hoes", "shovels", "pruning shears"],
    "Watering": ["garden hoses", "watering cans", "sprinklers", "hose nozzles"],
}


def write_tree(path, trees=(("Home", "Kitchen", KITCHEN), ("Home", "Garden", GARDEN))):
    lines, ids = ["# Our own test tree", ""], iter(range(1, 10_000))
    for top, node, children in trees:
        lines += [f"{next(ids)} - {top}", f"{next(ids)} - {top} > {node}"]
        for child, leaves in children.items():
            lines.append(f"{next(ids)} - {top} > {node} > {child}")
            lines += [f"{next(ids)} - {top} > {node} > {child} > {leaf.title()}" for leaf in leaves]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def test_homes_are_a_categorys_children_holding_their_leaves(tmp_path):
    path = write_tree(tmp_path / "tree.txt")
    cases = taxonomy_cases(path, seed=0)
    assert cases and {top_category(c) for c in cases} == {"Home"}
    leaves = {child.lower(): {leaf for leaf in objs} for tree in (KITCHEN, GARDEN) for child, objs in tree.items()}
    for case in cases:
        assert 3 <= len(case.arrangement) <= 5
        for container, objs in case.arrangement.items():
            assert 2 <= len(objs) <= 4 and set(objs) <= leaves[container]
        for obj, right in case.truth.items():
            (container,) = right
            assert obj in leaves[container] and obj not in case.arrangement[container]
    assert taxonomy_cases(path, seed=0) == cases  # the same seed, the same homes
    assert taxonomy_cases(path, seed=1) != cases


def test_the_learned_choice_reads_a_strangers_categories(tmp_path):
    path = write_tree(tmp_path / "tree.txt")
    result = run(path=path, quiet=True, runs=2)
    data = result.data
    ours, filled = data["tidyplan place (learned, all experts)"], data["most-filled container"]
    assert ours["n"] == filled["n"] > 20
    assert ours["accuracy"] >= 0.8 > filled["accuracy"]
    assert result.synthetic and data["split"] == split_of(["Home"]) == {"Home": "dev"}
    assert json.loads(result.to_json())["experiment"] == "taxonomy-homes"


def test_the_halves_alternate_over_the_top_categories():
    assert split_of(["Toys", "Apparel", "Hardware"]) == {"Apparel": "dev", "Hardware": "test", "Toys": "dev"}


def test_a_missing_malformed_or_homeless_tree_is_named(tmp_path, monkeypatch, capsys):
    with pytest.raises(InputError, match="nowhere.txt"):
        taxonomy_cases(tmp_path / "nowhere.txt")
    bad = tmp_path / "bad.txt"
    bad.write_text("1 - Home\n2 - Home >  > Kitchen\n", encoding="utf-8")
    with pytest.raises(InputError, match=r"bad.txt:2"):
        taxonomy_cases(bad)
    thin = write_tree(tmp_path / "thin.txt", (("Home", "Garden", {"Plants": ["ferns", "roses"]}),))
    with pytest.raises(InputError, match=r"thin.txt.*no home to build"):
        taxonomy_cases(thin)
    monkeypatch.setenv(ENV, str(tmp_path / "nowhere.txt"))
    assert main(["evaluate", "taxonomy-homes", "--quiet", "--out", str(tmp_path / "out")]) == InputError.exit_code
    assert "nowhere.txt" in capsys.readouterr().err


def test_evaluate_taxonomy_homes_runs_on_the_users_file(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv(ENV, str(write_tree(tmp_path / "tree.txt")))
    assert main(["evaluate", "taxonomy-homes", "--quiet", "--out", str(tmp_path / "out")]) == 0
    out = capsys.readouterr().out
    assert "Homes sorted by a store's categories" in out and "Per top category" in out
    assert "one or two placed objects a container" in out  # the same homes, thinned to a few examples
    assert "one container emptied of its placed objects" in out
    assert (tmp_path / "out" / "taxonomy-homes.json").is_file()
    assert (tmp_path / "out" / "taxonomy-homes_categories.png").is_file()


def test_the_halves_are_the_trees_not_the_samplings(tmp_path):
    from tidyplan.experiments.taxonomy_homes import load_tree, top_categories

    path = write_tree(tmp_path / "two.txt", (("Home", "Kitchen", KITCHEN), ("Garden", "Yard", GARDEN)))
    assert split_of(top_categories(load_tree(path))) == {"Garden": "dev", "Home": "test"}
    one, two = (run(path=path, quiet=True, runs=r) for r in (1, 2))
    assert one.data["split"] == two.data["split"] == {"Garden": "dev", "Home": "test"}
    assert set(two.data["halves"]) == {"dev", "test"}


def test_a_deep_tree_and_a_label_with_nothing_to_embed_are_read(tmp_path):
    path = write_tree(tmp_path / "deep.txt")
    with path.open("a", encoding="utf-8") as f:
        f.write("9001 - " + " > ".join(f"Level {i}" for i in range(3000)) + "\n")  # deeper than Python's recursion
        f.write("9002 - Home > Kitchen > Cutlery > ?!\n")  # no letter or digit: no object
    cases = taxonomy_cases(path, seed=0)
    assert cases and all("?!" not in objs for c in cases for objs in c.arrangement.values())
    assert all("?!" not in c.truth for c in cases)


def test_neutral_names_hide_the_categories_and_map_the_answers_back():
    from tidyplan.experiments.housekeep import Case
    from tidyplan.experiments.taxonomy_homes import _letters, neutral_names

    case = Case("Home#0.0", {"cookware": ["wok", "pot"], "tableware": ["plate", "bowl"]},
                {"pan": {"cookware"}, "cup": {"tableware"}})
    seen = []

    def method(c):
        seen.append(c)
        return {o: next(iter(rs)) for o, rs in c.truth.items()}

    assert neutral_names(method)(case) == {"pan": "cookware", "cup": "tableware"}
    assert list(seen[0].arrangement) == ["box a", "box b"] and seen[0].truth["cup"] == {"box b"}
    assert [_letters(k) for k in (0, 25, 26, 27)] == ["a", "z", "aa", "ab"]


def test_crowd_names_are_distinct_seeded_by_the_home_and_mapped_back():
    from tidyplan.experiments.housekeep import Case
    from tidyplan.experiments.taxonomy_homes import crowd_named, under_names

    names = ["shelf", "table", "sink", "fridge", "basket"]
    case = Case("Home > Kitchen#0.1", {"cookware": ["wok", "pot"], "tableware": ["plate", "bowl"],
                                       "cutlery": ["fork", "spoon"]}, {"pan": {"cookware"}, "knife": {"cutlery"}})
    named = crowd_named(case, names)
    assert len(set(named.arrangement)) == 3 and set(named.arrangement) <= set(names)
    assert list(named.arrangement.values()) == list(case.arrangement.values())
    assert crowd_named(case, reversed(names)) == named  # the draw depends on the home, not the list's order
    seen = []

    def method(c):
        seen.append(c)
        return {o: next(iter(rs)) for o, rs in c.truth.items()}

    assert under_names(method, lambda c: crowd_named(c, names))(case) == {"pan": "cookware", "knife": "cutlery"}
    assert seen[0] == named


@settings(max_examples=200, deadline=None)
@given(st.lists(st.integers(0, 6), min_size=1, max_size=6), st.text(min_size=1, max_size=8))
def test_fewer_placed_keeps_one_to_two_a_container_seeded_by_the_home(sizes, name):
    from tidyplan.experiments.housekeep import Case
    from tidyplan.experiments.taxonomy_homes import fewer_placed

    case = Case(name, {f"c{k}": [f"o{k}.{j}" for j in range(n)] for k, n in enumerate(sizes)}, {"new": {"c0"}})
    thin = fewer_placed(case)
    assert thin == fewer_placed(case) and thin.truth == case.truth and list(thin.arrangement) == list(case.arrangement)
    for c, objs in thin.arrangement.items():
        assert set(objs) <= set(case.arrangement[c]) and len(set(objs)) == len(objs)
        assert min(1, len(case.arrangement[c])) <= len(objs) <= 2  # one or two, one where there was one
    # from as many as the containers to twice that, or as many as there are
    total = sum(map(len, thin.arrangement.values()))
    available = sum(min(2, n) for n in sizes)
    assert min(len(sizes), available) <= total <= 2 * len(sizes)


def test_one_emptied_empties_one_container_seeded_by_the_home():
    from tidyplan.experiments.housekeep import Case
    from tidyplan.experiments.taxonomy_homes import one_emptied

    case = Case("Home#0.0", {"cookware": ["wok", "pot"], "tableware": ["plate", "bowl"], "cutlery": ["fork"]},
                {"pan": {"cookware"}})
    out = one_emptied(case)
    assert out == one_emptied(case) and out.truth == case.truth and list(out.arrangement) == list(case.arrangement)
    assert sorted(len(v) for v in out.arrangement.values()) in ([0, 2, 2], [0, 1, 2])
    assert all(v in ([], case.arrangement[c]) for c, v in out.arrangement.items())
