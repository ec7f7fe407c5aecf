"""A whole tidy-up episode with the real simulator, perception, preference model, experts and planner."""

import importlib.util
import json

import pytest

from tidyplan.cli import main
from tidyplan.episode import EpisodeConfig, choose_table_objects, fitted_model, run_episode, score
from tidyplan.errors import InputError
from tidyplan.scenarios import load_scenario

needs_planning = pytest.mark.skipif(importlib.util.find_spec("tidyplan.planning.solve") is None,
                                    reason="the planning layer has not landed")


def _config(tmp_path, **kw):
    return EpisodeConfig(cache_dir=str(tmp_path / "cache"), images=False, **kw)


@needs_planning
def test_episode_puts_every_table_object_where_it_was_assigned(tmp_path, capsys):
    out = tmp_path / "run"
    code = main(["episode", "--user", "3", "--seed", "1", "--objects", "2", "--out", str(out),
                 "--cache", str(tmp_path / "cache")])
    verdict = capsys.readouterr().out.strip().splitlines()[-1]
    assert code == 0 and verdict.startswith("episode OK")
    report = json.loads((out / "report.json").read_text())
    assert report["synthetic"] is True
    assert len(report["table_objects"]) == 2
    # the final world state (physics, not the plan) holds every goal
    for obj, shelf in report["assignment"].items():
        assert report["final"][obj] == shelf
    assert report["scores"]["achieved"] == 2
    for name in ("before.png", "after.png", "problem.pddl", "domain.pddl", "plan.txt", "summary.txt"):
        assert (out / name).stat().st_size > 0, name
    plan = (out / "plan.txt").read_text()
    assert plan.count("(place ") == 2 and plan.count("(pick ") == 2


@needs_planning
def test_a_slipping_grasp_is_recovered_by_replanning(tmp_path):
    cfg = _config(tmp_path, user=0, seed=0, n_table=2)
    victim = choose_table_objects(load_scenario("groceries").arrangements[0], 2, 0)[0]
    result = run_episode(EpisodeConfig(**{**cfg.__dict__, "faults": ((victim, "slip"),)}))
    ex = result.execution
    assert ex["ok"], ex["reason"]
    assert ex["replans"] >= 1
    failed = [s for s in ex["steps"] if not s["ok"]]
    assert failed and failed[0]["action"] == "pick" and victim in failed[0]["args"]
    assert "slipped" in failed[0]["reason"]
    assert len(ex["plans"]) == 1 + ex["replans"]
    assert all(result.final[o] == result.assignment[o] for o in result.table_objects)


@needs_planning
def test_a_grasp_that_always_slips_sets_that_object_aside_and_the_rest_is_tidied(tmp_path):
    arrangement = load_scenario("groceries").arrangements[2]
    victim, other = choose_table_objects(arrangement, 2, 4)
    cfg = _config(tmp_path, user=2, seed=4, n_table=2, max_replans=1, faults=((victim, "slip-always"),))
    result = run_episode(cfg, out=tmp_path / "run")
    ex = result.execution
    assert not ex["ok"] and ex["replans"] == 2  # one retry of the victim, one plan without it
    assert ex["reason"].startswith("partial tidy-up: set aside " + victim) and "slipped" in ex["reason"]
    assert list(ex["set_aside"]) == [victim] and "after 1 re-plans" in ex["set_aside"][victim]
    assert result.final[victim] == "table"
    # the other object was placed, checked in physics, after the victim was set aside
    assert result.final[other] == result.assignment[other]
    per = result.scores["per_object"]
    assert per[victim]["status"] == "set aside" and per[other]["status"] == "placed"
    assert result.verdict.startswith("episode PARTIAL: 1/2 placed") and "set aside: " + victim in result.verdict
    report = json.loads((tmp_path / "run" / "report.json").read_text())
    assert report["scores"]["per_object"][victim]["status"] == "set aside"
    assert report["files"]["plan-replan-2.txt"] == "plan-replan-2.txt"
    assert report["preferences"]["model"].endswith(".json") and report["preferences"]["ratings"]


@needs_planning
def test_a_user_the_scenario_lacks_is_a_clear_input_error(tmp_path):
    with pytest.raises(InputError, match="--user must be between 0 and 14"):
        run_episode(_config(tmp_path, user=99))


