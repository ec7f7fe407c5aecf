"""Embedding expert: load and embedding times against the issue's goals, and the choice of cos -> rho mapping.

    .venv/bin/python bench/bench_embedding.py [--quick] [--no-mapping]

Table 1 times our numpy all-MiniLM-L6-v2 (cold load in a fresh process, one name, a batch of 50
names per name, with BLAS capped at 1 thread and left at the machine's default, and a lookup from
the caches). Table 2 chose the mapping of cosine to the expert's rho in [0, 1]: leave-one-out over
the *train* objects of housekeep-dev (real crowd annotations; val and Housekeep's test objects are
not used here), the embedding expert alone through `place_new_objects`, beside the two baselines.
"""

from __future__ import annotations

import argparse
import csv
import os
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
HOUSEKEEP = ROOT.parent / "shared" / "data" / "housekeep-dev" / "annotations.csv"
NAMES = ("toothbrush, frying pan, jenga, motherboard, hand sanitizer, bath towel, cereal box, "
         "dumbbell, board game, laptop charger").split(", ")

COLD = """
import time; t = time.perf_counter()
from tidyplan.preferences.experts.minilm import MiniLMEncoder
e = MiniLMEncoder.load(); t1 = time.perf_counter()
e.encode(["a toothbrush"]); t2 = time.perf_counter()
print(t1 - t, t2 - t1)
"""


def timing_rows(quick: bool) -> list[list]:
    from tidyplan.preferences.experts.embedding import NameEmbeddings
    from tidyplan.preferences.experts.minilm import MiniLMEncoder

    runs = 3 if quick else 7
    colds = [subprocess.run([sys.executable, "-c", COLD], check=True, capture_output=True, text=True).stdout.split()
             for _ in range(runs)]
    load = float(np.median([float(c[0]) for c in colds]))
    first = float(np.median([float(c[1]) for c in colds]))
    enc = MiniLMEncoder.load()
    rows = [["load (fresh process: import, weights, tokenizer)", load * 1e3, "< 1000", "met" if load < 1 else "NOT met"],
            ["first embedding after load", first * 1e3, "", ""]]
    batch = [f"a {n}" for n in NAMES] * 5
    for threads, label in ((1, "BLAS 1 thread (default)"), (None, "BLAS machine default")):
        one = _median(lambda: enc.encode(["a toothbrush"], threads=threads), 30 if not quick else 10)
        per = _median(lambda: enc.encode(batch, threads=threads), 5 if not quick else 2) / len(batch)
        rows.append([f"one name, {label}", one * 1e3, "< 5", "met" if one < 5e-3 else "NOT met"])
        rows.append([f"per name in a batch of 50, {label}", per * 1e3, "< 5", "met" if per < 5e-3 else "NOT met"])
    with tempfile.TemporaryDirectory() as tmp:
        NameEmbeddings(tmp, encoder=enc).vectors(batch)
        disk = NameEmbeddings(tmp)
        t = time.perf_counter()
        disk.vectors(batch)
        from_disk = time.perf_counter() - t
        hot = _median(lambda: disk.vectors(["a toothbrush"]), 200)
    rows.append(["50 names from the disk cache (new process state, model not loaded)", from_disk * 1e3, "", ""])
    rows.append(["one name from the in-process cache", hot * 1e3, "< 5", "met" if hot < 5e-3 else "NOT met"])
    return rows


def _median(f, n: int) -> float:
    f()
    out = []
    for _ in range(n):
        t = time.perf_counter()
        f()
        out.append(time.perf_counter() - t)
    return float(np.median(out))


def housekeep_rooms(split: str = "train", min_votes: int = 6):
    """{room: ({object: its most-voted correct receptacle}, {object: set of correct receptacles})}
    for the objects of `split`; an object with no receptacle at `min_votes` is left out."""
    votes = defaultdict(dict)
    with open(HOUSEKEEP, newline="") as fh:
        for row in csv.DictReader(fh):
            if row["split"] == split and int(row["tidy_votes"]) >= min_votes:
                rank = float(row["mean_tidy_rank"] or "inf")
                votes[row["room"]].setdefault(row["object"], []).append((-int(row["tidy_votes"]), rank, row["receptacle"]))
    rooms = {}
    for room, objs in sorted(votes.items()):
        best = {o: min(v)[2] for o, v in objs.items()}
        correct = {o: {r for _, _, r in v} for o, v in objs.items()}
        rooms[room] = (best, correct)
    return rooms


def mapping_rows(quick: bool) -> list[list]:
    from tidyplan.experiments.household import PAPER_SETTINGS
    from tidyplan.preferences.experts.embedding import EmbeddingExpert, NameEmbeddings, default_cache
    from tidyplan.preferences.experts.placement import place_new_objects

    rooms = housekeep_rooms("train")
    if quick:
        rooms = dict(list(rooms.items())[:4])
    names = NameEmbeddings(default_cache())
    configs = {f"{m}, {label}": (EmbeddingExpert(embeddings=names, mapping=m), kw)
               for m in ("clipped", "half") for label, kw in (("paper's method", PAPER_SETTINGS), ("place defaults", {}))}
    hits = defaultdict(int)
    n = 0
    for room, (best, correct) in rooms.items():
        for o in best:
            arrangement = defaultdict(list)
            for x, r in best.items():
                if x != o:
                    arrangement[r].append(x)
            if not correct[o] & set(arrangement):
                continue
            n += 1
            sizes = {c: len(v) for c, v in arrangement.items()}
            hits["most-filled container"] += max(sizes, key=sizes.get) in correct[o]
            hits["uniform random container"] += len(correct[o] & set(arrangement)) / len(arrangement)
            for name, (expert, kw) in configs.items():
                got = place_new_objects(dict(arrangement), [o], [expert], **kw).assignment[o]
                hits[name] += got in correct[o]
    return [[name, hits[name] / n, n] for name in
            ["uniform random container", "most-filled container", *configs]]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer repeats, four rooms")
    ap.add_argument("--no-mapping", action="store_true", help="timings only")
    args = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    print("\nall-MiniLM-L6-v2 in numpy: time (median)")
    print(f"{'what':70s} {'ms':>9s} {'goal ms':>8s}  verdict")
    for what, ms, goal, verdict in timing_rows(args.quick):
        print(f"{what:70s} {ms:9.2f} {goal:>8s}  {verdict}")
    if args.no_mapping:
        return
    print("\ncos -> rho mapping: leave-one-out placement of housekeep-dev TRAIN objects (real crowd data), "
          "embedding expert alone")
    print(f"{'configuration':40s} {'accuracy':>8s} {'objects':>8s}")
    for name, acc, n in mapping_rows(args.quick):
        print(f"{name:40s} {acc:8.3f} {n:8d}")


if __name__ == "__main__":
    main()
