"""Benchmark: seeded tidy-up episodes in physics, beside the paper's robot experiment and human predictors.

Part A (the issue's goal): 20 episodes, 17 objects of a participant with O = 5 moved to the table.
Part B (the paper's robot experiment): 25 runs, 15 objects on the shelves and 2 on the table.
Part C (recovery): episodes where the first grasp of one table object slips; the robot must re-plan.
Reports placements achieved in physics, shelf choices matching the participant, the arrangement error
d, re-plans and wall time per episode (median), with the machine load. Synthetic scenario: the
figures are ours, the paper's (real PR2, real participants) are printed beside them as anchors only.

    PYTHONPATH=. python bench/bench_episode.py [--episodes 20] [--runs 25] [--out bench/out]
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

PAPER_ROBOT_SHARE = 0.82          # Abdo et al., real robot experiment: correct shelf for 82% of objects
PAPER_HUMAN_D = {2: (0.07, 0.17), 4: (0.27, 0.25), 6: (0.24, 0.22)}   # humans' d (mean, sd) by O
GOAL_ACHIEVED = 0.98
GOAL_SECONDS = 60.0


def load() -> str:
    try:
        return " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        return "n/a"


def run_set(name: str, n: int, n_table: int, planner: str, cache: str, seed0: int, slip: bool = False) -> dict:
    from tidyplan.episode import choose_table_objects
    from tidyplan.scenarios import load_scenario

    arrangements = load_scenario("groceries").arrangements
    rows = []
    for i in range(n):
        user, seed = i % 15, seed0 + i
        # Part C: the first grasp of one table object slips (chosen with the seed), to measure recovery.
        faults = ((choose_table_objects(arrangements[user], n_table, seed)[i % n_table], "slip"),) if slip else ()
        cfg = EpisodeConfig(user=user, seed=seed, n_table=n_table, planner=planner, images=False,
                            cache_dir=cache, faults=faults)
        t0 = time.perf_counter()
        res = run_episode(cfg, progress=lambda msg: None)
        wall = time.perf_counter() - t0
        s = res.scores
        rows.append({"user": cfg.user, "seed": cfg.seed, "ok": res.execution["ok"], "n": s["n"],
                     "achieved": s["achieved"], "chose": s["chose_participant_shelf"],
                     "on_shelf": s["on_participant_shelf"], "d": s["d"], "replans": res.execution["replans"],
                     "wall_s": wall, "execute_s": res.timings.get("execute", 0.0),
                     "plan_s": res.timings.get("plan", 0.0), "reason": res.execution["reason"],
                     "unseen_kept": len(res.execution.get("unseen_kept", []))})
        print(f"  {name} {i + 1}/{n}: user {cfg.user} seed {cfg.seed}: {res.verdict}", file=sys.stderr, flush=True)
    total = sum(r["n"] for r in rows)
    if not rows:
        return {"episodes": 0, "objects_on_table": n_table, "placements": 0, "achieved": float("nan"),
                "chose_participant": float("nan"), "on_participant_shelf": float("nan"), "d_mean": float("nan"),
                "d_sd": float("nan"), "replans_total": 0, "episodes_ok": 0, "unseen_kept": 0,
                "wall_median_s": float("nan"), "wall_max_s": float("nan"), "execute_median_s": float("nan"),
                "plan_median_s": float("nan"), "rows": []}
    return {
        "episodes": n, "objects_on_table": n_table, "placements": total,
        "achieved": sum(r["achieved"] for r in rows) / total,
        "chose_participant": sum(r["chose"] for r in rows) / total,
        "on_participant_shelf": sum(r["on_shelf"] for r in rows) / total,
        "d_mean": float(np.mean([r["d"] for r in rows])), "d_sd": float(np.std([r["d"] for r in rows])),
        "replans_total": int(sum(r["replans"] for r in rows)),
        "episodes_ok": int(sum(r["ok"] for r in rows)),
        "unseen_kept": int(sum(r["unseen_kept"] for r in rows)),
        "wall_median_s": float(np.median([r["wall_s"] for r in rows])),
        "wall_max_s": float(np.max([r["wall_s"] for r in rows])),
        "execute_median_s": float(np.median([r["execute_s"] for r in rows])),
        "plan_median_s": float(np.median([r["plan_s"] for r in rows])),
        "rows": rows,
    }


def table(a: dict, b: dict, c: dict, load_before: str, load_after: str) -> str:
    human_a = "humans O=4: %.2f, O=6: %.2f" % (PAPER_HUMAN_D[4][0], PAPER_HUMAN_D[6][0])
    lines = [
        "| measure | A: 20 episodes, O = 5 (17 objects) | B: 25 runs, O = 2 (paper's robot setting) | goal / paper anchor |",
        "|---|---|---|---|",
        f"| placements achieved in physics | {a['achieved']:.1%} ({a['placements']}) | {b['achieved']:.1%} ({b['placements']}) | goal ≥ {GOAL_ACHIEVED:.0%} |",
        f"| placed on the participant's shelf | {a['on_participant_shelf']:.1%} | {b['on_participant_shelf']:.1%} | paper (PR2, O = 2): {PAPER_ROBOT_SHARE:.0%} |",
        f"| shelf chosen = participant's | {a['chose_participant']:.1%} | {b['chose_participant']:.1%} | |",
        f"| arrangement error d (mean ± sd) | {a['d_mean']:.2f} ± {a['d_sd']:.2f} | {b['d_mean']:.2f} ± {b['d_sd']:.2f} | humans O = 2: {PAPER_HUMAN_D[2][0]:.2f}; {human_a} |",
        f"| re-plans (total) | {a['replans_total']} | {b['replans_total']} | |",
        f"| episodes ending with every goal met | {a['episodes_ok']}/{a['episodes']} | {b['episodes_ok']}/{b['episodes']} | |",
        f"| placed objects perception missed at the end | {a['unseen_kept']} | {b['unseen_kept']} | |",
        f"| wall time per episode, median (max) | {a['wall_median_s']:.1f} s ({a['wall_max_s']:.1f}) | {b['wall_median_s']:.1f} s ({b['wall_max_s']:.1f}) | goal < {GOAL_SECONDS:.0f} s for O = 5 |",
        f"| of which execution / planning, median | {a['execute_median_s']:.1f} s / {a['plan_median_s']:.1f} s | {b['execute_median_s']:.1f} s / {b['plan_median_s']:.1f} s | |",
    ]
    if c:
        lines.append(f"\nC: {c['episodes']} O = 5 episodes with one injected slipping grasp each: "
                     f"{c['episodes_ok']}/{c['episodes']} recovered (every goal met), {c['replans_total']} re-plans, "
                     f"{c['achieved']:.0%} of placements achieved, median wall time {c['wall_median_s']:.1f} s.")
    lines.append(f"\nload average (1, 5, 15 min) before: {load_before}; after: {load_after}; "
                 f"{os.cpu_count()} cores. Synthetic scenario: ours, not the paper's data.")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--runs", type=int, default=25)
    ap.add_argument("--faults", type=int, default=5, help="episodes with an injected slipping grasp (part C)")
    ap.add_argument("--planner", default="fd")
    ap.add_argument("--out", default=None, help="write bench_episode.json and .md here")
    args = ap.parse_args(argv)
    before = load()
    with tempfile.TemporaryDirectory(prefix="tidyplan-bench-") as cache:
        a = run_set("A", args.episodes, 5, args.planner, cache, seed0=0)
        b = run_set("B", args.runs, 2, args.planner, cache, seed0=1000)
        c = run_set("C", args.faults, 5, args.planner, cache, seed0=2000, slip=True) if args.faults > 0 else {}
    after = load()
    text = table(a, b, c, before, after)
    print(text)
    if args.out:
        out = Path(args.out)
        atomic_write_text(out / "bench_episode.md", text + "\n")
        atomic_write_text(out / "bench_episode.json", json.dumps({"A": a, "B": b, "C": c, "load_before": before,
                                                                 "load_after": after}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
