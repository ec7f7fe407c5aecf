"""The paper's experiments run end to end on tiny configurations and report what they promise."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tidyplan.cli import main
from tidyplan.experiments import EXPERIMENTS
from tidyplan.experiments.metrics import class_scores, error_distribution, min_moves, round_to_classes, same_partition
from tidyplan.experiments.report import file_stem, format_result, save_result
from tidyplan.scenarios import load_scenario


@pytest.fixture(scope="module")
def groceries():
    return load_scenario("groceries", seed=0)


def test_predictions_round_to_the_nearest_rating_class():
    assert round_to_classes([0.1, 0.26, 0.74, 0.9, -0.2], (0.0, 0.5, 1.0)).tolist() == [0, 0.5, 0.5, 1, 0]
    assert round_to_classes([0.49, 0.51], (0.0, 1.0)).tolist() == [0, 1]


def test_class_scores_and_error_distribution_follow_their_definitions():
    truth = np.array([0, 0, 0.5, 1, 1])
    pred = np.array([0, 0.5, 0.5, 1, 0])
    s = class_scores(truth, pred, (0, 0.5, 1))
    assert s["no"]["precision"] == pytest.approx(1 / 2) and s["no"]["recall"] == pytest.approx(1 / 2)
    assert s["maybe"]["precision"] == pytest.approx(1 / 2) and s["maybe"]["recall"] == 1.0
    assert s["yes"]["precision"] == 1.0 and s["yes"]["recall"] == pytest.approx(1 / 2)
    assert s["mean"]["f"] == pytest.approx(np.mean([0.5, 2 / 3, 2 / 3]))
    assert error_distribution(truth, pred) == {"0": 0.6, "0.5": 0.2, "1": 0.2}


def test_min_moves_matches_containers_optimally():
    truth = {"a": "s1", "b": "s1", "c": "s2", "d": "s3"}
    assert min_moves({"a": "x", "b": "x", "c": "y", "d": "z"}, truth) == 0  # renamed shelves: no move
    assert min_moves({"a": "s1", "b": "s2", "c": "s2", "d": "s3"}, truth) == 1
    assert min_moves({"a": "s1", "b": "s1", "c": "s1", "d": "s1"}, truth) == 2
    assert same_partition([["a", "b"], ["c"]], [["c"], ["b", "a"]])
    assert not same_partition([["a", "b", "c"]], [["c"], ["b", "a"]])


def _check_result(result, name, tables, plots, tmp_path):
    assert result.experiment == name and result.synthetic and result.config["synthetic"]
    assert len(result.tables) == tables and len(result.plots) == plots
    text = format_result(result)
    assert "SYNTHETIC" in text and "paper" in text
    assert "the figures Abdo et al. report" in text  # the paper's experiments print its figures beside ours
    paths = save_result(result, tmp_path)
    doc = json.loads((tmp_path / f"{file_stem(result)}.json").read_text())
    assert doc["synthetic"] is True and doc["experiment"] == name
    pngs = [p for p in paths if p.suffix == ".png"]
    assert len(pngs) == plots and all(p.read_bytes()[:4] == b"\x89PNG" for p in pngs)
    return doc


def test_k_sweep_reports_rmse_per_k_and_f_per_p(groceries, tmp_path):
    result = EXPERIMENTS["k-sweep"](groceries, runs=1, ks=(1, 6), probes=(4, 16), test_users=20, quiet=True)
    doc = _check_result(result, "k-sweep", 2, 2, tmp_path)
    rmse = doc["data"]["rmse"]
    # More latent dimensions reconstruct the known ratings more closely (the paper's first K claim).
    assert rmse["6"] < rmse["1"]
    assert set(doc["data"]["f_mean"]) == {"K=1", "K=6"} and all(len(v) == 2 for v in doc["data"]["f_mean"].values())


def test_new_users_compares_fixed_pair_model_with_batch(groceries, tmp_path):
    result = EXPERIMENTS["new-users"](groceries, runs=1, sizes=(60, 400), probes=(4, 12), test_users=30, quiet=True)
    doc = _check_result(result, "new-users", 2, 2, tmp_path)
    data = doc["data"]
    assert set(data["error_fixed"]) == set(data["error_batch"]) == {"60", "400"}
    assert all(0 <= v <= 1 for v in list(data["error_fixed"].values()) + list(data["error_batch"].values()))
    # More training users give the fixed pair model better F at P=12 (the paper's first new-user claim).
    assert data["f_mean"]["N=400"][1] > data["f_mean"]["N=60"][1]


def test_evaluate_cli_writes_json_and_plots_and_prints_tables(tmp_path, capsys):
    code = main(["evaluate", "new-users", "--runs", "1", "--out", str(tmp_path), "--quiet"])
    out = capsys.readouterr().out
    assert code == 0
    assert "SYNTHETIC" in out and "CF-rand'" in out and "| N" in out
    # --protocol paper is the default: the file names say which protocol made them.
    assert (tmp_path / "new-users-paper.json").exists() and list(tmp_path.glob("new-users-paper_*.png"))
    assert "--protocol paper" in out


def test_evaluate_cli_rejects_bad_options(tmp_path, capsys):
    assert main(["evaluate", "k-sweep", "--arrangements", str(tmp_path)]) == 3
    assert "--ratings" in capsys.readouterr().err
    assert main(["evaluate", "k-sweep", "--ratings", str(tmp_path / "missing.csv")]) == 3
    assert "missing.csv" in capsys.readouterr().err


def _small_groceries(n_users=300, answer=None):
    from tidyplan.preferences import Ratings
    from tidyplan.scenarios import Scenario
    from tidyplan.scenarios import groceries as g

    records, _ = g.survey_records(seed=1, n_users=n_users, answer=answer)
    return Scenario("groceries-small", Ratings.from_records(records), sorted(g.SURVEY_OBJECTS + [g.NEW_OBJECT]),
                    g.participants(seed=1), description="synthetic, small", containers=list(g.SHELVES), seed=1)


def test_cf_beats_baseline_one_when_the_crowd_has_distinct_tastes(tmp_path):
    """The paper's main groceries claim: one rule per pair (Baseline-I) cannot serve several tastes."""
    clean = {"noise_sd": (0.02, 0.05), "random_share": (0.0, 0.0), "moves": 0.2}
    scenario = _small_groceries(answer=clean)
    result = EXPERIMENTS["groceries"](scenario, runs=1, probes=(12,), test_users=25, quiet=True)
    doc = _check_result(result, "groceries", 4, 3, tmp_path)
    f = doc["data"]["f_mean"]
    assert f["CF"][0] > f["Baseline-I"][0] + 0.1
    assert f["CF-rand"][0] > f["Baseline-II"][0] + 0.1
    errors = doc["data"]["error"]
    assert errors["CF"][0] < errors["Baseline-I"][0]
    detail = doc["data"]["detail"]["CF"]
    assert set(detail["classes"]) == {"no", "maybe", "yes", "mean"}
    assert sum(detail["errors"].values()) == pytest.approx(1.0)


