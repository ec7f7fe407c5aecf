"""Embedding expert: load and embedding times against the issue's goals, and the choice of cos -> rho mapping.

    .venv/bin/python bench/bench_embedding.py [--quick] [--no-mapping]

Table 1 times all-MiniLM-L6-v2 as the expert runs it, the encoder layers in onnxruntime (ours, the
default), beside the same model in our numpy forward pass (the anchor, and the fallback without
onnxruntime), in one run: cold load in a fresh process, the first embedding, one name, a batch of 50
names per name (numpy with BLAS capped at 1 thread, its default, and at the machine's default), and
lookups from the caches. Table 2 chose the mapping of cosine to the expert's rho in [0, 1]:
leave-one-out over the *train* objects of housekeep-dev (real crowd data; val and Housekeep's test
objects are not used here), the embedding expert alone through the paper's expert equation, beside
the baselines.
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
import sys, time; t, c = time.perf_counter(), time.process_time()
from tidyplan.preferences.experts.minilm import MiniLMEncoder
e = MiniLMEncoder.load(backend=sys.argv[1]); t1, c1 = time.perf_counter(), time.process_time()
e.encode(["a toothbrush"]); t2, c2 = time.perf_counter(), time.process_time()
print(t1 - t, t2 - t1, c1 - c, c2 - c1)
"""
BACKENDS = ("onnxruntime", "numpy")


def timing_rows(quick: bool) -> list[list]:
    """[what, (wall, CPU) seconds per backend (None where it does not apply), goal seconds]: medians."""
    from tidyplan.preferences.experts.embedding import NameEmbeddings
    from tidyplan.preferences.experts.minilm import MiniLMEncoder

    runs = 3 if quick else 7
    cold = {}
    for b in BACKENDS:
        out = [subprocess.run([sys.executable, "-c", COLD, b], check=True, capture_output=True, text=True).stdout
               for _ in range(runs)]
        load, first, load_cpu, first_cpu = np.median(np.array([[float(x) for x in o.split()] for o in out]), axis=0)
        cold[b] = (load, load_cpu), (first, first_cpu)
    rows = [["load (fresh process: import, weights, tokenizer, session)", *[cold[b][0] for b in BACKENDS], 1.0],
            ["first embedding after load", *[cold[b][1] for b in BACKENDS], None]]
    encoders = {b: MiniLMEncoder.load(backend=b) for b in BACKENDS}
    batch = [f"a {n}" for n in NAMES] * 5
    n_one, n_batch = (10, 2) if quick else (30, 5)
    for threads, label in ((1, "BLAS 1 thread"), (None, "BLAS machine default")):
        numpy_only = threads is None
        one = {b: None if numpy_only and b != "numpy" else
               _median(lambda: encoders[b].encode(["a toothbrush"], threads=threads), n_one) for b in BACKENDS}
        per = {b: None if numpy_only and b != "numpy" else
               _median(lambda: encoders[b].encode(batch, threads=threads), n_batch) / len(batch) for b in BACKENDS}
        suffix = f" (numpy: {label})"
        rows.append([f"one name{suffix}", *[one[b] for b in BACKENDS], 5e-3])
        rows.append([f"per name in a batch of 50{suffix}", *[per[b] for b in BACKENDS], 5e-3])
    with tempfile.TemporaryDirectory() as tmp:
        NameEmbeddings(tmp, encoder=encoders["onnxruntime"]).vectors(batch)
        disk = NameEmbeddings(tmp)
        t, c = time.perf_counter(), time.process_time()
        disk.vectors(batch)
        rows.append(["50 names from the disk cache (model not loaded)",
                     (time.perf_counter() - t, time.process_time() - c), None, None])
        rows.append(["one name from the in-process cache", _median(lambda: disk.vectors(["a toothbrush"]), 200), None, 5e-3])
    return rows


def _median(f, n: int) -> np.ndarray:
    """Median (wall, CPU) seconds of `f()` over `n` calls after one warm-up."""
    f()
    out = []
    for _ in range(n):
        t, c = time.perf_counter(), time.process_time()
        f()
        out.append((time.perf_counter() - t, time.process_time() - c))
    return np.median(np.array(out), axis=0)


def print_timing(rows: list[list]) -> None:
    """The timing table; the verdict reads our (onnxruntime) wall time and CPU time."""
    print("| what | onnxruntime (ours) wall ms | CPU ms | numpy (anchor) wall ms | CPU ms | numpy/ours (CPU) | goal ms | verdict |")
    print("|---|---|---|---|---|---|---|---|")
    cell = lambda v: "" if v is None else f"{v[0] * 1e3:.2f} | {v[1] * 1e3:.2f}"  # noqa: E731
    for what, ours, anchor, goal in rows:
        ratio = f"{anchor[1] / ours[1]:.1f}" if ours is not None and anchor is not None and ours[1] > 0 else ""
        verdict = ""
        if goal is not None and ours is not None:
            verdict = ("met" if max(ours) < goal else "met on CPU, not on wall" if ours[1] < goal else "NOT met")
        print(f"| {what} | {cell(ours) or ' | '} | {cell(anchor) or ' | '} | {ratio} | "
              f"{'' if goal is None else f'< {goal * 1e3:g}'} | {verdict} |")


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
    print("load average %.2f %.2f %.2f on %d cores" % (*os.getloadavg(), os.cpu_count()))
    print("\nall-MiniLM-L6-v2: time (medians)")
    print_timing(timing_rows(args.quick))
    print("load average after: %.2f %.2f %.2f" % os.getloadavg())
    if args.no_mapping:
        return
    print("\ncos -> rho mapping: leave-one-out placement of housekeep-dev TRAIN objects (real crowd data), "
          "embedding expert alone")
    print(f"{'configuration':48s} {'accuracy':>8s} {'objects':>8s}")
    for name, acc, n in mapping_rows(args.quick):
        print(f"{name:48s} {acc:8.3f} {n:8d}")


if __name__ == "__main__":
    main()
