"""Plan time and length per planner for 5-80 objects on 3-12 shelves, beside the lower bound and the anchors."""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tidyplan.planning import (PlannerTimeoutError, PlanningError, build_problem, lower_bound,  # noqa: E402
                               solve)
from tidyplan.planning.synthetic import random_task  # noqa: E402

# (label, planner, params, repeats); the default first.
CONFIGS = [
    ("fd (default)", "fd", {}, 3),
    ("fd lama-first", "fd", {"alias": "lama-first"}, 1),
    ("UP fast-downward", "fast-downward", {}, 1),
    ("pyperplan-lib gbf hff", "pyperplan-lib", {}, 1),
    ("pyperplan-lib bfs", "pyperplan-lib", {"search": "bfs"}, 1),
]
OBJECTS = [5, 10, 20, 40, 80]
SHELVES = [3, 6, 12]

# Anchors from the issue, measured on this machine as a whole process (about 1 s of it importing
# unified-planning), 40 objects / 6 shelves.
ANCHORS = {"fast-downward lama-first": 1.4, "pyperplan gbf hff": 4.6}
GOALS = "40 objects < 1 s in process, 80 objects < 5 s, plans within 10% of the lower bound"


def load() -> str:
    return open("/proc/loadavg").read().split()[0] if os.path.exists("/proc/loadavg") else "?"


def cpu_seconds() -> float:
    """CPU time of this process and its reaped children (planners): a measure the shared machine's load
    inflates far less than wall time."""
    me, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime


def timed_solve(problem, planner, params, timeout):
    c0, t0 = cpu_seconds(), time.perf_counter()
    plan = solve(problem, planner=planner, params=params, timeout=timeout)
    return time.perf_counter() - t0, cpu_seconds() - c0, plan


def scaling(timeout: float, objects, shelves, configs) -> list[dict]:
    rows = []
    given_up: set[tuple[str, int]] = set()
    for k in shelves:
        for n in objects:
            scene, assignment = random_task(n, k, seed=0)
            problem = build_problem(scene, assignment)
            lb = lower_bound(scene, assignment)
            for label, planner, params, repeats in configs:
                row = {"objects": n, "shelves": k, "bound": lb, "planner": label, "load": load()}
                if (label, k) in given_up:
                    row.update(status="skipped", note="timed out on fewer objects")
                    rows.append(row)
                    continue
                times, cpus = [], []
                try:
                    for _ in range(repeats):
                        seconds, cpu, plan = timed_solve(problem, planner, params, timeout)
                        times.append(seconds)
                        cpus.append(cpu)
                    row.update(status="ok", seconds=statistics.median(times), cpu=statistics.median(cpus),
                               length=len(plan), ratio=len(plan) / lb if lb else 1.0)
                except PlannerTimeoutError:
                    row.update(status=f"timeout {timeout:g} s")
                    given_up.add((label, k))
                except PlanningError as exc:
                    row.update(status=type(exc).__name__)
                rows.append(row)
                print(f"  {n:3d} objects {k:2d} shelves  {label:22s} {row.get('seconds', float('nan')):7.2f} s  "
                      f"len {row.get('length', '-')} / bound {lb}  ({row['status']}, load {row['load']})",
                      file=sys.stderr)
    return rows


CAPACITY_CASES = [(20, 6, 5), (40, 6, 8), (80, 6, 16), (80, 12, 8)]  # objects, shelves, slots per shelf


def capacity(timeout: float) -> list[dict]:
    """The default planner on the same tasks in the plain and the capacity domain (shelves nearly full)."""
    rows = []
    for n, k, cap in CAPACITY_CASES:
        scene, assignment = random_task(n, k, seed=0, capacity=cap)
        for domain in ("tidy", "tidy-capacity"):
            row = {"objects": n, "shelves": k, "slots": cap, "domain": domain, "bound": lower_bound(scene, assignment)}
            try:
                seconds, cpu, plan = timed_solve(build_problem(scene, assignment, domain=domain), "fd", {}, timeout)
                row.update(seconds=seconds, cpu=cpu, length=len(plan))
            except PlannerTimeoutError:
                row.update(status=f"timeout {timeout:g} s")
            rows.append(row)
            print(f"  capacity {n}x{k} slots {cap} {domain}: {row.get('seconds', 'timeout')} (load {load()})",
                  file=sys.stderr)
    return rows


