"""Property: every reader, given any bytes near a valid file, returns a result or raises a named error
(a TidyplanError: one line naming the file), never another exception, and within a time bound."""

from __future__ import annotations

import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from readers import READERS, no_hang
from tidyplan.errors import TidyplanError

# Valid seeds, one per reader; the strategies below damage them.
SEEDS = {
    "survey": "user,object_a,object_b,rating\nalice,tea,rice,1\nalice,tea,salt,0\nbob,tea,rice,maybe\n",
    "pairs": "object_a,object_b,rating\ntea,rice,1\nsalt,pepper,0\n",
    "arrangement": "shelf_1: [tea, rice]\nshelf_2: [salt]\nshelf_3:\n",
    "scene": "robot: table\nlocations: [table, shelf_1]\nobjects:\n  tea: table\n  olive oil: shelf_1\n"
             "capacity: {shelf_1: 3}\n",
    "assignment": "tea: shelf_1\nolive oil: table\n",
    "simscene": "objects: {tea: shelf_1, rice: table}\nseed: 2\nworld: {shelves: 3, boxes: 1}\n"
                "placements: {tea: {u: 0.1, v: 0.1}}\nviews: {v: {eye: [0, -1, 1], target: [0, 0, 1], width: 64}}\n",
    "catalog": "dictionary: DICT_4X4_250\nobjects:\n  tea: {marker: 3, size: [0.1, 0.1, 0.1], colour: [1, 0, 0, 1]}\n",
    "hierarchy": "name: shop\ntree:\n  food:\n    drinks: [tea, coffee]\n  spices: [salt]\nsynonyms: {drinks: [beverages]}\n",
    "taxonomy": "1 - Food\n2 - Food > Drinks\n3 - Food > Drinks > Tea\n",
    "model": '{"format":"tidyplan.preference_model","version":1,"k":1,"reg":0.01,"seed":0,"engine":"local",'
             '"mu":0.5,"pairs":[["rice","tea"]],"users":["alice"],"pair_bias":[0.1],"user_bias":[0.0],'
             '"pair_factors":[[0.2]],"user_factors":[[0.3]]}',
    "tuned_model": '{"format":"tidyplan.preference_model","version":2,"k":1,"reg":0.01,"seed":0,"engine":"local",'
                   '"mu":0.5,"pairs":[["rice","tea"]],"users":["alice"],"pair_bias":[0.1],"user_bias":[0.0],'
                   '"pair_factors":[[0.2]],"user_factors":[[0.3]],'
                   '"tuned":{"user_reg":0.5,"classes":[0.0,0.5,1.0],"cutoffs":{"4":[0.2,0.6],"12":[0.27,0.62]}}}',
    "answers": "object_a,object_b,rating\ntea,rice,1\nsalt,pepper,\n",
    "prior": '{"weights": {"size": 0.5, "household": 1.0}, "strength": 1.0, "note": "x"}',
    "votes": "room,receptacle,object,split,tidy_votes,mean_tidy_rank\nkitchen,fridge,milk,train,5,1.2\n"
             "kitchen,shelf,tea,val,3,2.0\n",
    "homes": "homes:\n  alice:\n    arrangement: {fridge: [milk], shelf: [tea, rice]}\n    new: {butter: fridge, "
             "coffee: [shelf, fridge]}\n  bob:\n    arrangement: {box: [sock]}\n    new:\n      shoe: box\n",
    "pddl": "; tidyplan name olive_oil = \"olive oil\"\n(define (problem p) (:domain tidy)\n"
            " (:objects olive_oil - item table - location)\n (:init (robot-at table) (hand-empty) (on olive_oil table))\n"
            " (:goal (on olive_oil table)))\n",
}

PIECES = ["\r", "\r\n", "\n", "\0", "\x1b[2J", '"', "'", ",", ":", ": ", "- ", "*a", "&a ", "[", "]", "{", "}",
          "#", "!!python/object:os.system", "\t", "\u202e", "\ufeff", "\\", "?", "<<: ", "---\n", "NaN", "Infinity",
          "-1", "1e309", "9" * 40, ".nan", ".inf", "Tea", "TEA", "te\u0301a", "é", "shelf_15", "((", "))",
          "(:domain x)", "; tidyplan name a = ", "&r {x: *r}", "[" * 80, "]" * 80]


