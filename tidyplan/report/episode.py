"""The HTML page of one episode, built from its report.json and the images beside it."""

from __future__ import annotations

import base64
import json
from dataclasses import dataclass
from pathlib import Path

from tidyplan.atomic import atomic_write_text
from tidyplan.errors import InputError
from tidyplan.inputs import read_text
from tidyplan.report.templates import environment

STAGE_NAMES = {
    "model": "preference model (fit or load)", "world": "build the world", "images_before": "render 'before'",
    "perceive": "perceive (cameras, markers)", "predict_assign": "predict and assign", "plan": "plan (first)",
    "execute": "execute (with re-plans)", "images_after": "render 'after'",
}


@dataclass(frozen=True)
class ObjectRow:
    """One table object's story: where it was meant to go, where the participant keeps it, where it ended."""

    name: str
    assigned: str | None
    participant: str | None
    final: str | None
    source: str | None
    confidence: float | None
    failures: tuple[str, ...]
    placed: bool = True  # the episode counts it placed (in its place and, checked, standing as meant)

    @property
    def status(self) -> str:
        """'ok' (ended where the participant keeps it), 'differs' (placed as planned, another shelf than
        the participant's), or 'failed' (not where the plan put it, or there but fallen over)."""
        if self.final != self.assigned or not self.placed:
            return "failed"
        return "ok" if self.final == self.participant else "differs"


def read_report(directory: str | Path) -> dict:
    """The parsed report.json of an episode directory; InputError naming the file if absent or malformed."""
    path = Path(directory) / "report.json"
    if not path.is_file():
        raise InputError("no report.json here (not an episode directory written by `tidyplan episode --out`)",
                         path=str(path))
    try:
        doc = json.loads(read_text(path, what="episode report"))  # the input boundary: bounded, UTF-8
    except json.JSONDecodeError as exc:
        raise InputError(f"not valid JSON: {exc.msg}", path=str(path), line=exc.lineno) from None
    except RecursionError:
        raise InputError("JSON nested too deeply", path=str(path)) from None
    if not isinstance(doc, dict) or "scores" not in doc or "execution" not in doc:
        raise InputError("not an episode report (it has no 'scores' and 'execution')", path=str(path))
    return doc


def _data_uri(path: Path) -> str | None:
    if not path.is_file():
        return None
    return "data:image/png;base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def _object_detail(doc: dict, name: str) -> tuple[str | None, float | None]:
    """The assignment's source and confidence for `name`, wherever the report keeps them (an assignment
    entry that is a dict, an `assignment_detail` table, or the per-object scores); (None, None) if absent."""
    for table in (doc.get("assignment_detail"), doc.get("assignment"), doc.get("scores", {}).get("per_object")):
        entry = (table or {}).get(name) if isinstance(table, dict) else None
        if isinstance(entry, dict) and ("source" in entry or "confidence" in entry):
            conf = entry.get("confidence")
            return entry.get("source"), (float(conf) if isinstance(conf, (int, float)) else None)
    return None, None


def _assigned(doc: dict, name: str) -> str | None:
    value = doc.get("assignment", {}).get(name)
    if isinstance(value, dict):
        value = value.get("container") or value.get("shelf")
    return value


def object_rows(doc: dict) -> list[ObjectRow]:
    """One ObjectRow per table object, failures being the reasons of its failed steps."""
    per_object = doc.get("scores", {}).get("per_object", {})
    failures: dict[str, list[str]] = {}
    for step in doc["execution"].get("steps", []):
        if not step.get("ok", True):
            for arg in step.get("args", []):
                if arg in per_object:
                    failures.setdefault(arg, []).append(f"{step['action']}: {step.get('reason', '')}")
    rows = []
    for name in doc.get("table_objects", list(per_object)):
        row = per_object.get(name, {})
        source, confidence = _object_detail(doc, name)
        rows.append(ObjectRow(name, row.get("assigned", _assigned(doc, name)),
                              row.get("participant", doc.get("participant", {}).get(name)),
                              row.get("final", doc.get("final", {}).get(name)), source, confidence,
                              tuple(failures.get(name, ())), row.get("status", "placed") == "placed"))
    return rows


