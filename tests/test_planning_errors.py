"""Every way planning fails has its own clear error and exit code, from Python and from the CLI."""

import os
import shlex
import sys
import uuid

import pytest

from tidyplan.cli import main
from tidyplan.planning import (PLANNERS, InvalidPlanError, MalformedPDDLError, PlannerCrashError,
                               PlannerNotInstalledError, PlannerTimeoutError, Scene, UnknownPlannerError,
                               UnsolvableError, build_problem, installed_planners, solve)
from tidyplan.planning.synthetic import random_task

PY = shlex.quote(sys.executable)


@pytest.fixture
def files(tmp_path):
    scene = Scene("table", ["table", "shelf_1", "shelf_2"], {"coffee": "table", "tea": "shelf_1"})
    problem = build_problem(scene, {"coffee": "shelf_2", "tea": "shelf_2"})
    problem.write(tmp_path / "p.pddl", domain_out=tmp_path / "d.pddl")
    return tmp_path, str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl")


def fake_planner(tmp_path, body):
    """A tiny external planner (a Python script) called as `script DOMAIN PROBLEM PLAN`."""
    script = tmp_path / f"planner_{uuid.uuid4().hex[:6]}.py"
    script.write_text("import sys, os, signal, time\ndomain, problem, plan = sys.argv[1:4]\n" + body)
    return f"cmd:{PY} {shlex.quote(str(script))} {{domain}} {{problem}} {{plan}}"


def test_exit_codes_are_distinct_and_in_the_planning_range():
    from tidyplan.planning.errors import EXIT_CODES

    assert len(set(EXIT_CODES.values())) == len(EXIT_CODES)
    assert all(10 <= c <= 19 for c in EXIT_CODES.values())


def test_unknown_planner(files, capsys):
    _, d, p = files
    with pytest.raises(UnknownPlannerError, match="registered: fd"):
        solve(d, p, planner="no-such-planner")
    assert main(["plan", d, p, "--planner", "no-such-planner"]) == 11
    assert "unknown planner 'no-such-planner'" in capsys.readouterr().err


def test_planner_not_installed(files, capsys):
    _, d, p = files
    missing = [n for n in PLANNERS if n not in installed_planners()]
    assert missing, "expected some unified-planning engines not to be installed here"
    with pytest.raises(PlannerNotInstalledError, match=missing[0]):
        solve(d, p, planner=missing[0])
    assert main(["plan", d, p, "--planner", "cmd:/no/such/planner {domain} {problem} {plan}"]) == 12
    assert "/no/such/planner" in capsys.readouterr().err


def test_malformed_pddl_names_file_and_line(files, capsys):
    tmp, d, p = files
    lines = open(p).read().splitlines()
    i = next(k for k, l in enumerate(lines) if "(on coffee table)" in l)
    lines[i] = lines[i].replace("(on coffee table)", "(on coffee table")
    bad = tmp / "bad.pddl"
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(MalformedPDDLError) as exc:
        solve(d, str(bad))
    assert exc.value.path == str(bad) and exc.value.line is not None
    typo = tmp / "typo.pddl"
    typo.write_text(open(p).read().replace("(on coffee table)", "(onn coffee table)"))
    assert main(["plan", d, str(typo)]) == 13
    err = capsys.readouterr().err
    assert f"{typo}:{i + 1}:" in err and "onn" in err
    bad_domain = tmp / "bad_domain.pddl"
    bad_domain.write_text(open(d).read().replace("(:types item location)", "(:types item location"))
    with pytest.raises(MalformedPDDLError, match="bad_domain.pddl"):
        solve(str(bad_domain), p)


@pytest.mark.parametrize("planner", installed_planners())
def test_unsolvable_problem(planner):
    # shelf_1 has room for one object, which stays there; a second is assigned to it too.
    scene = Scene("table", ["table", "shelf_1"], {"jam": "shelf_1", "tea": "table"}, capacity={"shelf_1": 1})
    problem = build_problem(scene, {"jam": "shelf_1", "tea": "shelf_1"}, domain="tidy-capacity")
    with pytest.raises(UnsolvableError):
        solve(problem, planner=planner, timeout=60)


def test_unsolvable_exit_code(tmp_path):
    scene = Scene("table", ["table", "shelf_1"], {"jam": "shelf_1", "tea": "table"}, capacity={"shelf_1": 1})
    build_problem(scene, {"jam": "shelf_1", "tea": "shelf_1"}, domain="tidy-capacity").write(tmp_path / "u.pddl")
    assert main(["plan", "tidy-capacity", str(tmp_path / "u.pddl")]) == 14


def _living():
    """pid -> (pgid, environment) of every process that is not a zombie."""
    out = {}
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            stat = open(f"/proc/{pid}/stat").read()
            state, _, pgid = stat[stat.rfind(")") + 2:].split()[:3]
            if state not in "ZX":
                out[int(pid)] = (int(pgid), open(f"/proc/{pid}/environ", "rb").read())
        except OSError:
            pass
    return out