def whole_process(timeout: float) -> list[tuple[str, float | None, float | None]]:
    """The anchors' settings and ours, each as a fresh process at 40 objects / 6 shelves, in this run."""
    scene, assignment = random_task(40, 6, seed=0)
    problem = build_problem(scene, assignment)
    tmp = Path(tempfile.mkdtemp(prefix="bench-planning-"))
    ppath = problem.write(tmp / "p40x6.pddl")
    dpath = problem.domain_path
    small = build_problem(*random_task(10, 6, seed=0)).write(tmp / "p10x6.pddl")
    py = sys.executable
    up_script = ("import sys; from unified_planning.io import PDDLReader; from unified_planning.shortcuts import "
                 "OneshotPlanner, get_environment; get_environment().credits_stream=None; "
                 "p=PDDLReader().parse_problem(sys.argv[1], sys.argv[2]); "
                 "r=OneshotPlanner(name='fast-downward').solve(p); assert r.plan is not None")
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    runs = [
        ("UP fast-downward (lama-first), 40x6", "fast-downward lama-first", [py, "-c", up_script, str(dpath), str(ppath)]),
        ("pyperplan CLI gbf hff, 40x6", "pyperplan gbf hff", [py, "-m", "pyperplan", "-s", "gbf", "-H", "hff",
                                                               str(dpath), str(ppath)]),
        ("tidyplan plan (fd default), 40x6", "fast-downward lama-first", [py, "-m", "tidyplan", "plan", str(dpath), str(ppath)]),
        ("tidyplan plan --planner pyperplan-lib, 40x6", "pyperplan gbf hff",
         [py, "-m", "tidyplan", "plan", str(dpath), str(ppath), "--planner", "pyperplan-lib"]),
        ("pyperplan CLI default (bfs), 10x6", None, [py, "-m", "pyperplan", str(dpath), str(small)]),
    ]
    out = []
    for label, anchor, argv in runs:
        t0 = time.perf_counter()
        try:
            proc = subprocess.run(argv, cwd=tmp, env=env, capture_output=True, timeout=timeout)
            seconds = time.perf_counter() - t0 if proc.returncode == 0 else None
        except subprocess.TimeoutExpired:
            seconds = None  # subprocess.run kills the process; pyperplan has no children
        out.append((label, anchor, seconds))
        print(f"  whole process: {label}: {seconds if seconds is not None else 'timeout/failed'} (load {load()})",
              file=sys.stderr)
    return out


def table(rows) -> str:
    lines = ["| objects | shelves | lower bound | planner | wall (s) | CPU (s) | length | length / bound | status |",
             "|---:|---:|---:|---|---:|---:|---:|---:|---|"]
    for r in rows:
        t = f"{r['seconds']:.2f} | {r['cpu']:.2f}" if "seconds" in r else "- | -"
        ln = str(r["length"]) if "length" in r else "-"
        ratio = f"{r['ratio']:.3f}" if "ratio" in r else "-"
        lines.append(f"| {r['objects']} | {r['shelves']} | {r['bound']} | {r['planner']} | {t} | {ln} | {ratio} | "
                     f"{r['status']}{' (' + r['note'] + ')' if 'note' in r else ''} |")
    return "\n".join(lines)


