"""The planning verbs: `tidyplan problem` writes PDDL, `tidyplan plan` prints a validated plan, `planners` lists."""

from tidyplan.cli import main
from planning_replay import reaches_goal
from tidyplan.planning import Scene, load_assignment


def _inputs(tmp_path):
    (tmp_path / "scene.yaml").write_text(
        "robot: table\nlocations: [table, shelf_1, shelf_2, shelf_3]\n"
        "objects:\n  coffee: table\n  rice: table\n  tea: shelf_2\n  pasta: shelf_3\n  olive oil: shelf_1\n")
    # what `tidyplan arrange` writes: {object: container}
    (tmp_path / "assign.yaml").write_text("coffee: shelf_2\nrice: shelf_3\nolive oil: shelf_3\n")
    return tmp_path / "scene.yaml", tmp_path / "assign.yaml"


def test_problem_then_plan_from_the_command_line(tmp_path, capsys):
    scene_file, assign_file = _inputs(tmp_path)
    out = tmp_path / "problems" / "robot.pddl"
    assert main(["problem", "--scene", str(scene_file), "--assignment", str(assign_file), "-o", str(out),
                 "--domain-out", str(tmp_path / "domain.pddl")]) == 0
    assert "at least 11 actions" in capsys.readouterr().err
    assert "; tidyplan name olive_oil = \"olive oil\"" in out.read_text()
    assert main(["plan", str(tmp_path / "domain.pddl"), str(out), "-o", str(tmp_path / "plan.txt"),
                 "--object-names"]) == 0
    printed = capsys.readouterr()
    assert "'olive oil'" in printed.out and "validated" in printed.err
    assert main(["plan", "tidy", str(out), "--planner", "pyperplan-lib", "--param", "search=astar",
                 "--param", "heuristic=lmcut"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert all(l.startswith("(") and l.endswith(")") for l in lines)
    # replay with object names: the PDDL names map back through the file's own header
    from tidyplan.planning import read_problem
    names = read_problem("tidy", out).names
    steps = [(l[1:-1].split()[0], tuple(names.original(a) for a in l[1:-1].split()[1:])) for l in lines]
    assert reaches_goal(Scene.load(scene_file), load_assignment(assign_file), steps)
    assert len(lines) == 11  # A* with LM-cut is optimal, and the bound is tight here


def test_problem_to_stdout_and_bad_planner_parameter(tmp_path, capsys):
    scene_file, assign_file = _inputs(tmp_path)
    assert main(["problem", "--scene", str(scene_file), "--assignment", str(assign_file)]) == 0
    text = capsys.readouterr().out
    assert "(define (problem tidy)" in text and "(:domain tidy)" in text
    (tmp_path / "p.pddl").write_text(text)
    assert main(["plan", "tidy", str(tmp_path / "p.pddl"), "--planner", "pyperplan-lib", "--param", "search=dfs"]) == 3
    assert "unknown pyperplan search 'dfs'" in capsys.readouterr().err


def test_unknown_object_in_assignment_exits_4(tmp_path, capsys):
    scene_file, _ = _inputs(tmp_path)
    (tmp_path / "a.yaml").write_text("cocoa: shelf_1\n")
    assert main(["problem", "--scene", str(scene_file), "--assignment", str(tmp_path / "a.yaml")]) == 4
    assert "cocoa" in capsys.readouterr().err


def test_planners_lists_what_is_installed(capsys):
    assert main(["planners"]) == 0
    out = capsys.readouterr().out
    assert "fd (default): installed" in out and "pyperplan-lib: installed" in out
    assert "symk: not installed" in out and "cmd:PROGRAM" in out
