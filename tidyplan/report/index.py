"""The index page across many episodes: success rates, d and time, with plots, linking each report."""

from __future__ import annotations

import base64
import io
import os
from pathlib import Path

from tidyplan.atomic import atomic_write_text
from tidyplan.errors import InputError
from tidyplan.report.episode import read_report, write_episode_report
from tidyplan.report.templates import environment


def _plot(draw) -> str:
    """A matplotlib figure drawn by `draw(ax)`, as a PNG data URI."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.2, 3.2), dpi=100)
    draw(ax)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def episode_summary(directory: Path, out_dir: Path) -> dict:
    """One row of the index: the episode's scores, its time and a link (relative to the index) to its page."""
    doc = read_report(directory)
    s, ex, cfg = doc["scores"], doc["execution"], doc.get("config", {})
    n = s.get("n", 0) or 0
    return {"dir": str(directory), "link": os.path.relpath(directory / "report.html", out_dir),
            "scenario": cfg.get("scenario"), "user": cfg.get("user"), "seed": cfg.get("seed"),
            "planner": cfg.get("planner"), "n": n, "ok": bool(ex.get("ok")), "achieved": s.get("achieved", 0),
            # an own-room episode has no participant: its shelf count and d are null
            "on_shelf": s.get("on_participant_shelf"), "d": None if s.get("d") is None else float(s["d"]),
            "replans": ex.get("replans", 0), "seconds": float(doc.get("timings_s", {}).get("total", 0.0)),
            "reason": ex.get("reason", ""), "synthetic": bool(doc.get("synthetic"))}


def index_context(directories, out_dir: Path) -> dict:
    """The rows, totals and plots of the index page (each episode's report.html is (re)written first)."""
    rows = []
    for d in directories:
        d = Path(d)
        write_episode_report(d)
        rows.append(episode_summary(d, out_dir))
    if not rows:
        raise InputError("no episode directories given")
    n_obj = sum(r["n"] for r in rows) or 1
    scored = [r for r in rows if r["d"] is not None]  # episodes with a participant to compare with
    n_scored = sum(r["n"] for r in scored) or 1
    totals = {"episodes": len(rows), "succeeded": sum(r["ok"] for r in rows),
              "success_rate": sum(r["ok"] for r in rows) / len(rows),
              "placed_rate": sum(r["achieved"] for r in rows) / n_obj,
              "shelf_rate": sum(r["on_shelf"] or 0 for r in scored) / n_scored if scored else None,
              "mean_d": sum(r["d"] for r in scored) / len(scored) if scored else None,
              "mean_seconds": sum(r["seconds"] for r in rows) / len(rows),
              "replans": sum(r["replans"] for r in rows)}
    labels = [f"u{r['user']} s{r['seed']}" for r in rows]
    colours = ["#2a9d4b" if r["ok"] else "#d33" for r in rows]

    def d_plot(ax):
        ax.bar(range(len(rows)), [r["d"] or 0.0 for r in rows], color=colours)
        ax.set_xticks(range(len(rows)), labels, rotation=60, fontsize=7)
        ax.set_ylabel("d (moves per object)")
        ax.set_title("distance to the participant's arrangement (green: succeeded)")

    def time_plot(ax):
        ax.bar(range(len(rows)), [r["seconds"] for r in rows], color=colours)
        ax.set_xticks(range(len(rows)), labels, rotation=60, fontsize=7)
        ax.set_ylabel("seconds")
        ax.set_title("episode time")

    def rate_plot(ax):
        names = ["episodes succeeded", "objects placed as planned", "objects on participant's shelf"]
        vals = [totals["success_rate"], totals["placed_rate"], totals["shelf_rate"] or 0.0]
        ax.barh(names, vals, color=["#5b8def", "#2a9d4b", "#e08a00"])
        ax.set_xlim(0, 1)
        for i, v in enumerate(vals):
            ax.text(min(v + 0.02, 0.9), i, f"{100 * v:.0f}%", va="center")
        ax.set_title("rates")

    plots = {"rates": _plot(rate_plot), "d": _plot(d_plot), "time": _plot(time_plot)}
    return {"rows": rows, "totals": totals, "plots": plots, "synthetic": any(r["synthetic"] for r in rows)}


def write_index(directories, out: str | Path) -> Path:
    """Write the index page `out` over the episode directories (and each one's report.html); returns
    `out`. Raises InputError naming a directory without a readable report.json."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    context = index_context(directories, out.parent.resolve() if out.parent != Path("") else Path.cwd())
    atomic_write_text(out, environment().get_template("index.html.j2").render(**context))
    return out