@st.composite
def damaged(draw, seed: str) -> bytes:
    """`seed` with a few pieces inserted, spans deleted or bytes replaced (sometimes raw bytes instead)."""
    if draw(st.integers(0, 9)) == 0:
        return draw(st.binary(max_size=200))
    text = seed
    for _ in range(draw(st.integers(1, 4))):
        at = draw(st.integers(0, len(text)))
        how = draw(st.integers(0, 2))
        if how == 0:
            text = text[:at] + draw(st.sampled_from(PIECES)) + text[at:]
        elif how == 1:
            text = text[:at] + text[at + draw(st.integers(1, 12)):]
        else:
            text = text[:at] + draw(st.text(max_size=3)) + text[at:]
    data = text.encode("utf-8", "surrogatepass")
    if draw(st.integers(0, 7)) == 0:
        at = draw(st.integers(0, len(data)))
        data = data[:at] + draw(st.sampled_from([b"\xff", b"\xc3", b"\xed\xa0\x80"])) + data[at:]
    return data


def check_reader(reader: str, data: bytes) -> None:
    suffix = {"survey": ".csv", "pairs": ".csv", "answers": ".csv", "votes": ".csv", "prior": ".json", "model": ".json", "tuned_model": ".json", "pddl": ".pddl", "taxonomy": ".txt"}.get(reader, ".yaml")
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / f"input{suffix}"
        path.write_bytes(data)
        try:
            with no_hang():
                READERS[reader](path)
        except TidyplanError as exc:
            message = str(exc)
            assert message.startswith(str(path)), message  # names the file
            assert message.strip() and len(message) < 5000


# The time bound is readers.no_hang (60 s an example): the machine is shared, so no per-example deadline;
# a hang or an exponential walk (billion laughs) goes far past it.
PROPERTY = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@pytest.mark.parametrize("reader", sorted(SEEDS))
def test_every_reader_gives_a_result_or_a_named_error(reader):
    @PROPERTY
    @given(damaged(SEEDS[reader]))
    def prop(data):
        check_reader(reader, data)

    prop()


def test_every_reader_is_covered():
    assert set(SEEDS) == set(READERS)


@PROPERTY
@given(st.lists(st.sampled_from(list("{}'\"\\ ab;|&$`\n") + ["{domain}", "{problem}", "{plan}"]), max_size=20))
def test_planner_command_templates_are_refused_or_build_an_argument_list(pieces):
    template = "".join(pieces)
    from tidyplan.planning.planners import Task, get_planner

    try:
        planner = get_planner("cmd:" + template)
    except TidyplanError:
        return
    task = Task(domain=Path("/d.pddl"), problem=Path("/p.pddl"), plan=Path("/w/plan"), workdir=Path("/w"),
                params={}, timeout=1.0, up_problem=None)
    argv = planner.command(task)
    assert argv and all(isinstance(a, str) for a in argv)  # an argument list: never a shell string


@PROPERTY
@given(st.sampled_from(["survey", "pairs"]), st.lists(st.sampled_from(["Tea", "tea", " tea", "te\u0301a", "tèa",
                                                                       "rice", "RICE", "salt"]), min_size=2, max_size=6))
def test_names_differing_only_in_case_never_become_two_objects(reader, names):
    rows = [f"{a},{b},1" for a, b in zip(names, names[1:])]
    head = "user,object_a,object_b,rating\n" if reader == "survey" else ""
    text = head + "".join((f"u,{r}\n" if reader == "survey" else f"{r}\n") for r in rows)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "x.csv"
        path.write_text(text, encoding="utf-8")
        try:
            result = READERS[reader](path)
        except TidyplanError:
            return
    objects = {o for p in (result.pairs if reader == "survey" else result) for o in p}
    assert len({o.casefold() for o in objects}) == len(objects)


@PROPERTY
@given(st.lists(st.lists(st.sampled_from(["Tea", "tea", " tea", "te\u0301a", "t\u00e9a", "rice", "RICE", ",", ", ",
                                          "", " ", "\x1b[2J", "\u202e", "salt"]), max_size=5).map("".join),
                max_size=4),
       st.lists(st.sampled_from(["tea", "Rice", "salt"]), max_size=2, unique=True))
def test_objects_options_give_distinct_clean_names_or_a_named_error(values, placed):
    from tidyplan.cli.options import object_list
    from tidyplan.naming import object_name

    try:
        names = object_list(values, placed=placed)
    except TidyplanError:
        return
    assert all(n == object_name(n) and "," not in n for n in names)       # NFC, trimmed, printable, split
    everyone = {*names, *placed}
    assert len({n.casefold() for n in everyone}) == len(everyone)          # no two differ only in case
    assert names == list(dict.fromkeys(names))                             # each once, first occurrence kept
