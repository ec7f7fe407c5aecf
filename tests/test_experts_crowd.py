"""The crowd receptacle model: fitted on crowd votes, saved and loaded safely, heard by the learned method only."""

import csv
import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tidyplan.cli import main
from tidyplan.errors import InputError
from tidyplan.experiments import crowd_model
from tidyplan.preferences.experts.crowd import CROWD_FILE, WEIGHT, CrowdVoter
from tidyplan.preferences.experts.placement import place_objects
from tidyplan.preferences.experts.registry import make_expert, resolve_container_voters, resolve_experts
from tidyplan.scenarios.housekeep import default_path

FOOD = ["milk", "cheese", "butter", "eggs", "ham", "lettuce"]
BOOKS = ["novel", "atlas", "dictionary", "photo album", "comic book", "notebook"]
CLEANING = ["dish soap", "scrub brush", "bleach", "dishcloth", "detergent", "steel wool"]


def _votes_csv(path):
    """Two rooms of made-up votes: food in the fridge, books on the shelf, cleaning things by the sink."""
    where = {**{o: "fridge" for o in FOOD}, **{o: "shelf" for o in BOOKS}, **{o: "sink" for o in CLEANING}}
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["room", "receptacle", "object", "split", "tidy_votes", "untidy_votes", "mean_tidy_rank"])
        for room in ("kitchen", "pantry_room"):
            for o, right in where.items():
                for r in ("fridge", "shelf", "sink"):
                    w.writerow([room, r, o, "train", 9 if r == right else 1, 0 if r == right else 8, 1.0])
    return path


@pytest.fixture(scope="module")
def voter(tmp_path_factory):
    return crowd_model.fit(_votes_csv(tmp_path_factory.mktemp("crowd") / "votes.csv"),
                           embeddings=make_expert("embedding").embeddings)


def test_the_fitted_model_puts_new_objects_where_the_crowd_puts_their_kind(voter):
    assert sorted(voter.receptacles) == ["fridge", "shelf", "sink"] and voter.context == ("fridge", "shelf", "sink")
    new = ["yogurt", "encyclopedia", "dish brush"]
    Z = voter.logits(new, ["Fridge", "shelf", "sink"])
    assert [["Fridge", "shelf", "sink"][k] for k in Z.argmax(axis=1)] == ["Fridge", "shelf", "sink"]
    # a home with a container it was not fitted on is not a crowd's room: no vote at all
    assert np.isnan(voter.logits(new, ["fridge", "shelf", "sink", "garden shed"])).all()
    assert np.isnan(voter.logits(["?!"], ["fridge", "shelf"])).all()  # nothing to embed: no vote, no error
    # the home's containers are context: the same pair of containers scores differently beside a third
    assert not np.allclose(voter.logits(["yogurt"], ["fridge", "shelf"])[0],
                           voter.logits(["yogurt"], ["fridge", "shelf", "sink"])[0, :2])


def test_votes_are_centred_and_spoken_only_where_every_container_is_known(voter):
    V = voter.votes(["yogurt", "?!"], ["fridge", "shelf", "sink"])
    assert abs(V[0].sum()) < 1e-12 and V[0, 0] > 0 and not V[1].any()
    assert not voter.votes(["yogurt"], ["fridge", "shelf", "garden shed"]).any()
    assert not voter.votes(["yogurt"], ["fridge"]).any()


def test_a_home_whose_containers_no_one_room_holds_is_not_a_crowds_room(voter):
    import dataclasses

    assert voter.rooms == {"kitchen": {"fridge", "shelf", "sink"}, "pantry_room": {"fridge", "shelf", "sink"}}
    split = dataclasses.replace(voter, rooms={"kitchen": frozenset({"fridge", "shelf"}), "bath": frozenset({"sink"})})
    assert split.knows_home(["Fridge", "shelf"]) and not split.knows_home(["fridge", "sink"])
    assert np.isnan(split.logits(["yogurt"], ["fridge", "sink"])).all()
    assert np.isfinite(split.logits(["yogurt"], ["fridge", "shelf"])).all()
    assert dataclasses.replace(voter, rooms={}).knows_home(["fridge", "sink"])  # no rooms: no room check