def _survivors(tag, pgid=None):
    """Living processes whose environment carries `tag` (every descendant of this test inherits it) or
    that are in process group `pgid`."""
    return [p for p, (g, env) in _living().items()
            if p != os.getpid() and (tag.encode() in env or g == pgid)]


@pytest.mark.parametrize("planner, params", [
    ("pyperplan-lib", {"search": "bfs"}),           # pyperplan's default search, hopeless at 10 objects
    ("fd", {"search": "astar(blind())"}),            # driver -> translator/search children
    ("fast-downward-opt", {}),                       # unified-planning starts Fast Downward in a new session
    ("pyperplan", {"search": "bfs"}),                # up-pyperplan ignores time limits of its own
])
def test_timeout_kills_the_whole_process_tree(planner, params, monkeypatch):
    tag = f"TIDYPLAN_TEST_{uuid.uuid4().hex}"
    monkeypatch.setenv(tag, "1")
    scene, assignment = random_task(12, 6, seed=0)
    with pytest.raises(PlannerTimeoutError) as exc:
        solve(build_problem(scene, assignment), planner=planner, params=params, timeout=1.5)
    assert exc.value.pgid and _survivors(tag, exc.value.pgid) == []


def test_timeout_exit_code_and_grandchildren_in_their_own_session(files, monkeypatch):
    tag = f"TIDYPLAN_TEST_{uuid.uuid4().hex}"
    monkeypatch.setenv(tag, "1")
    tmp, d, p = files
    # The planner starts a child in a session of its own (as unified-planning does) and hangs.
    planner = fake_planner(tmp, "import subprocess\nsubprocess.Popen(['sleep', '60'], start_new_session=True)\n"
                                "time.sleep(60)\n")
    assert main(["plan", d, p, "--planner", planner, "--timeout", "1"]) == 15
    assert _survivors(tag) == []


def test_planner_crash(files):
    tmp, d, p = files
    with pytest.raises(PlannerCrashError, match="exited with code 3") as exc:
        solve(d, p, planner=fake_planner(tmp, "print('out of cheese', file=sys.stderr); sys.exit(3)\n"))
    assert "out of cheese" in str(exc.value)  # the planner's own last words are passed on
    with pytest.raises(PlannerCrashError, match="signal"):
        solve(d, p, planner=fake_planner(tmp, "os.kill(os.getpid(), signal.SIGSEGV)\n"))
    assert main(["plan", d, p, "--planner", fake_planner(tmp, "sys.exit(2)\n")]) == 16


def test_a_crashing_planner_function_reports_its_exception(files):
    from tidyplan.planning import register_planner

    def broken(task):
        raise RuntimeError("segfault in disguise")

    register_planner("broken", function=broken)
    try:
        with pytest.raises(PlannerCrashError, match="segfault in disguise"):
            solve(files[1], files[2], planner="broken")
    finally:
        PLANNERS.pop("broken")


@pytest.mark.parametrize("plan, match", [
    ("(place coffee shelf_2)\n", "not satisfied"),                        # never picked up
    ("(pick coffee table)\n(navigate table shelf_2)\n(place coffee shelf_2)\n", "Goals"),  # tea left
    ("(pick cocoa table)\n", "no object 'cocoa'"),
    ("(fly table shelf_2)\n", "no action 'fly'"),
    ("(pick table coffee)\n", "'table' is of type location"),
    ("pick coffee table\n", "cannot read plan step"),
])
def test_invalid_plan(files, plan, match):
    tmp, d, p = files
    planner = fake_planner(tmp, f"open(plan, 'w').write({plan!r})\n")
    with pytest.raises(InvalidPlanError, match=match):
        solve(d, p, planner=planner)


def test_invalid_plan_exit_code(files):
    tmp, d, p = files
    assert main(["plan", d, p, "--planner", fake_planner(tmp, "open(plan, 'w').write('(place tea table)')\n")]) == 17


def test_external_commands_run_without_a_shell(files):
    tmp, d, p = files
    seen = tmp / "argv.txt"
    body = (f"open({str(seen)!r}, 'w').write(repr(sys.argv[4:]))\n"
            "open(plan, 'w').write('(pick coffee table)\\n(navigate table shelf_2)\\n(place coffee shelf_2)\\n"
            "(navigate shelf_2 shelf_1)\\n(pick tea shelf_1)\\n(navigate shelf_1 shelf_2)\\n(place tea shelf_2)\\n')\n")
    planner = fake_planner(tmp, body)[:-len(" {domain} {problem} {plan}")] + " {domain} {problem} {plan} '$HOME; rm -rf x' `id`"
    plan = solve(d, p, planner=planner)
    assert len(plan) == 7
    assert eval(seen.read_text()) == ["$HOME; rm -rf x", "`id`"]
