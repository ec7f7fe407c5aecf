"""Planners and experts plugged in from outside: --plugin modules, entry points, cmd: templates in the
caller's folder; and the planning API on unified-planning's own Problem and Plan objects."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tidyplan.cli import main
from tidyplan.planning.planners import PLANNERS

ROOT = Path(__file__).resolve().parents[1]
PROBLEM = str(ROOT / "problems" / "robot_run.pddl")
DOMAIN = str(ROOT / "domains" / "tidy.pddl")
PLANNER_MODULE = '''
"""pyperplan's greedy best-first search on hFF, in the planner function contract."""
from tidyplan.planning import Task


def gbf(task: Task) -> int:
    """pyperplan gbf + hFF, in process (a plugin)."""
    from pyperplan import planner as pp
    search_task = pp._ground(pp._parse(str(task.domain), str(task.problem)))
    solution = pp.SEARCHES["gbf"](search_task, pp.HEURISTICS["hff"](search_task))
    if solution is None:
        return 14
    task.plan.write_text("".join(op.name + "\\n" for op in solution))
    return 0


COMMAND = "python -m tidyplan.planning.pyperplan_run {domain} {problem} {plan}"  # a cmd template
'''
EXPERT_MODULE = '''
from tidyplan.preferences.experts import Expert
from tidyplan.preferences.experts.yaml_tree import load_yaml_hierarchy
from pathlib import Path


def shop():
    return Expert("shop", load_yaml_hierarchy(Path(__file__).with_name("shop.yaml")))
'''


@pytest.fixture
def restore_planners():
    before = dict(PLANNERS)
    yield
    PLANNERS.clear()
    PLANNERS.update(before)


def test_a_plugin_module_is_listed_and_used_by_plan(tmp_path, monkeypatch, capsys, restore_planners):
    (tmp_path / "team_planners.py").write_text(PLANNER_MODULE + '\nfrom tidyplan.planning import register_planner\n'
                                               'register_planner("team-gbf", function=gbf, description=gbf.__doc__)\n')
    monkeypatch.chdir(tmp_path)
    monkeypatch.syspath_prepend(str(tmp_path))
    assert main(["--plugin", "team_planners", "planners"]) == 0
    assert "team-gbf: installed" in capsys.readouterr().out
    assert main(["plan", DOMAIN, PROBLEM, "--plugin", "team_planners", "--planner", "team-gbf"]) == 0
    out = capsys.readouterr()
    assert "(place " in out.out and "planner team-gbf" in out.err and "validated" in out.err


def test_a_plugin_that_cannot_be_imported_is_a_clear_error(capsys):
    assert main(["--plugin", "no_such_module_here", "planners"]) == 3
    assert "--plugin no_such_module_here: cannot import it" in capsys.readouterr().err


@pytest.fixture
def plugin_site(tmp_path):
    """A real installed distribution on sys.path (dist-info with entry points), as pip leaves one."""
    site = tmp_path / "site"
    dist = site / "tidyplan_team_plugins-0.1.dist-info"
    dist.mkdir(parents=True)
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: tidyplan-team-plugins\nVersion: 0.1\n")
    (dist / "entry_points.txt").write_text(
        "[tidyplan.planners]\nteam-gbf = team_planners:gbf\n"
        "team-cmd = team_planners:COMMAND\n"
        "[tidyplan.experts]\nshop = team_experts:shop\n")
    (site / "team_planners.py").write_text(PLANNER_MODULE)
    (site / "team_experts.py").write_text(EXPERT_MODULE)
    (site / "shop.yaml").write_text("name: shop\ntree:\n  food:\n    pantry: [rice, pasta]\n    drinks: [tea, coffee]\n")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(site), os.environ.get("PYTHONPATH", "")])}
    return site, env


def _tidyplan(args, env, cwd=None):
    return subprocess.run([sys.executable, "-m", "tidyplan", *args], env=env, cwd=cwd, capture_output=True,
                          text=True, timeout=300)


def test_entry_point_planners_are_listed_and_used_by_plan_and_episode(plugin_site, tmp_path):
    _, env = plugin_site
    listed = _tidyplan(["planners"], env)
    assert listed.returncode == 0 and "team-gbf: installed" in listed.stdout
    assert "pyperplan gbf + hFF, in process (a plugin)." in listed.stdout
    assert "team-cmd: installed" in listed.stdout and not listed.stderr
    planned = _tidyplan(["plan", DOMAIN, PROBLEM, "--planner", "team-gbf"], env)
    assert planned.returncode == 0, planned.stderr
    assert "planner team-gbf" in planned.stderr
    episode = _tidyplan(["episode", "--objects", "1", "--planner", "team-gbf", "--no-images",
                         "--cache", str(tmp_path / "cache")], env)
    assert episode.returncode == 0, episode.stderr
    assert "with team-gbf" in episode.stderr and episode.stdout.startswith("episode OK")


def test_entry_point_experts_are_made_by_name(plugin_site):
    _, env = plugin_site
    probe = subprocess.run([sys.executable, "-c", (
        "from tidyplan.plugins import load_entry_points; print(load_entry_points());"
        "from tidyplan.preferences.experts import make_expert; e = make_expert('shop'); print(e.name)")],
        env=env, capture_output=True, text=True, timeout=120)
    assert probe.returncode == 0, probe.stderr
    assert "tidyplan.experts:shop" in probe.stdout and probe.stdout.strip().endswith("shop")
    assert not probe.stderr


def test_a_cmd_template_runs_in_the_callers_folder(tmp_path, monkeypatch, capsys):
    script = tmp_path / "my_planner.sh"
    script.write_text(f'#!/bin/sh\nexec "{sys.executable}" -m tidyplan.planning.pyperplan_run "$1" "$2" "$3"\n')
    script.chmod(0o755)
    monkeypatch.chdir(tmp_path)
    assert main(["plan", DOMAIN, PROBLEM, "--planner", "cmd:./my_planner.sh {domain} {problem} {plan}"]) == 0
    assert "validated" in capsys.readouterr().err
    # the caller's folder holds nothing the planner call left behind
    assert sorted(p.name for p in tmp_path.iterdir()) == ["my_planner.sh"]


def test_solve_takes_a_unified_planning_problem_and_gives_its_plan():
    from unified_planning.engines import ValidationResultStatus
    from unified_planning.engines.plan_validator import SequentialPlanValidator
    from unified_planning.io import PDDLReader
    from unified_planning.plans import SequentialPlan

    from tidyplan.planning import solve

    problem = PDDLReader().parse_problem(DOMAIN, PROBLEM)
    plan = solve(problem, planner="fd", timeout=60)
    up_plan = plan.to_up()
    assert isinstance(up_plan, SequentialPlan) and len(up_plan.actions) == len(plan)
    assert all(problem.has_action(a.action.name) and a.action is problem.action(a.action.name)
               for a in up_plan.actions)
    assert SequentialPlanValidator().validate(problem, up_plan).status == ValidationResultStatus.VALID