@needs_planning
def test_an_unknown_planner_is_refused_before_anything_runs(tmp_path, capsys):
    code = main(["episode", "--planner", "nosuch", "--cache", str(tmp_path / "cache")])
    assert code != 0 and "unknown planner 'nosuch'" in capsys.readouterr().err


def test_the_fitted_model_is_cached_and_reused(tmp_path):
    cfg = _config(tmp_path)
    ratings = load_scenario("groceries").ratings
    first, path, cached = fitted_model(cfg, ratings)
    again, path2, cached2 = fitted_model(cfg, ratings)
    assert (cached, cached2) == (False, True) and path == path2
    assert [p.name for p in path.parent.iterdir()] == [path.name]  # no temporary left behind
    assert again.predict_new_user({("coffee", "tea"): 1.0}, [("salt", "pepper")]) == pytest.approx(
        first.predict_new_user({("coffee", "tea"): 1.0}, [("salt", "pepper")]))


def test_the_model_cache_key_follows_the_ratings_not_their_order():
    from tidyplan.episode import _ratings_digest
    from tidyplan.preferences import Ratings

    records = list(load_scenario("toys").ratings.records())
    digest = _ratings_digest(Ratings.from_records(records))
    assert _ratings_digest(Ratings.from_records(records[::-1])) == digest
    changed = [records[0][:3] + (0.0 if records[0][3] else 1.0,)] + records[1:]
    assert _ratings_digest(Ratings.from_records(changed)) != digest
    assert _ratings_digest(Ratings.from_records(records[1:])) != digest


def test_score_counts_moves_as_the_paper_defines_d():
    truth = {"tea": "shelf_1", "coffee": "shelf_1", "salt": "shelf_2", "rice": "shelf_3"}
    assignment = {"tea": "shelf_1", "salt": "shelf_3"}
    final = {"tea": "shelf_1", "salt": "shelf_3"}
    final_all = {**truth, **final}
    s = score(["tea", "salt"], assignment, final, truth, final_all)
    assert s["achieved"] == 2 and s["on_participant_shelf"] == 1 and s["chose_participant_shelf"] == 1
    assert s["d"] == pytest.approx(0.5)  # one of the two objects must move


def test_an_object_that_fell_over_in_its_place_is_not_counted_placed():
    assignment = {"robot figure": "box_1", "ball": "box_2", "kite": "box_3"}
    final = dict(assignment)
    check = {"ok": True, "inside": True, "upright": True, "at_rest": True}
    verdicts = {"robot figure": {"physics": {**check, "ok": False, "upright": False}},
                "ball": {"physics": check}, "kite": {"physics": {**check, "ok": False, "at_rest": False}}}
    s = score(list(assignment), assignment, final, None, final, verdicts)
    statuses = {o: row["status"] for o, row in s["per_object"].items()}
    assert s["achieved"] == 1
    assert statuses == {"robot figure": "fell over", "ball": "placed", "kite": "failed its check"}
    assert score(list(assignment), assignment, final, None, final)["achieved"] == 3  # no checks: by place


def test_learning_writes_only_to_learn_to_and_the_scored_participant_is_held_out(tmp_path):
    from tidyplan.episode import learn, learned_column, survey_ratings

    target = tmp_path / "grown" / "ratings.csv"
    cfg = _config(tmp_path, user=4, seed=2, learn_to=str(target))
    scenario = load_scenario("groceries")
    final = {o: c for c, objs in scenario.arrangements[4].items() for o in objs}
    path = learn(cfg, learned_column("groceries", 4, 2), scenario.ratings, final)
    assert path == target and target.is_file()
    assert not (tmp_path / "cache").exists()  # nothing went into the shared cache
    # the default data stays the scenario's survey: nothing learned is picked up silently
    plain, what = survey_ratings(cfg, scenario)
    assert len(plain.users) == len(scenario.ratings.users) and "synthetic groceries survey" in what["ratings"]
    # given back with --ratings, the column is used for other participants ...
    other = EpisodeConfig(**{**cfg.__dict__, "user": 5, "ratings_path": str(target)})
    grown, what = survey_ratings(other, scenario)
    assert len(grown.users) == len(scenario.ratings.users) + 1 and what["held_out_users"] == []
    column = grown.user_ratings("episode_groceries_u4_s2")
    assert column[("coffee", "tea")] == (1.0 if final["coffee"] == final["tea"] else 0.0)
    # ... and held out when participant 4 is the one scored
    same = EpisodeConfig(**{**cfg.__dict__, "ratings_path": str(target)})
    held, what = survey_ratings(same, scenario)
    assert what["held_out_users"] == ["episode_groceries_u4_s2"] and len(held.users) == len(scenario.ratings.users)