def plot(rows, path: Path) -> None:
    """Time (top) and length / bound (bottom) against objects, one column per shelf count."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    labels = list(dict.fromkeys(r["planner"] for r in rows))
    colours = dict(zip(labels, plt.rcParams["axes.prop_cycle"].by_key()["color"]))
    fig, axes = plt.subplots(2, len(SHELVES), figsize=(4 * len(SHELVES), 7), sharex=True, sharey="row")
    for col, k in enumerate(SHELVES):
        for label in labels:
            pts = [(r["objects"], r["seconds"], r["cpu"], r["ratio"]) for r in rows
                   if r["planner"] == label and r["shelves"] == k and "seconds" in r]
            if not pts:
                continue
            xs, ts, cs, qs = zip(*pts)
            axes[0, col].plot(xs, ts, "-o", color=colours[label], label=f"{label} (wall)")
            axes[0, col].plot(xs, cs, ":", color=colours[label], label=f"{label} (CPU)")
            axes[1, col].plot(xs, qs, "-o", color=colours[label], label=label)
        axes[0, col].set(xscale="log", yscale="log", title=f"{k} shelves")
        axes[0, col].axhline(1.0, color="grey", lw=0.6)
        axes[0, col].axhline(5.0, color="grey", lw=0.6)
        axes[1, col].axhline(1.10, color="grey", lw=0.6)
        axes[1, col].set(xlabel="objects")
        axes[1, col].set_xticks(OBJECTS, [str(n) for n in OBJECTS])
        axes[1, col].xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    axes[0, 0].set_ylabel("solve() seconds in process (wall -o-, CPU ...)")
    axes[1, 0].set_ylabel("plan length / lower bound")
    axes[1, 0].legend(fontsize=7)
    fig.suptitle(f"tidyplan planning on synthetic tidy tasks (2 shared cores, load ~{load()}); goals: grey lines")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--timeout", type=float, default=20.0, help="per planner call (default 20 s)")
    ap.add_argument("--quick", action="store_true", help="only 5-20 objects and the fd planner")
    ap.add_argument("--plot", default=str(ROOT / "docs" / "planning_scaling.png"))
    args = ap.parse_args(argv)
    objects = OBJECTS[:3] if args.quick else OBJECTS
    configs = CONFIGS[:1] if args.quick else CONFIGS
    print(f"bench_planning: synthetic tasks (random_task seed 0), load at start {load()} on {os.cpu_count()} cores",
          file=sys.stderr)
    t0 = time.perf_counter()
    rows = scaling(args.timeout, objects, SHELVES, configs)
    caps = [] if args.quick else capacity(args.timeout)
    procs = [] if args.quick else whole_process(args.timeout)
    print("## Planning scaling (synthetic tasks; time = solve() in process: write problem, plan, validate;"
          f" median of repeats for the default; per-call timeout {args.timeout:g} s)")
    print(f"uptime load average at the end: {open('/proc/loadavg').read().split()[:3]}, {os.cpu_count()} cores\n")
    print(table(rows))
    if caps:
        print("\n## Plain vs capacity domain, default planner (shelf capacities make the targets tight)\n")
        print("| objects × shelves | slots / shelf | domain | wall (s) | CPU (s) | length | lower bound |")
        print("|---|---:|---|---:|---:|---:|---:|")
        for r in caps:
            t = f"{r['seconds']:.2f} | {r['cpu']:.2f} | {r['length']}" if "seconds" in r else f"{r['status']} | - | -"
            print(f"| {r['objects']} × {r['shelves']} | {r['slots']} | {r['domain']} | {t} | {r['bound']} |")
    if procs:
        print("\n## Whole process, 40 objects / 6 shelves (this run) beside the issue's anchors\n")
        print("| run | seconds (this run) | anchor (issue) | ratio to the anchor's setting in this run |")
        print("|---|---:|---:|---:|")
        setting = {a: s for (lbl, a, s) in procs[:2]}
        for label, anchor, seconds in procs:
            given = f"{ANCHORS[anchor]:.1f}" if anchor in ANCHORS else "times out (10 objects)"
            ref = setting.get(anchor)
            ratio = f"{seconds / ref:.2f}" if seconds and ref and "tidyplan" in label else "-"
            shown = f"{seconds:.2f}" if seconds is not None else f"timeout {args.timeout:g} s"
            print(f"| {label} | {shown} | {given} | {ratio} |")
        print("\n(ratio: the tidyplan run over the anchor's own setting, both measured in this run)")
        ref = setting.get("fast-downward lama-first")
        ours = next((r for r in rows if r["planner"] == "fd (default)" and r["objects"] == 40 and r["shelves"] == 6
                     and "seconds" in r), None)
        if ref and ours:
            print(f"\nin process, default planner, 40x6: {ours['seconds']:.2f} s = {ours['seconds'] / ref:.2f} x the "
                  f"anchor's setting measured in this run ({ref:.2f} s whole process); at the machine state in which "
                  f"the anchor read {ANCHORS['fast-downward lama-first']:.1f} s that is about "
                  f"{ours['seconds'] / ref * ANCHORS['fast-downward lama-first']:.2f} s")
    print(f"\ngoals: {GOALS}")
    ok = [r for r in rows if r["planner"] == "fd (default)" and "seconds" in r]
    for n, limit in ((40, 1.0), (80, 5.0)):
        worst = max((r["seconds"] for r in ok if r["objects"] == n), default=None)
        worst_cpu = max((r["cpu"] for r in ok if r["objects"] == n), default=None)
        if worst is not None:
            print(f"default planner, {n} objects: worst wall {worst:.2f} s, worst CPU {worst_cpu:.2f} s over shelf "
                  f"counts (goal < {limit:g} s): wall {'met' if worst < limit else 'NOT met'}, "
                  f"CPU {'met' if worst_cpu < limit else 'NOT met'}")
    worst_q = max((r["ratio"] for r in ok), default=None)
    if worst_q is not None:
        print(f"default planner, worst length / bound: {worst_q:.3f} (goal <= 1.10): {'met' if worst_q <= 1.10 else 'NOT met'}")
    if not args.quick:
        plot(rows, Path(args.plot))
        print(f"plot: {args.plot}")
    print(f"benchmark took {time.perf_counter() - t0:.0f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