def test_a_home_that_sorts_against_the_crowd_turns_it_down(voter, monkeypatch):
    import dataclasses

    from tidyplan.preferences.experts import choice

    embedding, strong = [make_expert("embedding")], [dataclasses.replace(voter, weight=4.0)]
    # this person keeps books in the fridge, food in the sink and cleaning things on the shelf
    theirs = {"fridge": BOOKS[:3], "sink": FOOD[:3], "shelf": CLEANING[:3]}
    crowds = {"fridge": FOOD[:3], "shelf": BOOKS[:3], "sink": CLEANING[:3]}
    new = [FOOD[4], BOOKS[4], CLEANING[4]]
    mine = place_objects(theirs, new, embedding, container_voters=strong)
    assert mine.votes[FOOD[4]]["crowd"]["weights"]["share"] < 0.01
    assert mine.assignment == {FOOD[4]: "sink", BOOKS[4]: "fridge", CLEANING[4]: "shelf"}
    agreed = place_objects(crowds, new, embedding, container_voters=strong)
    assert agreed.votes[FOOD[4]]["crowd"]["weights"]["share"] > 0.95
    assert agreed.assignment == {FOOD[4]: "fridge", BOOKS[4]: "shelf", CLEANING[4]: "sink"}
    # a crowd heard in full would have put the person's things where the crowd keeps them
    monkeypatch.setattr(choice, "voter_shares", lambda Z, O, Y: np.ones(O.shape[1]))
    assert place_objects(theirs, new, embedding, container_voters=strong).assignment == agreed.assignment


def test_save_and_load_keep_the_votes_and_bad_files_are_named(voter, tmp_path):
    path = tmp_path / "crowd.json"
    voter.save(path)
    back = CrowdVoter.load(path, embeddings=voter.embeddings)
    names, conts = ["yogurt", "atlas", "mop"], ["fridge", "shelf", "sink"]
    assert np.allclose(back.logits(names, conts), voter.logits(names, conts), atol=1e-3)
    assert back.weight == WEIGHT and back.note == voter.note and back.rooms == voter.rooms
    good = json.loads(path.read_text())
    no_rooms = tmp_path / "no_rooms.json"
    no_rooms.write_text(json.dumps({k: v for k, v in good.items() if k != "rooms"}))
    assert CrowdVoter.load(no_rooms, embeddings=voter.embeddings).rooms == {}
    bad = {"format.json": {**good, "format": "something else"},
           "short.json": {**good, "receptacles": {"fridge": {"bias": 0.0, "weights": [1.0, 2.0]}}},
           "nan.json": {**good, "receptacles": {"fridge": {"bias": float("nan"), "weights": [0.0] * 384}}},
           "weight.json": {**good, "weight": -1},
           "context.json": {**good, "context": ["fridge", "garden shed"]},
           "rooms.json": {**good, "rooms": {"kitchen": "fridge"}},
           "list.json": [1, 2]}
    for name, body in bad.items():
        (tmp_path / name).write_text(json.dumps(body))
        with pytest.raises(InputError, match=name):
            CrowdVoter.load(tmp_path / name)
    (tmp_path / "broken.json").write_text('{"format": ')
    with pytest.raises(InputError, match="broken.json"):
        CrowdVoter.load(tmp_path / "broken.json")


def test_only_the_learned_method_hears_the_crowd(voter):
    # the shelf holds most, and our experts know neither the objects nor what the containers hold
    arrangement = {"fridge": ["thing one"], "shelf": ["thing two", "thing three", "thing four"],
                   "sink": ["thing five"]}
    experts = [make_expert("colour")]
    without = place_objects(arrangement, ["yogurt", "dish brush"], experts)
    assert without.assignment == {"yogurt": "shelf", "dish brush": "shelf"}
    heard = place_objects(arrangement, ["yogurt", "dish brush"], experts, container_voters=[voter])
    assert heard.assignment == {"yogurt": "fridge", "dish brush": "sink"}
    assert heard.votes["yogurt"]["crowd"]["knows"] and "crowd" in heard.how["yogurt"]
    paper = place_objects(arrangement, ["yogurt"], [make_expert("embedding")], method="paper", container_voters=[voter])
    assert paper == place_objects(arrangement, ["yogurt"], [make_expert("embedding")], method="paper")


