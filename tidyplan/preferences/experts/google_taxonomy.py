"""Load a store category tree in the Google Product Taxonomy format (`ID - A > B > C` lines)."""

from __future__ import annotations

import re
from pathlib import Path

from tidyplan.errors import InputError
from tidyplan.inputs import read_text
from tidyplan.naming import check_printable
from tidyplan.preferences.experts.hierarchy import Hierarchy

_LINE = re.compile(r"^\s*(?:(\d+)\s+-\s+)?(.+?)\s*$")


def load_google_taxonomy(path: str | Path, name: str | None = None) -> Hierarchy:
    """A hierarchy from a taxonomy file, with or without IDs; `#` lines are comments.

    Nodes are identified by their full path (the same label may occur under different parents);
    their label is the last segment. All top categories hang below one root named after the file.
    A path whose parent path was never listed gets the missing ancestors created. Raises InputError
    naming the line for a malformed line.
    """
    path = Path(path)
    lines = read_text(path, what="taxonomy").splitlines()
    name = name or path.stem
    labels = [name]
    parents: list[list[int]] = [[]]
    by_path: dict[tuple[str, ...], int] = {(): 0}
    for lineno, raw in enumerate(lines, start=1):
        if not raw.strip() or raw.lstrip().startswith("#"):
            continue
        m = _LINE.match(raw)
        segments = tuple(s.strip() for s in m.group(2).split(">")) if m else ()
        if not segments or any(not s for s in segments):
            raise InputError(f"expected 'ID - A > B > C', got {raw.strip()!r}", path=str(path), line=lineno)
        try:
            for segment in segments:
                check_printable(segment, what="category")
        except InputError as exc:
            raise InputError(str(exc), path=str(path), line=lineno) from None
        for depth in range(1, len(segments) + 1):
            key = segments[:depth]
            if key not in by_path:
                by_path[key] = len(labels)
                labels.append(segments[depth - 1])
                parents.append([by_path[key[:-1]]])
    if len(labels) == 1:
        raise InputError("no categories (expected lines 'ID - A > B > C')", path=str(path))
    # Store categories often pack alternatives into one label ("Cooking & Baking Ingredients",
    # "Candy & Chocolate"): each alternative becomes a synonym, so "chocolate" finds that node.
    synonyms: dict[int, list[str]] = {}
    for i, label in enumerate(labels):
        parts = [p.strip() for p in re.split(r"\s*(?:&|,| and )\s*", label) if p.strip()]
        if len(parts) > 1:
            synonyms[i] = parts
    return Hierarchy.build(name, labels, parents, synonyms, source=str(path))
