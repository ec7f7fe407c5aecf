"""Faults: orphans after timed-out planners of every kind, temporary siblings and half files after signals.

  A. Planners that cannot finish in time on a hard problem (12 objects, 6 shelves): Fast Downward's
     driver, pyperplan, unified-planning engines, and `cmd:` scripts that start a child in a session of
     its own or double-fork a daemon. Time-outs run through `solve` in this process (unified-planning
     is imported once, as in an episode; in a fresh `tidyplan plan` its import alone takes seconds);
     then `tidyplan plan` processes get SIGTERM or SIGHUP while their planner runs. Afterwards every
     living process carrying the trial's environment tag is an orphan, and every `tidyplan-*` folder
     left in the trial's TMPDIR a leak.
  B. `tidyplan fit` (a fresh process) interrupted by SIGTERM, SIGHUP, SIGINT or SIGKILL, the moment its
     output's temporary sibling appears (mid-write) or at a random time; afterwards the output must be
     the old file or the complete new one, and no `.NAME.*.tmp` sibling may remain (except after SIGKILL).
`--baseline SRC` runs the same trials with another checkout beside ours (its planning/process.py for
the in-process time-outs, PYTHONPATH=SRC for the processes), e.g. the revision before issue 12b:
`mkdir /tmp/before && git archive 064dffc | tar -x -C /tmp/before`.

    .venv/bin/python bench/bench_faults.py --trials 50 --baseline /tmp/before --baseline-trials 10
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import random
import shlex
import signal
import subprocess
import sys
import tempfile
import time
import uuid
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

DAEMON = """\
import os, sys, time
child = os.fork()
if child == 0:
    os.setsid()
    if os.fork() == 0:
        os.setsid()  # a session of its own again, as the first child is gone
        open(os.path.join(os.environ["TMPDIR"], "daemon-started"), "w").close()
        time.sleep(600)
        os._exit(0)
    os._exit(0)
