"""Housekeep-format crowd annotations become rooms: placed objects, new objects and what counts as right."""

import csv

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tidyplan.errors import InputError
from tidyplan.scenarios.housekeep import default_path, load_rooms, read_votes

HEADER = ["room", "receptacle", "object", "split", "tidy_votes", "untidy_votes", "mean_tidy_rank"]


def write(path, rows):
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(HEADER)
        w.writerows(rows)
    return path


def test_rooms_place_seen_objects_in_their_most_voted_receptacle(tmp_path):
    path = write(tmp_path / "a.csv", [
        ["kitchen", "fridge", "milk", "train", 9, 0, 1.0], ["kitchen", "shelf", "milk", "train", 7, 0, 2.0],
        ["kitchen", "shelf", "rice", "train", 8, 0, 1.0], ["kitchen", "sink", "rice", "train", 2, 5, 1.0],
        ["kitchen", "fridge", "cheese", "val", 10, 0, 1.0], ["kitchen", "shelf", "cheese", "val", 6, 0, 1.5],
        ["kitchen", "sink", "sponge", "val", 9, 0, 1.0],      # right only where no seen object is: left out
        ["kitchen", "shelf", "lamp", "val", 5, 0, 1.0],       # 5 votes: not right anywhere
    ])
    (room,) = load_rooms(path)
    assert room.arrangement() == {"fridge": ["milk"], "shelf": ["rice"]}
    assert room.new == {"cheese": ("fridge", "shelf")}
    assert room.right_for_seen() == {"milk": ("fridge", "shelf"), "rice": ("shelf",)}


def test_bad_files_are_named_with_their_line(tmp_path):
    with pytest.raises(InputError, match="missing column"):
        load_rooms(write_raw(tmp_path / "b.csv", "room,object\nkitchen,milk\n"))
    with pytest.raises(InputError, match=r"c.csv:3: tidy_votes 'many'"):
        load_rooms(write(tmp_path / "c.csv", [["k", "fridge", "milk", "train", 9, 0, 1], ["k", "shelf", "x", "train", "many", 0, 1]]))
    with pytest.raises(InputError, match="splits 'train' and 'val'"):
        load_rooms(write(tmp_path / "d.csv", [["k", "fridge", "milk", "train", 9, 0, 1], ["j", "shelf", "milk", "val", 9, 0, 1]]))
    with pytest.raises(InputError, match="cannot read|is a folder"):
        load_rooms(tmp_path)


def write_raw(path, text):
    path.write_text(text, encoding="utf-8")
    return path


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.text(max_size=300))
def test_any_text_is_read_or_refused_by_name(tmp_path, text):
    path = tmp_path / "any.csv"
    path.write_text("room,receptacle,object,split,tidy_votes\n" + text, encoding="utf-8")
    try:
        read_votes(path)
    except InputError as exc:
        assert "any.csv" in str(exc)


@pytest.mark.skipif(default_path() is None, reason="the Housekeep development file (shared/data/housekeep-dev) is not here")
def test_the_development_rooms_hold_about_two_hundred_new_placements():
    rooms = load_rooms()
    assert len(rooms) == 16  # of 17: the exercise room has no train object in a receptacle 6 annotators agree on
    assert 180 <= sum(len(r.new) for r in rooms) <= 220
    assert not {o for r in rooms for o in r.seen} & {o for r in rooms for o in r.new}


def test_a_split_can_be_reassigned_object_by_object_for_cross_validation(tmp_path):
    path = write(tmp_path / "cv.csv", [
        ["kitchen", "fridge", "milk", "train", 9, 0, 1.0], ["kitchen", "fridge", "cheese", "train", 8, 0, 1.0],
        ["kitchen", "shelf", "rice", "train", 8, 0, 1.0], ["kitchen", "shelf", "pasta", "train", 7, 0, 1.0],
    ])
    (room,) = load_rooms(path, new="fold", splits={"cheese": "fold", "pasta": "fold"})
    assert room.seen == {"milk": "fridge", "rice": "shelf"} and room.new == {"cheese": ("fridge",), "pasta": ("shelf",)}
    (room,) = load_rooms(path, new="none", splits={"cheese": "held out"})
    assert set(room.seen) == {"milk", "rice", "pasta"} and room.new == {}


@pytest.mark.skipif(default_path() is None, reason="the Housekeep development file (shared/data/housekeep-dev) is not here")
@pytest.mark.parametrize("by", ["objects", "kinds"])
def test_cross_validation_folds_hold_each_train_object_out_once(by):
    from tidyplan.experiments.housekeep import fold_cases

    folds = fold_cases(by=by)
    assert len(folds) == 5
    new = [o for _, regimes in folds for case in regimes["rooms"] for o in case.truth]
    by_fold = [{o for case in regimes["rooms"] for o in case.truth} for _, regimes in folds]
    assert all(not (a & b) for i, a in enumerate(by_fold) for b in by_fold[i + 1:])
    for (seen, regimes), fold in zip(folds, by_fold):
        assert not fold & {o for sc in seen for o in sc.seen}  # the prior never sees the fold's objects
        for case in regimes["small homes"]:
            assert 2 <= len(case.arrangement) <= 5 and all(2 <= len(v) <= 5 for v in case.arrangement.values())
            assert all(rs <= set(case.arrangement) and rs for rs in case.truth.values())
    assert 800 <= len(new) <= 1100


@pytest.mark.parametrize("pantry_says, at_weight_8", [("shelf", 1.0), ("fridge", 0.0)])
def test_the_headroom_reads_a_new_objects_labels_in_the_other_rooms_only(tmp_path, pantry_says, at_weight_8):
    from tidyplan.experiments.housekeep import headroom, housekeep_cases, learned_placements

    rows = []
    for room in ("kitchen", "pantry"):
        rows += [[room, "fridge", "milk", "train", 9, 0, 1.0], [room, "fridge", "butter", "train", 9, 0, 1.0],
                 [room, "shelf", "rice", "train", 9, 0, 1.0]]
    # jam belongs on the kitchen's shelf; in the pantry, where the annotators say `pantry_says`
    rows += [["kitchen", "shelf", "jam", "val", 8, 0, 1.0], ["kitchen", "fridge", "jam", "val", 1, 5, 2.0],
             ["pantry", pantry_says, "jam", "val", 8, 0, 1.0]]
    path = write(tmp_path / "h.csv", rows)
    cases = housekeep_cases(path)
    curve = dict(headroom(cases, learned_placements(cases, []), path=path, weights=(0.0, 8.0)))
    # with the sizes alone (no expert) both jars go to the fuller fridge; the other room's labels move
    # each towards what that room says, never what the room scored says
    assert curve[0.0] == (0.5 if pantry_says == "fridge" else 0.0)
    assert curve[8.0] == at_weight_8