def test_fitting_on_votes_with_nothing_to_learn_is_a_named_error(tmp_path):
    path = tmp_path / "votes.csv"
    path.write_text("room,receptacle,object,split,tidy_votes\nkitchen,fridge,milk,val,9\nkitchen,shelf,jam,train,3\n")
    with pytest.raises(InputError, match="votes.csv.*nothing to learn from"):
        crowd_model.fit(path)
    assert crowd_model.main(["--annotations", str(path), "--out", str(tmp_path / "m.json")]) == InputError.exit_code
    assert not (tmp_path / "m.json").exists()


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.text(max_size=12), min_size=1, max_size=4), st.lists(st.text(max_size=12), min_size=1, max_size=4))
def test_any_names_give_a_vote_or_none_never_an_error(voter, objects, containers):
    Z = voter.logits(objects, containers)
    assert Z.shape == (len(objects), len(containers))
    known = [voter.knows_container(c) for c in containers]
    assert np.isnan(Z[:, [not k for k in known]]).all()
    assert np.isfinite(voter.votes(objects, containers)).all()


def test_the_household_set_brings_the_shipped_crowd_model_and_the_cli_names_it(tmp_path, capsys):
    (crowd,) = resolve_container_voters(["household"])
    assert crowd.name == "crowd" and "bottom cabinet" in crowd.receptacles and crowd.weight == WEIGHT
    assert resolve_container_voters(["wordnet", "embedding"]) == []
    assert "crowd" not in [e.name for e in resolve_experts(["household", "crowd"])]
    arr = tmp_path / "arr.yaml"
    arr.write_text("fridge: [thing one]\nshelf: [thing two, thing three, thing four]\nsink: [thing five]\n")
    assert main(["place", "--arrangement", str(arr), "--objects", "yogurt", "--experts", "crowd", "--explain"]) == 0
    out = capsys.readouterr()
    assert "crowd (weights logit +1.00, share " in out.err
    assert main(["place", "--arrangement", str(arr), "--objects", "yogurt", "--experts", "crowd",
                 "--method", "paper"]) == InputError.exit_code
    assert "only the learned method" in capsys.readouterr().err


def test_a_set_can_leave_one_out_and_leaving_out_what_is_not_there_is_an_error(tmp_path, capsys):
    everyone = [e.name for e in resolve_experts(["household"])]
    assert [e.name for e in resolve_experts(["household", "-household"])] == [n for n in everyone if n != "household"]
    assert resolve_container_voters(["household", "-crowd"]) == []
    assert [e.name for e in resolve_experts(["household", "-crowd"])] == everyone
    with pytest.raises(InputError, match="cannot leave out 'crowd'"):
        resolve_container_voters(["wordnet", "-crowd"])
    arr = tmp_path / "arr.yaml"
    arr.write_text("fridge: [milk]\nshelf: [book, vase]\n")
    assert main(["place", "--arrangement", str(arr), "--objects", "yogurt", "--experts", "household,-colur"]) == InputError.exit_code
    assert "cannot leave out 'colur'" in capsys.readouterr().err
    assert main(["place", "--arrangement", str(arr), "--objects", "yogurt", "--experts", "household,-crowd",
                 "--explain"]) == 0
    assert "crowd" not in capsys.readouterr().err
    # leaving everything out leaves nobody to ask: a named error, from the CLI and from Python alike
    nobody = "household," + ",".join(f"-{n}" for n in everyone + ["crowd"])
    assert main(["place", "--arrangement", str(arr), "--objects", "yogurt", "--experts", nobody]) == InputError.exit_code
    assert f"no usable expert in --experts {nobody!r}" in capsys.readouterr().err
    from tidyplan.api import place

    with pytest.raises(InputError, match="no usable expert in"):
        place({"fridge": ["milk"], "shelf": ["book", "vase"]}, ["yogurt"], experts=nobody.split(","))


@pytest.mark.skipif(default_path() is None, reason="the Housekeep development file (shared/data/housekeep-dev) is not here")
def test_the_shipped_model_is_what_the_fit_on_housekeep_train_objects_gives():
    shipped = CrowdVoter.load(CROWD_FILE, embeddings=make_expert("embedding").embeddings)
    fitted = crowd_model.fit(embeddings=shipped.embeddings)
    assert sorted(fitted.receptacles) == sorted(shipped.receptacles)
    for r, (w, b) in fitted.receptacles.items():
        assert np.allclose(shipped.receptacles[r][0], w, atol=1e-6) and abs(shipped.receptacles[r][1] - b) < 1e-6
