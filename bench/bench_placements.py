"""Benchmark: placements that mean what a person means, grocery shelves and toy boxes, with motion planning.

Runs seeded O = 5 episodes of the groceries scenario (shelves, side grasps) and of the toys scenario
(open boxes, top grasps), with the OMPL arm motion planner on, and judges every planned placement twice:
from the physics state (inside the target, upright within 15 deg, at rest) and from perception's final
look (inside and upright as the markers show it; objects it did not see are counted apart, never as
seen). Also: box success for toys (the paper's toys measure, beside its 80% at P = 300), how often and
how long the arm motion planner planned, and wall time per episode with the machine load. Synthetic
scenarios: the figures are ours; the paper's number is printed beside them as an anchor only.

    PYTHONPATH=. python bench/bench_placements.py [--episodes 20] [--seed0 100] [--out bench/results/placements.json]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from tidyplan.atomic import atomic_write_text
from tidyplan.episode import EpisodeConfig, run_episode

GOAL_ACHIEVED = 0.98
GOAL_MEDIAN_S = 15.0
PAPER_TOYS_BOX_SUCCESS = 0.80  # Abdo et al., toys: boxes predicted right for ~80% of objects at P = 300


def load() -> str:
    try:
        return " ".join(f"{x:.1f}" for x in os.getloadavg())
    except OSError:
        return "n/a"


def _cpu() -> float:
    """CPU seconds of this process and its finished children (the Fast Downward planner runs as one)."""
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


def run_set(scenario: str, n: int, cache: str, seed0: int = 100, rows_out: Path | None = None) -> dict:
    from tidyplan.scenarios import load_scenario

    users = len(load_scenario(scenario).arrangements)
    rows = []
    for i in range(n):
        cfg = EpisodeConfig(scenario=scenario, user=i % users, seed=seed0 + i, n_table=5, images=False,
                            cache_dir=cache)
        t0, c0 = time.perf_counter(), _cpu()
        res = run_episode(cfg, progress=lambda msg: None)
        wall, cpu = time.perf_counter() - t0, _cpu() - c0
        s, m = res.scores, res.execution.get("motion") or {}
        rows.append({"user": cfg.user, "seed": cfg.seed, "ok": res.execution["ok"], "n": s["n"],
                     "achieved_physics": s["achieved_physics"], "toppled_physics": s["toppled_physics"],
                     "seen": s["seen"], "achieved_seen": s["achieved_seen"], "toppled_seen": s["toppled_seen"],
                     "unseen": s["unseen"], "on_participant": s["on_participant_shelf"],
                     "replans": res.execution["replans"], "wall_s": wall, "cpu_s": cpu,
                     "plans": m.get("plans", 0), "solved": m.get("solved", 0), "direct": m.get("direct", 0),
                     "plan_s_total": m.get("seconds_total", 0.0), "plan_s_max": m.get("seconds_max", 0.0),
                     "plan_failures": m.get("failures", []), "load": load()})
        r = rows[-1]
        if rows_out is not None:  # one JSON line per episode as it ends, so a cut-short run still counts
            with open(rows_out, "a", encoding="utf-8") as fh:
                fh.write(json.dumps({"scenario": scenario, **r}) + "\n")
        print(f"  {scenario} user {cfg.user} seed {cfg.seed}: physics {r['achieved_physics']}/{r['n']}, seen "
              f"{r['achieved_seen']}/{r['seen']} (unseen {r['unseen']}), {r['replans']} re-plans, "
              f"{r['plans']} arm plans, {wall:.1f} s wall / {cpu:.1f} s CPU, load {r['load']}",
              file=sys.stderr, flush=True)
    return summarise(rows)


def summarise(rows: list[dict]) -> dict:
    n = sum(r["n"] for r in rows)
    seen = sum(r["seen"] for r in rows)
    walls = [r["wall_s"] for r in rows]
    cpus = [r["cpu_s"] for r in rows]
    plans = sum(r["plans"] for r in rows)
    return {"episodes": len(rows), "placements": n,
            "achieved_physics": sum(r["achieved_physics"] for r in rows),
            "toppled_physics": sum(r["toppled_physics"] for r in rows),
            "seen": seen, "achieved_seen": sum(r["achieved_seen"] for r in rows),
            "toppled_seen": sum(r["toppled_seen"] for r in rows), "unseen": sum(r["unseen"] for r in rows),
            "on_participant": sum(r["on_participant"] for r in rows),
            "replans": sum(r["replans"] for r in rows),
            "wall_median_s": float(np.median(walls)) if walls else 0.0, "wall_max_s": max(walls, default=0.0),
            "cpu_median_s": float(np.median(cpus)) if cpus else 0.0,
            "arm_plans": plans, "arm_solved": sum(r["solved"] for r in rows),
            "arm_direct": sum(r["direct"] for r in rows),
            "arm_plan_s_per_episode": float(np.median([r["plan_s_total"] for r in rows])) if rows else 0.0,
            "arm_plan_s_max": max((r["plan_s_max"] for r in rows), default=0.0),
            "rows": rows}


def pct(a: int, b: int) -> str:
    return f"{100 * a / b:.0f}% ({a} of {b})" if b else "n/a"


def table(g: dict, t: dict) -> str:
    lines = ["| measure | groceries, O = 5 (shelves) | toys, O = 5 (boxes) | goal / paper anchor |",
             "|---|---|---|---|",
             f"| episodes | {g['episodes']} | {t['episodes']} | 20 each |",
             f"| placements achieved, physics (inside, upright or lying as meant, at rest) | {pct(g['achieved_physics'], g['placements'])} "
             f"| {pct(t['achieved_physics'], t['placements'])} | >= 98% |",
             f"| toppled, physics | {g['toppled_physics']} | {t['toppled_physics']} | toppled = failed |",
             f"| placements achieved, perception (of those it saw) | {pct(g['achieved_seen'], g['seen'])} "
             f"| {pct(t['achieved_seen'], t['seen'])} | >= 98% |",
             f"| placed objects perception did not see at the end (belief only, not counted) | {g['unseen']} | {t['unseen']} | |",
             f"| in the participant's shelf / box (box success for toys) | {pct(g['on_participant'], g['placements'])} "
             f"| {pct(t['on_participant'], t['placements'])} | paper, toys at P = 300: {PAPER_TOYS_BOX_SUCCESS:.0%} |",
             f"| re-plans | {g['replans']} | {t['replans']} | |",
             f"| arm motion plans (solved; straight joint move sufficed) | {g['arm_plans']} ({g['arm_solved']}; {g['arm_direct']}) "
             f"| {t['arm_plans']} ({t['arm_solved']}; {t['arm_direct']}) | |",
             f"| arm planning time per episode, median (slowest single plan) | {g['arm_plan_s_per_episode']:.2f} s ({g['arm_plan_s_max']:.2f} s) "
             f"| {t['arm_plan_s_per_episode']:.2f} s ({t['arm_plan_s_max']:.2f} s) | |",
             f"| wall time per episode, median (max) | {g['wall_median_s']:.1f} s ({g['wall_max_s']:.1f}) "
             f"| {t['wall_median_s']:.1f} s ({t['wall_max_s']:.1f}) | <= {GOAL_MEDIAN_S:.0f} s for O = 5 |",
             f"| CPU time per episode (incl. the planner subprocess), median | {g['cpu_median_s']:.1f} s | {t['cpu_median_s']:.1f} s | (about the wall time on an idle core) |"]
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--scenarios", default="groceries,toys")
    ap.add_argument("--seed0", type=int, default=100,
                    help="seed of the first episode (episode i: seed SEED0 + i, participant i mod the scenario's "
                         "count); 100-119 and 300-319 are development seeds, the fixes were made on them")
    ap.add_argument("--out", default="bench/results/placements.json")
    ap.add_argument("--rows", help="append one JSON line per episode here as it ends")
    ap.add_argument("--summarise", help="print the table of the episodes in this --rows file and stop")
    args = ap.parse_args(argv)
    if args.summarise:
        rows = [json.loads(line) for line in Path(args.summarise).read_text(encoding="utf-8").splitlines() if line]
        g = summarise([r for r in rows if r["scenario"] == "groceries"])
        t = summarise([r for r in rows if r["scenario"] == "toys"])
        print(table(g, t))
        return 0
    with tempfile.TemporaryDirectory() as cache:
        print(f"load before: {load()}", file=sys.stderr)
        rows_out = Path(args.rows) if args.rows else None
        results = {s: run_set(s, args.episodes, cache, seed0=args.seed0, rows_out=rows_out)
                   for s in args.scenarios.split(",")}
    empty = summarise([])
    print(table(results.get("groceries", empty), results.get("toys", empty)))
    print(f"\nseeds {args.seed0}-{args.seed0 + args.episodes - 1}; load average after: {load()} (2 cores shared); "
          "synthetic scenarios, not the paper's data")
    if args.out:
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        atomic_write_text(Path(args.out), json.dumps({**results, "seed0": args.seed0, "synthetic": True}, indent=1,
                                                     default=str) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