def test_toys_reports_f_score_and_box_success_rate(tmp_path):
    from tidyplan.preferences import Ratings
    from tidyplan.scenarios import Scenario
    from tidyplan.scenarios import toys as t

    arrangements, tastes = t.participants(seed=0)
    ratings = Ratings.from_records(t.bootstrap_records(arrangements, seed=0, repeats=8))
    # Five of the participants are tested; all fifteen are in the bootstrapped matrix.
    scenario = Scenario("toys-small", ratings, sorted(t.TOYS), arrangements[:5], description="synthetic, small",
                        containers=list(t.BOXES), participant_tastes=tastes[:5])
    result = EXPERIMENTS["toys"](scenario, runs=1, probes=(60,), quiet=True)
    doc = _check_result(result, "toys", 2, 2, tmp_path)
    for m in ("CF", "CF-rand", "Baseline-I", "Baseline-II"):
        assert len(doc["data"]["success"][m]) == 1 and 0 <= doc["data"]["success"][m][0] <= 1
    # Pair means serve one taste for all; CF adapts to the participant's (the paper: 0.98 vs 0.89).
    assert doc["data"]["f_mean"]["CF-rand"][0] > doc["data"]["f_mean"]["Baseline-II"][0]


def test_shelving_reports_error_d_for_three_methods(tmp_path):
    from dataclasses import replace

    scenario = _small_groceries()
    scenario = replace(scenario, arrangements=scenario.arrangements[:6])
    result = EXPERIMENTS["shelving"](scenario, runs=2, removed=(1, 6), quiet=True, protocol="ours")
    doc = _check_result(result, "shelving", 1, 2, tmp_path)
    d = doc["data"]["d_mean"]
    assert set(d) == {"CF-rand'", "Baseline-II", "Baseline-III"}
    # Ours puts the removed objects among the standing shelves: never more moves than removed objects.
    assert all(0 <= v <= 1 for vs in d.values() for v in vs)
    # Learning the participant from the shelves beats throwing objects on random shelves.
    assert d["CF-rand'"][1] < d["Baseline-III"][1]
    assert "other participants" in doc["config"]["training"] and "place" in doc["config"]["arrangement"]


