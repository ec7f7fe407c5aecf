"""Side-by-side tables: the paper's figure / our `--protocol paper` / our `--protocol ours`, per experiment.

Reads the result files `tidyplan evaluate EXPERIMENT --protocol P --out DIR` wrote (DIR/<experiment>-<P>.json)
and prints one Markdown table per experiment with the run counts each column used; writes the same as
JSON. Our numbers are measured on SYNTHETIC data; the paper's are its reported figures on its real data.

    python bench/protocol_tables.py [--dir bench/results/experiments] [--json bench/results/protocol_tables.json]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _get(d, *keys):
    for k in keys:
        if d is None:
            return None
        if isinstance(d, list):
            d = d[k] if isinstance(k, int) and k < len(d) else None
        else:
            d = d.get(str(k), d.get(k)) if isinstance(d, dict) else None
    return d


def _index(doc, key, x):
    xs = doc["data"][key] if doc else None
    return xs.index(x) if xs and x in xs else None


def rows_for(name: str, docs: dict) -> list[list]:
    """[measure, setting, paper, protocol paper, protocol ours] rows of one experiment."""
    from tidyplan.experiments import anchors

    rows = []

    def both(fn):
        return [fn(docs.get("paper")), fn(docs.get("ours"))]

    if name == "groceries":
        for m in ("CF", "CF-rand", "Baseline-I", "Baseline-II"):
            for p in (4, 8, 12, 20):
                rows.append([f"mean F {m}", f"P={p}", anchors.GROCERIES_F.get(m, {}).get(p)]
                            + both(lambda d: _get(d, "data", "f_mean", m, _index(d, "P", p))))
        for m in ("CF", "CF-rand"):
            for p in (4, 20):
                rows.append([f"mean error {m}", f"P={p}", anchors.GROCERIES_ERROR.get(m, {}).get(p)]
                            + both(lambda d: _get(d, "data", "error", m, _index(d, "P", p))))
    elif name == "toys":
        for m in ("CF", "CF-rand", "Baseline-I", "Baseline-II"):
            for p in (100, 300):
                rows.append([f"boxes recovered {m}", f"P={p}", anchors.TOYS_SUCCESS.get(m, {}).get(p)]
                            + both(lambda d: _get(d, "data", "success", m, _index(d, "P", p))))
            rows.append([f"mean F {m}", "P=300", anchors.TOYS_F.get(m)]
                        + both(lambda d: _get(d, "data", "f_mean", m, _index(d, "P", 300))))
    elif name == "k-sweep":
        for k in (3, 15):
            rows.append(["RMSE (known)", f"K={k}", None] + both(lambda d: _get(d, "data", "rmse", k)))
            for p in (4, 12, 20):
                rows.append(["F hidden", f"K={k} P={p}", None]
                            + both(lambda d: _get(d, "data", "f_mean", f"K={k}", _index(d, "P", p))))
    elif name == "new-users":
        for n in (100, 500, 1000):
            rows.append(["error P=12 CF-rand'", f"N={n}", anchors.NEW_USERS_ERROR_P12.get(n)]
                        + both(lambda d: _get(d, "data", "error_fixed", n)))
            rows.append(["error P=12 CF-rand (batch)", f"N={n}", anchors.NEW_USERS_ERROR_P12.get(n)]
                        + both(lambda d: _get(d, "data", "error_batch", n)))
    elif name in ("shelving", "shelving-experts"):
        for m in ("CF-rand'", "Baseline-II", "Baseline-III"):
            for o in (1, 4, 8, 10, 12):
                paper = anchors.SHELVING_D.get(m, {}).get(o)
                rows.append([f"d {m}", f"O={o}", paper]
                            + both(lambda d: _get(d, "data", "d_mean", m, _index(d, "O", o))))
        for m in ("CF-rand'", "Baseline-II"):
            for o in (1, 10):
                rows.append([f"F (0/1) {m}", f"O={o}", anchors.SHELVING_F.get(m, {}).get(o)]
                            + both(lambda d: _get(d, "data", "f_mean", m, _index(d, "O", o))))
    elif name.startswith("new-objects") or name == "new-toys":
        paper = {"new-toys": {"f": 0.91, "box": 0.83}}.get(name, {"f": 0.61})
        rows.append(["mean F of E* (objects with predictions)", "", paper["f"]]
                    + both(lambda d: _get(d, "data", "mean", "E*")))
        if name == "new-toys":
            rows.append(["correct box for a new toy", "", paper["box"]]
                        + both(lambda d: _get(d, "data", "box", "correct")))
    elif name == "new-object-users":
        rows.append(["F experts E* (no user rated it)", "0 users", None] + both(lambda d: _step(d, 0, "experts E*")))
        for n in (25, 100, 200, 300):
            rows.append(["F CF (mean of objects)", f"{n} users", None] + both(lambda d: _step(d, n)))
            rows.append(["F mean rating", f"{n} users", None] + both(lambda d: _step(d, n, "mean rating")))
    return rows


def _step(doc, n, method="CF"):
    if not doc:
        return None
    steps = doc["config"].get("steps", [])
    return doc["data"]["overall"][method][steps.index(n)] if n in steps else None


PAPER_TEXT = {
    "k-sweep": "paper: RMSE falls and hidden-rating F falls as K grows (no numbers)",
    "new-object-users": "paper: CF rises steadily with more users who rated the object; the mean stays flat (no numbers)",
}


def _fmt(v) -> str:
    if v is None or (isinstance(v, float) and v != v):
        return ""
    return f"{v:.3f}" if isinstance(v, float) else str(v)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dir", default="bench/results/experiments")
    ap.add_argument("--json", default="bench/results/protocol_tables.json")
    ap.add_argument("--md", default="bench/results/protocol_tables.md")
    args = ap.parse_args()
    from tidyplan.atomic import atomic_write_text

    names = ["groceries", "toys", "k-sweep", "new-users", "shelving", "new-objects-groceries", "new-toys",
             "new-object-users"]
    out, text = {"synthetic": True, "experiments": {}}, []
    for name in names:
        docs = {}
        for protocol in ("paper", "ours"):
            stem = name if name != "new-toys" else "new-objects-toys"
            path = Path(args.dir) / f"{stem}-{protocol}.json"
            if path.exists():
                docs[protocol] = json.loads(path.read_text())
        if not docs:
            continue

        def runs(p):
            d = docs.get(p)
            if not d:
                return "not run"
            c = d["config"]
            if "runs" in c:
                return f"{c['runs']} run{'s' if c['runs'] != 1 else ''} (paper {c.get('paper_runs', '?')})"
            return f"{c.get('users_per_object', '?')} users per object, {c.get('user_columns', '?')} columns"

        rows = rows_for(name, docs)
        out["experiments"][name] = {"runs": {p: runs(p) for p in ("paper", "ours")},
                                    "columns": ["measure", "setting", "paper's figure", "--protocol paper",
                                                "--protocol ours"], "rows": rows}
        text.append(f"**{name}** (synthetic data): --protocol paper: {runs('paper')}; --protocol ours: {runs('ours')}")
        text.append("")
        text.append("| measure | setting | paper's figure | `--protocol paper` | `--protocol ours` |")
        text.append("|---|---|---|---|---|")
        text += [f"| {r[0]} | {r[1]} | {_fmt(r[2])} | {_fmt(r[3])} | {_fmt(r[4])} |" for r in rows]
        if name in PAPER_TEXT:
            text += ["", PAPER_TEXT[name]]
        text.append("")
    md = "\n".join(text) + "\n"
    print(md)
    atomic_write_text(args.json, json.dumps(out, indent=1) + "\n")
    atomic_write_text(args.md, md)
    return 0


if __name__ == "__main__":
    sys.exit(main())
