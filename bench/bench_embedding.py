"""Embedding expert: load and embedding times against the issue's goals, and the choice of cos -> rho mapping.

    .venv/bin/python bench/bench_embedding.py [--quick] [--no-mapping]

Table 1 times our numpy all-MiniLM-L6-v2 (cold load in a fresh process, one name, a batch of 50
names per name, with BLAS capped at 1 thread and left at the machine's default, and a lookup from
the caches). Table 2 chose the mapping of cosine to the expert's rho in [0, 1]: leave-one-out over
the *train* objects of housekeep-dev (real crowd annotations; val and Housekeep's test objects are
not used here), the embedding expert alone through the paper's expert equation, beside the baselines.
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
import time; t, c = time.perf_counter(), time.process_time()
from tidyplan.preferences.experts.minilm import MiniLMEncoder
e = MiniLMEncoder.load(); t1, c1 = time.perf_counter(), time.process_time()
e.encode(["a toothbrush"]); t2, c2 = time.perf_counter(), time.process_time()
print(t1 - t, t2 - t1, c1 - c, c2 - c1)
"""


def timing_rows(quick: bool) -> list[list]:
    """[what, wall ms, CPU ms, goal, verdict]: medians; the verdict reads the CPU time, since on a
    shared machine the wall time mostly measures the other processes."""
    from tidyplan.preferences.experts.embedding import NameEmbeddings
    from tidyplan.preferences.experts.minilm import MiniLMEncoder

    runs = 3 if quick else 7
    colds = np.array([[float(x) for x in subprocess.run([sys.executable, "-c", COLD], check=True, capture_output=True,
                                                        text=True).stdout.split()] for _ in range(runs)])
    load, first, load_cpu, first_cpu = np.median(colds, axis=0)
    enc = MiniLMEncoder.load()
    rows = [["load (fresh process: import, weights, tokenizer)", load, load_cpu, 1.0],
            ["first embedding after load (imports threadpoolctl)", first, first_cpu, None]]
    batch = [f"a {n}" for n in NAMES] * 5
    for threads, label in ((1, "BLAS 1 thread (default)"), (None, "BLAS machine default")):
        one = _median(lambda: enc.encode(["a toothbrush"], threads=threads), 30 if not quick else 10)
        per = _median(lambda: enc.encode(batch, threads=threads), 5 if not quick else 2) / len(batch)
        rows.append([f"one name, {label}", *one, 5e-3])
        rows.append([f"per name in a batch of 50, {label}", *per, 5e-3])
    with tempfile.TemporaryDirectory() as tmp:
        NameEmbeddings(tmp, encoder=enc).vectors(batch)
        disk = NameEmbeddings(tmp)
        t, c = time.perf_counter(), time.process_time()
        disk.vectors(batch)
        rows.append(["50 names from the disk cache (model not loaded)", time.perf_counter() - t, time.process_time() - c, None])
        rows.append(["one name from the in-process cache", *_median(lambda: disk.vectors(["a toothbrush"]), 200), 5e-3])
    return [[what, wall * 1e3, cpu * 1e3, "" if goal is None else f"< {goal * 1e3:g}",
             "" if goal is None else ("met" if cpu < goal else "NOT met")] for what, wall, cpu, goal in rows]


def _median(f, n: int) -> np.ndarray:
    """Median (wall, CPU) seconds of `f()` over `n` calls after one warm-up."""
    f()
    out = []
    for _ in range(n):
        t, c = time.perf_counter(), time.process_time()
        f()
        out.append((time.perf_counter() - t, time.process_time() - c))
    return np.median(np.array(out), axis=0)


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
    """Accuracy of each cos -> rho mapping through the paper's expert equation (expert_predictions,
    container score = mean predicted rating with its objects), at the paper's abstention threshold
    0.4 and without one, leaving each train object out of its room in turn; with the anchors."""
    from tidyplan.preferences.experts.embedding import MAPPINGS, EmbeddingExpert, NameEmbeddings, default_cache
    from tidyplan.preferences.experts.expert import expert_predictions

    rooms = housekeep_rooms("train")
    if quick:
        rooms = dict(list(rooms.items())[:4])
    expert = EmbeddingExpert(embeddings=NameEmbeddings(default_cache()))
    configs = [(m, t) for m in MAPPINGS for t in (0.4, 0.0)]
    hits = defaultdict(float)
    n = 0
    for best, correct in rooms.values():
        objs = list(best)
        V = expert.embeddings.vectors([expert.ground(o).matched for o in objs]).astype(np.float64)
        cos = np.clip(V @ V.T, -1.0, 1.0)
        where = np.array([best[o] for o in objs])
        same = (where[:, None] == where[None, :]).astype(float)
        for i, o in enumerate(objs):
            rest = np.array([j for j in range(len(objs)) if j != i])
            containers = sorted(set(where[rest]))
            if not correct[o] & set(containers):
                continue
            n += 1
            sizes = {c: int((where[rest] == c).sum()) for c in containers}
            hits["most-filled container"] += max(containers, key=sizes.get) in correct[o]
            hits["uniform random container"] += len(correct[o] & set(containers)) / len(containers)
            nearest = rest[np.argmax(cos[i, rest])]
            hits["nearest placed object's container (cosine)"] += where[nearest] in correct[o]
            R = same.copy()
            R[i, :] = R[:, i] = np.nan
            for m, t in configs:
                S = MAPPINGS[m](cos)
                np.fill_diagonal(S, 1.0)
                P = expert_predictions(S, R, t)[i]
                per = {c: np.nanmean(P[rest[where[rest] == c]]) for c in containers
                       if not np.isnan(P[rest[where[rest] == c]]).all()}
                if per:
                    hits[f"{m}, paper's equation, threshold {t}"] += max(sorted(per), key=per.get) in correct[o]
    names = ["uniform random container", "most-filled container", "nearest placed object's container (cosine)"]
    return [[k, hits[k] / n, n] for k in names + [f"{m}, paper's equation, threshold {t}" for m, t in configs]]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer repeats, four rooms")
    ap.add_argument("--no-mapping", action="store_true", help="timings only")
    args = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    print("\nall-MiniLM-L6-v2 in numpy: time (median)")
    print(f"{'what':68s} {'wall ms':>9s} {'CPU ms':>9s} {'goal ms':>8s}  verdict (on CPU time)")
    for what, wall, cpu, goal, verdict in timing_rows(args.quick):
        print(f"{what:68s} {wall:9.2f} {cpu:9.2f} {goal:>8s}  {verdict}")
    if args.no_mapping:
        return
    print("\ncos -> rho mapping: leave-one-out placement of housekeep-dev TRAIN objects (real crowd data), "
          "embedding expert alone")
    print(f"{'configuration':48s} {'accuracy':>8s} {'objects':>8s}")
    for name, acc, n in mapping_rows(args.quick):
        print(f"{name:48s} {acc:8.3f} {n:8d}")


if __name__ == "__main__":
    main()
