"""Shipped hierarchies know the scenarios' objects; new objects land where the person's examples say."""

import pytest

from tidyplan.errors import InputError
from tidyplan.preferences.experts.household import load_household
from tidyplan.preferences.experts.placement import arrangement_probes, place_new_objects
from tidyplan.preferences.experts.registry import EXPERT_SETS, make_expert, resolve_experts

GROCERIES = ("beans, bread, candy, cereal, coffee, corn, flour, honey, jam, maple syrup, olive oil, pancake mix, "
             "pasta, pepper, rice, salt, spices, sugar, tea, tomato sauce, tuna, vinegar, cake mix").split(", ")
TOYS = ("teddy bear, plush rabbit, plush dog, plush elephant, superhero figure, robot figure, knight figure, "
        "pirate figure, ball, toy car, toy truck, race car, fire truck, flashlight, picture book, comic book, "
        "puzzle book, small red brick, large red brick, small blue brick, large blue brick, large yellow brick, "
        "red wheel block, blue car base block, yellow window block, red door block").split(", ")


@pytest.mark.parametrize("scenario,objects", [("groceries", GROCERIES), ("toys", TOYS)])
def test_every_shipped_expert_files_every_scenario_object_by_its_exact_name(scenario, objects):
    for name in EXPERT_SETS[scenario]:
        e = make_expert(name)
        missing = [o for o in objects if e.ground(o).how != "exact"]
        assert not missing, f"{name} lacks {missing}"


def test_block_experts_disagree_the_way_the_paper_describes():
    size, colour, function = (make_expert(n) for n in EXPERT_SETS["toys"])
    a, b = "small red brick", "large red brick"
    assert colour.similarity(a, b) > size.similarity(a, b)
    assert size.similarity("small red brick", "red wheel block") > function.similarity("small red brick", "red wheel block")


def test_probes_of_an_arrangement():
    probes = arrangement_probes({"fridge": ["milk", "cheese"], "pantry": ["rice"]})
    assert probes == {("cheese", "milk"): 1.0, ("cheese", "rice"): 0.0, ("milk", "rice"): 0.0}
    with pytest.raises(InputError, match="'milk' is in two containers"):
        arrangement_probes({"fridge": ["milk"], "pantry": ["milk"]})


def test_a_person_who_sorts_blocks_by_colour_gets_new_blocks_by_colour():
    arrangement = {"box_1": ["small red brick", "large red brick"], "box_2": ["small blue brick", "large blue brick"],
                   "box_3": ["large yellow brick"]}
    placed = place_new_objects(arrangement, ["red wheel block", "blue car base block", "yellow window block"],
                               resolve_experts(["toys"]))
    assert placed.assignment == {"red wheel block": "box_1", "blue car base block": "box_2",
                                 "yellow window block": "box_3"}
    assert placed.weights["toy-blocks-colour"] > placed.weights["toy-blocks-function"]


def test_new_household_objects_follow_the_examples_and_container_names():
    arrangement = {"fridge": ["milk", "cheese"], "pantry": ["pasta", "cereal"], "cutlery drawer": ["fork"],
                   "bookshelf": []}
    placed = place_new_objects(arrangement, ["yogurt", "rice", "spoon", "cookbook", "xqzzy blorf"],
                               resolve_experts(["household"]))
    assert placed.assignment["yogurt"] == "fridge"
    assert placed.assignment["rice"] == "pantry"
    assert placed.assignment["spoon"] == "cutlery drawer"
    assert placed.assignment["cookbook"] == "bookshelf"  # an empty container, known only by its name
    # the embedding expert knows every name with a word in it; without it, a name no hierarchy has is unplaced
    assert placed.assignment["xqzzy blorf"] is not None
    hierarchies = [e for e in resolve_experts(["household"]) if e.name != "embedding"]
    placed = place_new_objects(arrangement, ["yogurt", "xqzzy blorf"], hierarchies)
    assert placed.assignment["xqzzy blorf"] is None and "no node for" in placed.how["xqzzy blorf"]


def test_household_scenarios_are_well_formed():
    for split in ("dev", "test"):
        scenarios = load_household(split)
        assert len(scenarios) >= 10
        for sc in scenarios:
            assert 2 <= len(sc.receptacles) <= 5 and 4 <= len(sc.examples) <= 10
            assert not set(sc.examples) & set(sc.new)


def test_a_room_of_empty_containers_is_filled_by_what_their_names_say():
    experts = resolve_experts(["household"])
    placed = place_new_objects({"fridge": [], "bookshelf": [], "shoe rack": []}, ["milk", "novel", "sandals"], experts)
    assert placed.assignment == {"milk": "fridge", "novel": "bookshelf", "sandals": "shoe rack"}
    placed = place_new_objects({"fridge": ["milk"], "bookshelf": []}, ["yogurt", "atlas"], experts)  # one example
    assert placed.assignment == {"yogurt": "fridge", "atlas": "bookshelf"}


def test_each_expert_alone_and_the_baselines_are_scored_per_split():
    from tidyplan.experiments.household import alone_and_baselines
    from tidyplan.preferences.experts.household import HouseholdScenario
    from tidyplan.preferences.experts.registry import resolve_experts

    kitchen = HouseholdScenario("kitchen", ("fridge", "shelf"),
                                {"milk": "fridge", "butter": "fridge", "cheese": "fridge", "book": "shelf"},
                                {"yogurt": "fridge", "cream": "fridge", "novel": "shelf"})
    experts = [e for e in resolve_experts(["household"]) if e.name in ("wordnet", "embedding")]
    rows = alone_and_baselines({"dev": [kitchen]}, experts)
    # the container holding most objects is right for the two dairy things; a random one half the time
    assert rows["most-filled container"] == {"dev": 2 / 3}
    assert rows["uniform random container (expected)"] == {"dev": 0.5}
    assert set(rows) >= {"learned, embedding alone", "paper method, embedding alone", "learned, wordnet alone",
                         "learned, without our household tree (shipped prior)"}
    assert all(0.0 <= v["dev"] <= 1.0 for v in rows.values())
    assert rows["learned, without our household tree (shipped prior)"]["dev"] == 1.0  # dairy with dairy, a novel with a book