def plan_attempts(execution: dict) -> list[dict]:
    """Each plan tried (the first, then every re-plan) with its executed steps and why it ended."""
    plans = execution.get("plans", [])
    steps = execution.get("steps", [])
    attempts = []
    for i, plan in enumerate(plans):
        executed = [s for s in steps if s.get("attempt", 0) == i]
        failed = next((s for s in executed if not s.get("ok", True)), None)
        attempts.append({
            "index": i, "planned": [f"{a} {' '.join(args)}" for a, args in plan], "steps": executed,
            "seconds": round(sum(s.get("seconds", 0.0) for s in executed), 3),
            "why_replanned": (f"{failed['action']} {' '.join(failed['args'])} failed: {failed.get('reason', '')}"
                              if failed is not None and i + 1 < len(plans) else None),
        })
    # Steps of attempts beyond the listed plans (a give-up after the last re-plan) stay visible.
    extra = [s for s in steps if s.get("attempt", 0) >= len(plans)]
    if extra:
        attempts.append({"index": len(plans), "planned": [], "steps": extra, "why_replanned": None,
                         "seconds": round(sum(s.get("seconds", 0.0) for s in extra), 3)})
    return attempts


def _view(directory: Path, entry, rows: list[ObjectRow]) -> dict | None:
    """A labelled render: the image as a data URI and one marker per object that the camera sees."""
    if isinstance(entry, str):
        entry = {"image": entry}
    if not isinstance(entry, dict):
        return None
    uri = _data_uri(directory / str(entry.get("image", "")))
    if uri is None:
        return None
    status = {r.name: r.status for r in rows}
    labels = []
    for name, uv in sorted((entry.get("labels") or {}).items()):
        if not (isinstance(uv, (list, tuple)) and len(uv) >= 2):
            continue
        labels.append({"name": name, "u": float(uv[0]), "v": float(uv[1]),
                       "cls": ("moved " + status[name]) if name in status else "still"})
    return {"uri": uri, "width": entry.get("width", 800), "height": entry.get("height", 600),
            "labels": labels, "title": entry.get("title", "")}


def episode_context(directory: str | Path, doc: dict | None = None) -> dict:
    """Everything the episode template shows, from the directory's report.json and images."""
    directory = Path(directory)
    doc = read_report(directory) if doc is None else doc
    rows = object_rows(doc)
    files = doc.get("files", {})
    renders = doc.get("renders", {})
    # renders: {"before": {view: entry}, "after": ...}; an entry alone (or files' strip PNG) is one view.
    stages = {}
    for key in ("before", "after"):
        entry = renders.get(key) or files.get(key)
        if isinstance(entry, str) or (isinstance(entry, dict) and "image" in entry):
            entry = {"room": entry}
        stages[key] = entry if isinstance(entry, dict) else {}
    views = []
    for name in dict.fromkeys(list(stages["before"]) + list(stages["after"])):
        pair = {k: _view(directory, stages[k].get(name), rows) for k in ("before", "after")}
        if pair["before"] or pair["after"]:
            views.append({"name": name, **pair})
    cameras = []
    for cam in doc.get("camera_views", []):
        uri = _data_uri(directory / cam.get("image", ""))
        if uri is not None:
            cameras.append({**cam, "uri": uri})
    timings = {k: v for k, v in doc.get("timings_s", {}).items() if k != "total"}
    longest = max(timings.values(), default=0.0) or 1.0
    scores = doc["scores"]
    return {
        "doc": doc, "rows": rows, "views": views, "cameras": cameras, "attempts": plan_attempts(doc["execution"]),
        "timings": [{"stage": k, "label": STAGE_NAMES.get(k, k), "seconds": v, "share": v / longest}
                    for k, v in timings.items()],
        "total": doc.get("timings_s", {}).get("total"), "scores": scores, "execution": doc["execution"],
        "config": doc.get("config", {}), "ok": bool(doc["execution"].get("ok")),
        "has_source": any(r.source is not None for r in rows),
        "has_confidence": any(r.confidence is not None for r in rows),
        "files": {k: v for k, v in files.items() if (directory / str(v)).is_file()},
        "video": files.get("video") if (directory / str(files.get("video", ""))).is_file() else None,
        "title": (f"episode: room {doc['config']['scene_path']}" if doc.get("config", {}).get("scene_path") else
                  f"episode: {doc.get('config', {}).get('scenario', '?')} participant "
                  f"{doc.get('config', {}).get('user', '?')}, seed {doc.get('config', {}).get('seed', '?')}"),
    }


def write_episode_report(directory: str | Path) -> Path:
    """Write report.html beside the directory's report.json (images embedded); returns its path.
    Raises InputError if report.json is missing or malformed."""
    directory = Path(directory)
    html = environment().get_template("episode.html.j2").render(**episode_context(directory))
    out = directory / "report.html"
    atomic_write_text(out, html)
    return out