os.waitpid(child, 0)  # the classic daemon: its parent is reaped, nothing links it to the planner
time.sleep(600)
"""
OWN_SESSION = """\
import subprocess, time
subprocess.Popen(["sleep", "600"], start_new_session=True)
time.sleep(600)
"""

# (kind, planner, params, stop): each must run past the time limit on the hard problem below; stop is
# "timeout" (tidyplan's own time limit ends it) or a signal sent to `tidyplan plan` after the time limit.
KINDS = [
    ("cmd: double-forked daemon", "cmd-daemon", {}, "timeout"),
    ("cmd: child in its own session", "cmd-session", {}, "timeout"),
    ("fd (driver, blind A*)", "fd", {"search": "astar(blind())"}, "timeout"),
    ("pyperplan-lib (bfs)", "pyperplan-lib", {"search": "bfs"}, "timeout"),
    ("up: fast-downward-opt", "fast-downward-opt", {}, "timeout"),
    ("up: pyperplan (bfs)", "pyperplan", {"search": "bfs"}, "timeout"),
    ("SIGTERM to plan: double-forked daemon", "cmd-daemon", {}, signal.SIGTERM),
    ("SIGTERM to plan: fd", "fd", {"search": "astar(blind())"}, signal.SIGTERM),
    ("SIGHUP to plan: up fast-downward-opt", "fast-downward-opt", {}, signal.SIGHUP),
]


def load() -> str:
    return open("/proc/loadavg").read().split()[0]


def tagged_alive(tag: str) -> list[int]:
    """Living processes (zombies aside) whose environment carries `tag`."""
    out = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/stat", "rb") as fh:
                state = fh.read().rsplit(b")", 1)[1].split()[0]
            with open(f"/proc/{pid}/environ", "rb") as fh:
                env = fh.read()
        except OSError:
            continue
        if state not in (b"Z", b"X") and tag.encode() in env:
            out.append(int(pid))
    return out


def env_for(src: Path | None, tmpdir: Path, tag: str) -> dict[str, str]:
    env = {**os.environ, "TMPDIR": str(tmpdir), tag: "1"}
    if src is not None:
        env["PYTHONPATH"] = str(src)
    return env


def hard_problem(work: Path) -> tuple[str, str]:
    sys.path.insert(0, str(ROOT))
    from tidyplan.planning import build_problem
    from tidyplan.planning.synthetic import random_task

    scene, assignment = random_task(12, 6, seed=0)
    build_problem(scene, assignment).write(work / "p.pddl", domain_out=work / "d.pddl")
    return str(work / "d.pddl"), str(work / "p.pddl")


def planner_arg(name: str, work: Path) -> str:
    if not name.startswith("cmd-"):
        return name
    script = work / f"{name}.py"
    script.write_text(DAEMON if name == "cmd-daemon" else OWN_SESSION)
    return f"cmd:{shlex.quote(sys.executable)} {shlex.quote(str(script))} {{domain}} {{problem}} {{plan}}"


def process_module(src: Path | None):
    """`tidyplan.planning.process` of `src` (a baseline checkout), loaded under another name; None: ours."""
    if src is None:
        return None
    import importlib.util

    spec = importlib.util.spec_from_file_location("baseline_process", src / "tidyplan/planning/process.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["baseline_process"] = module
    spec.loader.exec_module(module)
    return module


def in_process_trial(planner: str, params: dict, timeout: float, baseline) -> int:
    """One `solve` under the time limit in this process (unified-planning imported once, as in a long-lived
    caller such as the episode); with `baseline`, its run_command/run_function are used. 15 on time-out."""
    import importlib

    solve_module = importlib.import_module("tidyplan.planning.solve")
    from tidyplan.planning.errors import PlanningError

    saved = solve_module.run_command, solve_module.run_function
    if baseline is not None:
        solve_module.run_command, solve_module.run_function = baseline.run_command, baseline.run_function
    try:
        solve_module.solve(hard_problem.cached, planner=planner, params=params, timeout=timeout)
        return 0
    except PlanningError as exc:
        return exc.exit_code
    finally:
        solve_module.run_command, solve_module.run_function = saved


def orphan_trials(src: Path | None, trials: int, signal_trials: int, timeout: float, work: Path) -> list[dict]:
    """Time-out kinds run in this process (`solve`), signal kinds as `tidyplan plan` processes."""
    d, p = hard_problem(work)
    from tidyplan.planning import build_problem
    from tidyplan.planning.synthetic import random_task

    hard_problem.cached = build_problem(*random_task(12, 6, seed=0))
    baseline = process_module(src)
    rows = []
    for kind, name, params, stop in KINDS:
        planner = planner_arg(name, work)
        orphans = leaks = ended = daemons = 0
        wall = []
        n = trials if stop == "timeout" else signal_trials
        for _ in range(n):
            tag = f"TIDYPLAN_BENCH_{uuid.uuid4().hex}"
            tmpdir = Path(tempfile.mkdtemp(dir=work, prefix="tmp-"))
            t0 = time.perf_counter()
            if stop == "timeout":
                os.environ[tag] = "1"
                os.environ["TMPDIR"] = tempfile.tempdir = str(tmpdir)
                try:
                    ended += in_process_trial(planner, params, timeout, baseline) == 15
                finally:
                    del os.environ[tag]
                    os.environ["TMPDIR"] = str(work)
                    tempfile.tempdir = None
            else:
                argv = [sys.executable, "-m", "tidyplan", "plan", d, p, "--planner", planner, "--timeout", "120"]
                for k, v in params.items():
                    argv += ["--param", f"{k}={v}"]
                proc = subprocess.Popen(argv, env=env_for(src, tmpdir, tag), stdout=subprocess.DEVNULL,
                                        stderr=subprocess.DEVNULL, cwd=work)  # not ours first on sys.path
                end = time.monotonic() + 300  # once the planner runs (its temp folder exists), plus 1 s
                while proc.poll() is None and time.monotonic() < end and not any(tmpdir.iterdir()):
                    time.sleep(0.01)
                time.sleep(timeout)
                proc.send_signal(stop)
                try:
                    proc.wait(timeout=120)
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait()
                ended += proc.returncode == 128 + stop
            wall.append(time.perf_counter() - t0)
            time.sleep(0.05)  # let SIGKILLs land before counting
            left = tagged_alive(tag)
            orphans += len(left)
            for pid in left:  # clean up after the baseline so that trials do not pile up
                try:
                    os.kill(pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
            leaks += sum(1 for q in tmpdir.iterdir() if q.name.startswith("tidyplan-"))
            daemons += (tmpdir / "daemon-started").exists()
        rows.append({"kind": kind, "trials": n, "ended_as_expected": ended,
                     "daemon_started": daemons if name == "cmd-daemon" else "", "orphans": orphans,
                     "temp_folders_left": leaks, "median_wall_s": round(sorted(wall)[len(wall) // 2], 2)})
        print(f"  {kind}: {orphans} orphans, {leaks} temp folders in {n} trials ({ended} ended as expected)",
              file=sys.stderr, flush=True)
    return rows


def survey(path: Path, seed: int = 0) -> None:
    """A synthetic survey big enough for a fit of about a second and a model file of a few MB."""
    rng = random.Random(seed)
    pairs = list(itertools.combinations(range(150), 2))
    with open(path, "w") as fh:
        fh.write("user,object_a,object_b,rating\n")
        for u in range(500):
            for i in rng.sample(range(len(pairs)), 150):
                a, b = pairs[i]
                fh.write(f"u{u},o{a},o{b},{rng.choice(('0', '0.5', '1'))}\n")


def fit_trials(src: Path | None, trials: int, work: Path, seed: int) -> list[dict]:
    data = work / "survey.csv"
    survey(data)
    rng = random.Random(seed)
    # a calibration run: how long a fit takes, and the new model's exact bytes
    model = work / "model.json"
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "tidyplan", "fit", str(data), "-o", str(model), "--max-iter", "60"],
                   env=env_for(src, work, "TIDYPLAN_BENCH"), check=True, capture_output=True, cwd=work)
    total = time.perf_counter() - t0
    new = model.read_bytes()
    rows = []
    for sig, when in itertools.product((signal.SIGTERM, signal.SIGHUP, signal.SIGINT, signal.SIGKILL),
                                       ("mid-write", "random")):
        siblings = bad = old_kept = new_written = 0
        codes: dict[int, int] = {}
        for _ in range(trials):
            folder = Path(tempfile.mkdtemp(dir=work, prefix="fit-"))
            out = folder / "model.json"
            out.write_bytes(b'{"old": true}\n')
            proc = subprocess.Popen([sys.executable, "-m", "tidyplan", "fit", str(data), "-o", str(out),
                                     "--max-iter", "60"], env=env_for(src, folder, "TIDYPLAN_BENCH"), cwd=work,
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            if when == "random":
                time.sleep(rng.uniform(0.0, total))
            else:  # as soon as the temporary sibling exists
                end = time.monotonic() + 120
                while time.monotonic() < end and proc.poll() is None:
                    if any(e.name.endswith(".tmp") for e in os.scandir(folder)):
                        break
            proc.send_signal(sig)
            proc.wait(timeout=120)
            codes[proc.returncode] = codes.get(proc.returncode, 0) + 1
            siblings += sum(1 for e in os.scandir(folder) if e.name.endswith(".tmp"))
            body = out.read_bytes()
            old_kept += body == b'{"old": true}\n'
            new_written += body == new
            bad += body not in (b'{"old": true}\n', new)
        rows.append({"signal": signal.Signals(sig).name, "when": when, "trials": trials, "temp_siblings": siblings,
                     "half_files": bad, "old_kept": old_kept, "new_complete": new_written,
                     "exit_codes": dict(sorted(codes.items()))})
        print(f"  {signal.Signals(sig).name} {when}: {siblings} siblings, {bad} half files, exit codes {codes}",
              file=sys.stderr, flush=True)
    return rows


def table(title: str, rows: list[dict]) -> str:
    keys = list(rows[0])
    lines = [title, "", "| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    lines += ["| " + " | ".join(str(r[k]) for k in keys) + " |" for r in rows]
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--trials", type=int, default=50,
                    help="timed-out planners per kind (default 50); a fifth as many signalled `plan` processes")
    ap.add_argument("--fit-trials", type=int, default=20, help="interrupted fits per signal and moment (default 20)")
    ap.add_argument("--timeout", type=float, default=3.0,
                    help="planner time limit in seconds, and the wait before a signal (default 3: a loaded "
                         "machine must have started the daemon by then)")
    ap.add_argument("--baseline", type=Path, help="another checkout's source tree to run beside ours")
    ap.add_argument("--baseline-trials", type=int, default=10, help="trials per kind for the baseline (default 10)")
    ap.add_argument("--seed", type=int, default=0, help="seed of the random signal times (default 0)")
    ap.add_argument("--out", type=Path, help="also write bench_faults.md and .json into this folder")
    ap.add_argument("--only", choices=("orphans", "signals"), help="run one part")
    ap.add_argument("--kinds", default="", help="only the planner kinds whose name holds this text")
    ap.add_argument("--baseline-only", action="store_true", help="run the baseline alone (ours in another run)")
    args = ap.parse_args()
    if args.trials < 1 or args.fit_trials < 1 or args.baseline_trials < 1 or not 0 < args.timeout < 60:
        ap.error("trial counts must be >= 1 and the timeout in (0, 60) s")
    runs = [("ours", None, args.trials, args.fit_trials)]
    if args.baseline:
        runs.append((f"baseline {args.baseline}", args.baseline.resolve(), args.baseline_trials,
                     max(1, args.fit_trials // 2)))
    if args.kinds:
        KINDS[:] = [k for k in KINDS if args.kinds in k[0]]
    if args.baseline_only:
        if not args.baseline:
            ap.error("--baseline-only needs --baseline SRC")
        runs = runs[1:]
    report = {"load_before": load(), "command": " ".join(shlex.quote(a) for a in sys.argv), "runs": {}}
    text = [f"bench_faults: load average {report['load_before']} before; planner time limit {args.timeout:g} s"]
    with tempfile.TemporaryDirectory(prefix="bench-faults-") as tmp:
        for label, src, trials, n_fit in runs:
            work = Path(tmp) / label.split()[0]
            work.mkdir()
            print(f"{label}:", file=sys.stderr, flush=True)
            run = {}
            if args.only in (None, "orphans"):
                run["orphans"] = orphan_trials(src, trials, max(1, trials // 5), args.timeout, work)
                text.append(table(f"\nA. timed-out planners ({label}): orphans = processes of the trial still alive",
                                  run["orphans"]))
            if args.only in (None, "signals"):
                run["signals"] = fit_trials(src, n_fit, work, args.seed)
                text.append(table(f"\nB. `tidyplan fit` interrupted ({label}): temporary siblings and half files left",
                                  run["signals"]))
            report["runs"][label] = run
    report["load_after"] = load()
    text.append(f"\nload average after: {report['load_after']}")
    print("\n".join(text))
    if args.out:
        sys.path.insert(0, str(ROOT))
        from tidyplan.atomic import atomic_write_text

        atomic_write_text(args.out / "bench_faults.md", "\n".join(text) + "\n")
        atomic_write_text(args.out / "bench_faults.json", json.dumps(report, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