def test_paper_shelving_repartitions_all_objects_trained_on_r_prime(tmp_path):
    from dataclasses import replace

    scenario = _small_groceries()
    scenario = replace(scenario, arrangements=scenario.arrangements[:4])
    result = EXPERIMENTS["shelving"](scenario, runs=2, removed=(2, 8), quiet=True, protocol="paper")
    doc = _check_result(result, "shelving", 1, 2, tmp_path)
    config, data = doc["config"], doc["data"]
    assert config["protocol"] == "paper" and config["training"].startswith("R'")
    assert "spectral re-partition" in config["arrangement"]
    # A re-partition may move objects that stayed, so d is not bounded by 1; its share above 1 is reported.
    assert all(0 <= v <= 1 for vs in data["share_d_above_1"].values() for v in vs)
    # The participant's own probes beat the crowd's pair means, in pair ratings and in arrangements.
    d, f = data["d_mean"], data["f_mean"]
    assert all(a < b for a, b in zip(d["CF-rand'"], d["Baseline-II"]))
    assert all(a > b for a, b in zip(f["CF-rand'"], f["Baseline-II"]))


def test_protocols_choose_the_paper_run_counts_unless_told():
    from tidyplan.errors import InputError
    from tidyplan.experiments.protocol import run_count

    assert run_count(None, "paper", 100, 10) == 100 and run_count(None, "ours", 100, 10) == 10
    assert run_count(3, "paper", 100, 10) == 3
    with pytest.raises(InputError, match="protocol"):
        run_count(None, "theirs", 100, 10)


def test_scenario_files_round_trip_through_evaluate(tmp_path, capsys):
    """`tidyplan scenario` writes files that `evaluate --ratings --arrangements` reads back."""
    assert main(["scenario", "toys", "-o", str(tmp_path / "toys")]) == 0
    out = capsys.readouterr().out
    assert "SYNTHETIC" in out and "4 used 4, 7 used 5, 4 used 6" in out
    text = (tmp_path / "toys" / "arrangements" / "participant_01.yaml").read_text()
    assert text.startswith("# SYNTHETIC")
    from tidyplan.scenarios.files import scenario_from_files

    mine = scenario_from_files(tmp_path / "toys" / "survey.csv", tmp_path / "toys" / "arrangements")
    original = load_scenario("toys", seed=0)
    assert not mine.synthetic and mine.arrangements == original.arrangements
    assert len(mine.ratings) == len(original.ratings) and sorted(mine.ratings.users) == sorted(original.ratings.users)


def test_evaluate_runs_on_the_users_own_survey_and_arrangements(tmp_path, capsys):
    """Every experiment can be pointed at a CSV and a folder of YAMLs instead of a synthetic scenario."""
    from tidyplan.scenarios.files import write_scenario

    write_scenario(_small_groceries(n_users=200), tmp_path / "mine")
    code = main(["evaluate", "shelving", "--ratings", str(tmp_path / "mine" / "survey.csv"), "--arrangements",
                 str(tmp_path / "mine" / "arrangements"), "--runs", "1", "--out", str(tmp_path / "out"), "--quiet"])
    assert code == 0
    out = capsys.readouterr().out
    assert "not synthetic" in out and "SYNTHETIC" not in out
    doc = json.loads((tmp_path / "out" / "shelving-paper.json").read_text())
    assert doc["synthetic"] is False and doc["config"]["participants"] == 15
    (tmp_path / "bad.csv").write_text("user,object_a,object_b,rating\nu1,salt,pepper,often\n")
    assert main(["evaluate", "k-sweep", "--ratings", str(tmp_path / "bad.csv")]) == 3
    assert "bad.csv:2" in capsys.readouterr().err


def test_the_experiments_that_ignore_the_protocol_are_those_whose_paper_rows_are_run_here():
    import importlib
    import inspect

    from tidyplan.experiments import EXPERIMENTS, NO_PROTOCOL

    run_here = {name for name, run in EXPERIMENTS.items()
                if "paper_rows=PAPER_RUN_HERE" in inspect.getsource(importlib.import_module(run.module))}
    assert run_here == set(NO_PROTOCOL)