def test_learn_without_learn_to_is_refused(tmp_path, capsys):
    code = main(["episode", "--learn", "--cache", str(tmp_path / "cache")])
    assert code == 3 and "--learn needs --learn-to PATH" in capsys.readouterr().err
    assert not (tmp_path / "cache").exists()


@needs_planning
@pytest.mark.parametrize("option", ["--slip", "--slip-always"])
def test_a_fault_on_an_object_not_on_the_table_names_the_ones_that_are(tmp_path, capsys, option):
    on_table = choose_table_objects(load_scenario("groceries").arrangements[3], 5, 1)
    code = main(["episode", "--user", "3", "--seed", "1", option, "sugr", "--cache", str(tmp_path / "cache")])
    err = capsys.readouterr().err
    assert code == 3 and f"{option} 'sugr': not on the table" in err
    assert ", ".join(on_table) in err


def test_out_refuses_a_non_empty_folder_and_force_clears_only_an_episodes_files(tmp_path):
    from tidyplan.episode import prepare_out

    out = tmp_path / "run"
    out.mkdir()
    for name in ("report.json", "plan.txt", "plan-replan-2.txt", "problem-replan-2.pddl", "after.png"):
        (out / name).write_text("{}" if name == "report.json" else "stale")
    with pytest.raises(InputError, match=r"is not empty .*--force"):
        prepare_out(out, force=False)
    prepare_out(out, force=True)
    assert list(out.iterdir()) == []
    (out / "my notes.txt").write_text("mine")
    (out / "plan.txt").write_text("stale")
    with pytest.raises(InputError, match="holds files no episode wrote \\(my notes.txt\\)"):
        prepare_out(out, force=True)
    assert (out / "my notes.txt").read_text() == "mine" and (out / "plan.txt").exists()
    prepare_out(tmp_path / "new" / "deeper", force=False)
    assert (tmp_path / "new" / "deeper").is_dir()


def test_the_cli_refuses_a_used_out_folder_before_running(tmp_path, capsys):
    out = tmp_path / "run"
    out.mkdir()
    (out / "report.json").write_text("{}")
    code = main(["episode", "--out", str(out), "--cache", str(tmp_path / "cache")])
    assert code == 3 and "is not empty" in capsys.readouterr().err


OWN_ROOM = """\
seed: 2
furniture:
  - {shelf: Pantry, shelves: [Pantry Low, Pantry High], at: [0.0, 2.42], facing: -y, width: 0.9}
  - {table: Desk, at: [0.0, -1.6], size: [1.0, 0.6]}
objects:
  olive oil: Pantry Low
  vinegar: Pantry Low
  coffee: Pantry High
  tea: Pantry High
  Gizmo-3000: Desk        # a name no catalog, survey or hierarchy knows
"""


@needs_planning
@pytest.mark.parametrize("kind, experts", [("paper", None), ("tuned", None), ("paper", "household"),
                                           ("paper", "crowd")])
