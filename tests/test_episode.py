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
def test_a_grasp_that_always_slips_ends_in_a_clear_give_up(tmp_path):
    arrangement = load_scenario("groceries").arrangements[2]
    victim = choose_table_objects(arrangement, 1, 4)[0]
    cfg = _config(tmp_path, user=2, seed=4, n_table=1, max_replans=1, faults=((victim, "slip-always"),))
    result = run_episode(cfg)
    ex = result.execution
    assert not ex["ok"] and ex["replans"] == 1
    assert "gave up after 1 re-plans" in ex["reason"] and "slipped" in ex["reason"]
    assert result.final[victim] == "table"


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


def test_score_counts_moves_as_the_paper_defines_d():
    truth = {"tea": "shelf_1", "coffee": "shelf_1", "salt": "shelf_2", "rice": "shelf_3"}
    assignment = {"tea": "shelf_1", "salt": "shelf_3"}
    final = {"tea": "shelf_1", "salt": "shelf_3"}
    final_all = {**truth, **final}
    s = score(["tea", "salt"], assignment, final, truth, final_all)
    assert s["achieved"] == 2 and s["on_participant_shelf"] == 1 and s["chose_participant_shelf"] == 1
    assert s["d"] == pytest.approx(0.5)  # one of the two objects must move


def test_learning_adds_the_final_arrangement_as_a_new_column(tmp_path):
    from tidyplan.episode import learn, survey_ratings

    cfg = _config(tmp_path, user=4, seed=2, learn=True)
    scenario = load_scenario("groceries")
    final = {o: c for c, objs in scenario.arrangements[4].items() for o in objs}
    path = learn(cfg, scenario, scenario.ratings, final)
    grown, used = survey_ratings(cfg, scenario)
    assert used == path
    assert len(grown.users) == len(scenario.ratings.users) + 1
    column = grown.user_ratings("episode_groceries_u4_s2")
    assert column[("coffee", "tea")] == (1.0 if final["coffee"] == final["tea"] else 0.0)
