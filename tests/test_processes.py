"""Planner processes never outlive their call: time-outs, SIGTERM/SIGHUP/SIGKILL to tidyplan, daemons
that double-fork into sessions of their own; the temporary folder goes with them."""

import os
import shlex
import signal
import subprocess
import sys
import time
import uuid

import pytest
from children import sigint_as_in_a_terminal

from tidyplan.planning import PlannerTimeoutError, Scene, build_problem, solve

PY = shlex.quote(sys.executable)

# A planner that double-forks a daemon (new session, parent gone: re-parented away from the planner),
# writes the daemon's pid where the test can see it, then hangs (or, with `exit`, writes a plan and exits).
DAEMON = """\
import os, sys, time
domain, problem, plan = sys.argv[1:4]
child = os.fork()
if child == 0:
    os.setsid()
    if os.fork() == 0:
        os.setsid()  # a session of its own again, as the first child is gone
        with open(os.environ["PIDS"], "a") as fh:
            fh.write(f"{os.getpid()}\\n")
        time.sleep(300)
        os._exit(0)
    os._exit(0)
os.waitpid(child, 0)  # the classic daemon: its parent is reaped, nothing links it to the planner
time.sleep(0.3)
with open(os.environ["PIDS"], "a") as fh:
    fh.write(f"{os.getpid()}\\n")
if sys.argv[4] == "exit":
    open(plan, "w").write("(move robot table shelf_1)\\n")
    sys.exit(0)
time.sleep(300)
"""


@pytest.fixture
def daemon(tmp_path, monkeypatch):
    """(planner name for `how`, file of pids the planner tree writes, tag in every descendant's env)."""
    script = tmp_path / "daemon_planner.py"
    script.write_text(DAEMON)
    pids = tmp_path / "pids"
    monkeypatch.setenv("PIDS", str(pids))
    tag = f"TIDYPLAN_TEST_{uuid.uuid4().hex}"
    monkeypatch.setenv(tag, "1")

    def planner(how="hang"):
        return f"cmd:{PY} {shlex.quote(str(script))} {{domain}} {{problem}} {{plan}} {how}"

    return planner, pids, tag


def _alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().rsplit(")", 1)[1].split()[0] not in ("Z", "X")
    except OSError:
        return False


def _tagged(tag):
    """Living processes (not this one) whose environment carries `tag`."""
    out = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            if int(pid) != os.getpid() and tag.encode() in open(f"/proc/{pid}/environ", "rb").read() \
                    and _alive(pid):
                out.append(int(pid))
        except OSError:
            pass
    return out


def _wait_for_pids(pids, n, timeout=30.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if pids.exists() and len(pids.read_text().split()) >= n:
            return [int(p) for p in pids.read_text().split()]
        time.sleep(0.05)
    raise AssertionError(f"the planner did not start its {n} processes within {timeout} s")


def _problem():
    scene = Scene("table", ["table", "shelf_1", "shelf_2"], {"coffee": "table", "tea": "shelf_1"})
    return build_problem(scene, {"coffee": "shelf_2", "tea": "shelf_2"})


def test_a_double_forked_daemon_dies_with_the_timed_out_planner(daemon):
    planner, pids, tag = daemon
    with pytest.raises(PlannerTimeoutError):
        solve(_problem(), planner=planner(), timeout=2)
    assert len(pids.read_text().split()) == 2  # planner and daemon had both started
    assert _tagged(tag) == []


def test_a_daemon_left_behind_by_a_planner_that_succeeded_is_killed(daemon, tmp_path):
    planner, pids, tag = daemon
    scene = Scene("table", ["table", "shelf_1"], {"coffee": "table"})
    problem = build_problem(scene, {"coffee": "table"})  # already tidy: the empty plan would do,
    with pytest.raises(Exception):  # but this planner's made-up plan is checked and refused
        solve(problem, planner=planner("exit"), timeout=30)
    assert len(pids.read_text().split()) == 2
    assert _tagged(tag) == []


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL,
                                 pytest.param(signal.SIGHUP, marks=pytest.mark.slow),
                                 pytest.param(signal.SIGINT, marks=pytest.mark.slow)])
def test_a_signal_to_tidyplan_plan_ends_the_planner_tree_and_its_temp_folder(daemon, tmp_path, sig):
    planner, pids, tag = daemon
    problem = _problem()
    problem.write(tmp_path / "p.pddl", domain_out=tmp_path / "d.pddl")
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    proc = subprocess.Popen([sys.executable, "-m", "tidyplan", "plan", str(tmp_path / "d.pddl"),
                             str(tmp_path / "p.pddl"), "--planner", planner(), "--timeout", "120"],
                            env={**os.environ, "TMPDIR": str(tmp)}, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, preexec_fn=sigint_as_in_a_terminal)
    started = _wait_for_pids(pids, 2)
    assert any(p.name.startswith("tidyplan-") for p in tmp.iterdir())  # the planner's working folder
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=30)
    if sig == signal.SIGKILL:  # no cleanup can run in tidyplan; its shepherd still ends the tree
        assert proc.returncode == -signal.SIGKILL
        end = time.monotonic() + 5
        while _tagged(tag) and time.monotonic() < end:
            time.sleep(0.05)
    else:
        assert proc.returncode == 128 + sig, err
        assert err.strip().splitlines()[-1].startswith("tidyplan plan: ")
        assert "Traceback" not in err
        assert list(tmp.iterdir()) == []
    assert _tagged(tag) == [] and not any(_alive(p) for p in started)
