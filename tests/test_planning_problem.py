"""Scenes and assignments become standard PDDL that reads back identical, with odd names mapped and back."""

import pytest
from unified_planning.io import PDDLReader

from tidyplan.errors import InputError, UnknownObjectError
from tidyplan.planning import NameMap, Scene, build_problem, load_assignment, lower_bound, read_problem
from tidyplan.planning.synthetic import random_task

ODD = ["olive oil", "Olive Oil", "olive_oil", "Café (ground)", "7-up", "on", "object", "n0", "", "   x  ", "日本茶"]


def test_written_problem_reads_back_identical_through_pddlreader(tmp_path):
    for domain in ("tidy", "tidy-capacity"):
        scene, assignment = random_task(12, 4, seed=1, capacity=5 if domain == "tidy-capacity" else None)
        problem = build_problem(scene, assignment, domain=domain)
        path = problem.write(tmp_path / f"{domain}.pddl")
        back = PDDLReader().parse_problem(str(problem.domain_path), str(path))
        assert back == problem.problem
        assert read_problem(domain, path).names == problem.names


def test_the_paper_goal_is_written_as_on_coffee_shelf_2():
    scene = Scene("table", ["table", "shelf_1", "shelf_2"], {"coffee": "table", "tea": "shelf_2"})
    text = build_problem(scene, {"coffee": "shelf_2"}).pddl()
    assert "(on coffee shelf_2)" in text.split("(:goal")[1]


def test_odd_names_map_to_distinct_valid_pddl_names_and_back():
    names = [n for n in ODD if n.strip()]
    m = NameMap.build(names, reserved=["n0"])
    pddl = [m.pddl(n) for n in names]
    assert len(set(pddl)) == len(names)
    import re
    assert all(re.fullmatch(r"[a-z][a-z0-9_]*", p) for p in pddl), pddl
    assert m.pddl("olive_oil") == "olive_oil"  # already valid names keep their spelling
    assert m.pddl("on") != "on" and m.pddl("object") != "object" and m.pddl("n0") != "n0"
    assert m.pddl("Café (ground)") == "cafe_ground"
    assert all(m.original(m.pddl(n)) == n for n in names)
    assert NameMap.from_header(m.header()) == m.__class__(tuple(p for p in m.pairs if p[0] != p[1]))


def test_odd_names_survive_the_file_round_trip(tmp_path):
    objects = {n: "kitchen table" for n in ODD if n.strip()}
    scene = Scene("kitchen table", ["kitchen table", "Shelf #1", "shelf 1"], objects)
    assignment = {n: ("Shelf #1" if i % 2 else "shelf 1") for i, n in enumerate(objects)}
    problem = build_problem(scene, assignment)
    path = problem.write(tmp_path / "odd.pddl")
    back = read_problem("tidy", path)
    assert back.problem == problem.problem
    goals = {(back.names.original(a), back.names.original(b)) for _, (a, b) in back.goal_atoms}
    assert goals == set(assignment.items())


def test_scene_yaml_and_both_assignment_forms_load(tmp_path):
    (tmp_path / "scene.yaml").write_text(
        "robot: table\nlocations: [table, shelf_1, shelf_2]\nobjects:\n  coffee: table\n  olive oil: table\n"
        "capacity:\n  shelf_1: 3\n")
    scene = Scene.load(tmp_path / "scene.yaml")
    assert scene.object_locations == {"coffee": "table", "olive oil": "table"} and scene.capacities == {"shelf_1": 3}
    (tmp_path / "assign.yaml").write_text("coffee: shelf_1\nolive oil: shelf_2\n")
    (tmp_path / "arrangement.yaml").write_text("shelf_1: [coffee]\nshelf_2: [olive oil]\n")
    assert load_assignment(tmp_path / "assign.yaml") == load_assignment(tmp_path / "arrangement.yaml")
    assert Scene.from_dict(scene.to_dict()) == scene


@pytest.mark.parametrize("text, line, match", [
    ("robot: table\nlocations: [table]\nobjects:\n  coffee: shelf_9\n", 4, "shelf_9"),
    ("robot: hall\nlocations: [table]\nobjects: {}\n", None, "hall"),
    ("robot: table\nlocations: [table]\nobjects:\n  coffee: table\n  tea: [table]\n", 5, "tea"),
    ("robot: table\nlocations: [table]\nobjects: {}\nshelves: 3\n", 4, "shelves"),
    ("robot: table\nlocations: [table\n", 3, "YAML"),
])
def test_bad_scene_files_name_the_line(tmp_path, text, line, match):
    path = tmp_path / "scene.yaml"
    path.write_text(text)
    with pytest.raises(InputError, match=match) as exc:
        Scene.load(path)
    assert exc.value.path == str(path)
    if line is not None:
        assert exc.value.line == line


def test_bad_assignments_are_refused(tmp_path):
    path = tmp_path / "a.yaml"
    path.write_text("coffee: shelf_1\ntea: 3\n")
    with pytest.raises(InputError, match="tea") as exc:
        load_assignment(path)
    assert exc.value.line == 2
    scene = Scene("table", ["table", "shelf_1"], {"coffee": "table"})
    with pytest.raises(UnknownObjectError, match="cocoa"):
        build_problem(scene, {"cocoa": "shelf_1"})
    with pytest.raises(UnknownObjectError, match="shelf_7"):
        build_problem(scene, {"coffee": "shelf_7"})


def test_an_overfull_shelf_is_an_input_error_in_the_capacity_domain():
    scene = Scene("table", ["table", "shelf_1"], {"a": "shelf_1", "b": "shelf_1"}, capacity={"shelf_1": 1})
    with pytest.raises(InputError, match="capacity"):
        build_problem(scene, {}, domain="tidy-capacity")
    build_problem(scene, {}, domain="tidy")  # the plain domain has no capacities


def test_lower_bound_counts_picks_places_and_drives():
    scene = Scene("table", ["table", "s1", "s2"], {"a": "table", "b": "table", "c": "s1"})
    # a, b from the table: pick, drive, place, drive back ... ; c already in place
    assert lower_bound(scene, {"a": "s1", "b": "s2", "c": "s1"}) == 4 * 2 - 1
    # a swap s1 <-> s2 from the table: drive to s1, then one trail s1 -> s2 -> s1
    swap = Scene("table", ["table", "s1", "s2"], {"a": "s1", "b": "s2"})
    assert lower_bound(swap, {"a": "s2", "b": "s1"}) == 1 + 2 * 2 + 2
    assert lower_bound(swap, {}) == 0


def test_what_tidyplan_arrange_and_place_write_is_accepted(tmp_path):
    from tidyplan.cli.arrange import write_assignment

    assignment = {"olive oil": "shelf_1", "Café (ground)": "shelf_2", "7-up": "shelf_1"}
    write_assignment(assignment, str(tmp_path / "a.yaml"))
    write_assignment(assignment, str(tmp_path / "a.json"), as_json=True)
    assert load_assignment(tmp_path / "a.yaml") == assignment
    assert load_assignment(tmp_path / "a.json") == assignment
