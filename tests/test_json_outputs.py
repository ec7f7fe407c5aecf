"""Outputs other tools read: --json of plan, planners and predict, and --version."""

import json
from pathlib import Path

import pytest

import tidyplan
from tidyplan.cli import main



ROOT = Path(__file__).resolve().parents[1]


def test_version(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["--version"])
    assert stop.value.code == 0 and capsys.readouterr().out.strip() == f"tidyplan {tidyplan.__version__}"


def test_planners_json_lists_each_planner_and_whether_it_runs_here(capsys):
    assert main(["planners", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    by_name = {r["name"]: r for r in rows}
    assert by_name["fd"]["default"] and by_name["fd"]["installed"] and by_name["fd"]["missing"] is None
    assert "search" in by_name["fd"]["params"]
    assert all(set(r) == {"name", "installed", "missing", "default", "optimal", "description", "params"} for r in rows)


def test_plan_json_gives_the_validated_actions_in_both_names(capsys, tmp_path):
    from test_planning_cli import _inputs

    scene, assignment = _inputs(tmp_path)  # olive oil moves to shelf_3
    assert main(["problem", "--scene", str(scene), "--assignment", str(assignment), "-o", str(tmp_path / "p.pddl")]) == 0
    capsys.readouterr()
    assert main(["plan", "tidy", str(tmp_path / "p.pddl"), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["planner"] == "fd" and doc["validated"] and doc["length"] == len(doc["actions"]) > 0
    assert {a["action"] for a in doc["actions"]} == {"navigate", "pick", "place"}
    # PDDL names beside the names people use ("olive_oil" / "olive oil")
    assert any("olive_oil" in a["args"] and "olive oil" in a["names"] for a in doc["actions"])


def test_predict_json_gives_ratings(fitted_files, capsys):
    root, _, model, _ = fitted_files
    probes = root / "probes_json.csv"
    probes.write_text("salt,pepper,yes\nsalt,sugar,no\ntea,coffee,1\n")
    pairs = root / "pairs_json.csv"
    pairs.write_text("spices,salt\nsugar,flour\n")
    assert main(["predict", str(model), "--probes", str(probes), "--pairs", str(pairs), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["probes_used"] == 3 and doc["probes_unknown"] == 0
    assert [(r["object_a"], r["object_b"]) for r in doc["ratings"]] == [("salt", "spices"), ("flour", "sugar")]
    assert all(0.0 <= r["rating"] <= 1.0 for r in doc["ratings"])