def test_an_episode_in_the_users_own_room_keeps_names_and_uses_the_given_model(tmp_path, capsys, kind, experts):
    room = tmp_path / "room.yaml"
    room.write_text(OWN_ROOM)
    ratings = load_scenario("groceries").ratings
    if kind == "paper":
        _, model_path, _ = fitted_model(_config(tmp_path), ratings)
    else:  # a `tidyplan fit --tuned` file: our engine's user ridge solves the person
        from tidyplan.preferences.tuned import TunedPreferenceModel

        model_path = tmp_path / "tuned.json"
        TunedPreferenceModel().fit(ratings).save(model_path)
    out = tmp_path / "run"
    code = main(["episode", "--scene", str(room), "--model", str(model_path), "--out", str(out), "--no-images",
                 "--cache", str(tmp_path / "cache"), *(["--experts", experts] if experts else [])])
    verdict = capsys.readouterr().out.strip().splitlines()[-1]
    assert code == 0 and verdict.startswith("episode OK: 1/1 placed as planned, 0 re-plans")
    report = json.loads((out / "report.json").read_text())
    assert report["table_objects"] == ["Gizmo-3000"] and report["synthetic"] is False
    target = report["assignment"]["Gizmo-3000"]
    assert target in ("Pantry Low", "Pantry High") and report["final"]["Gizmo-3000"] == target
    assert report["observed_shelves"] == {"Pantry Low": ["olive oil", "vinegar"], "Pantry High": ["coffee", "tea"]}
    assert report["preferences"]["model"] == str(model_path) and "--model" in report["preferences"]["ratings"]
    assert report["preferences"]["engine_kind"] == kind
    # the objects the model never saw go through the learned choice over the scenario's experts or those given
    assert report["preferences"]["experts"] == (experts or "groceries expert set")
    gizmo = report["scores"]["per_object"]["Gizmo-3000"]
    assert gizmo["source"] != "collaborative model" and 0 < gizmo["confidence"] <= 1
    assert ("embedding" in gizmo["how"]) == (experts == "household")  # the household set's embedding voted
    if experts == "crowd":  # a container voter alone: it does not know these shelves, the sizes guess
        assert gizmo["source"] == "container sizes"
    assert report["scores"]["d"] is None and report["scores"]["per_object"]["Gizmo-3000"]["status"] == "placed"
    # the planner saw PDDL names; the plan file maps them back to the names as written
    assert '"Gizmo-3000"' in (out / "problem.pddl").read_text()


@pytest.mark.parametrize("argv, message", [
    (["--scene", "ROOM", "--user", "2"], "--user and --objects choose a scenario participant"),
    (["--ratings", "a.csv", "--model", "m.json"], "give --ratings SURVEY.csv or --model MODEL.json, not both"),
    (["--scene", "ROOM", "--slip", "sugar"], "--slip 'sugar': not on the table; the objects on the table are Gizmo-3000"),
    (["--scene", "nosuch.yaml"], "nosuch.yaml: no such file"),
    (["--scene", "ROOM", "--experts", "household,nosuch"], "unknown expert 'nosuch'"),
])
def test_bad_episode_options_are_input_errors(tmp_path, capsys, argv, message):
    room = tmp_path / "room.yaml"
    room.write_text(OWN_ROOM)
    argv = [str(room) if a == "ROOM" else a for a in argv]
    code = main(["episode", *argv, "--cache", str(tmp_path / "cache")])
    err = capsys.readouterr().err
    assert code == 3 and message in err, err


def test_unknown_episode_experts_are_refused_before_out_is_touched(tmp_path, capsys):
    out = tmp_path / "run"
    code = main(["episode", "--experts", "household,nosuch", "--out", str(out), "--cache", str(tmp_path / "cache")])
    assert code == 3 and "unknown expert 'nosuch'" in capsys.readouterr().err
    assert not out.exists() or not any(out.iterdir())
    with pytest.raises(InputError, match="names in one string"):
        EpisodeConfig(experts=["household"])
    with pytest.raises(InputError, match="episode model_path names no file"):  # not "no model given"
        EpisodeConfig(model_path="")


def test_a_room_with_nothing_on_its_table_is_refused(tmp_path, capsys):
    room = tmp_path / "room.yaml"
    room.write_text(OWN_ROOM.replace("Gizmo-3000: Desk ", "Gizmo-3000: Pantry Low "))
    code = main(["episode", "--scene", str(room), "--cache", str(tmp_path / "cache")])
    assert code == 3 and "nothing to tidy: no object stands on a table" in capsys.readouterr().err


def test_the_persons_own_arrangement_stands_for_its_pairs():
    from tidyplan.episode import predict_pairs

    from tidyplan.preferences import PreferenceModel

    model = PreferenceModel(k=3, reg=0.01, seed=0).fit(load_scenario("groceries").ratings)
    observed = {"shelf_1": ["coffee", "tea"], "shelf_2": ["rice", "pasta"]}
    plain = predict_pairs(model, None, observed, ["WD-40"])
    assert plain.source[("WD-40", "coffee")] == "none"
    told = predict_pairs(model, None, observed, ["WD-40"], {"garage": ["WD-40", "coffee"], "hall": ["tea"]})
    assert told.ratings[("WD-40", "coffee")] == 1.0 and told.source[("WD-40", "coffee")] == "probe"
    assert told.ratings[("coffee", "tea")] == 1.0  # the room's own evidence wins where both speak
