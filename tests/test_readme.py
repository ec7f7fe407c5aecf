"""The README's Python examples run as written: every ```python block, in order, in a scratch folder.

A block fenced as ```python file=NAME.py is written to that file (later blocks and commands import it)
and run too; the others run in one shared namespace, from the repository's root folder."""

import os
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FENCE = re.compile(r"^( *)```python([^\n]*)\n(.*?)^\1```", re.S | re.M)


def readme_blocks():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    out = []
    for m in FENCE.finditer(text):
        indent, info, body = m.group(1), m.group(2), m.group(3)
        body = "\n".join(line[len(indent):] for line in body.splitlines())
        name = re.search(r"file=(\S+)", info)
        out.append((name.group(1) if name else None, body, text[:m.start()].count("\n") + 1))
    return out


def test_the_readme_has_python_examples():
    assert len(readme_blocks()) >= 4


@pytest.mark.parametrize("index", range(len(readme_blocks())))
def test_readme_example(index, tmp_path, monkeypatch):
    blocks = readme_blocks()
    monkeypatch.chdir(ROOT)  # examples name the repository's files (domains/, problems/)
    monkeypatch.syspath_prepend(str(tmp_path))
    for name, body, _ in blocks:  # every file block is there for the block under test
        if name:
            (tmp_path / name).write_text(body, encoding="utf-8")
    name, body, line = blocks[index]
    for mod in [m for m in sys.modules if m in {Path(n).stem for n, _, _ in blocks if n}]:
        del sys.modules[mod]
    from tidyplan.planning.planners import PLANNERS
    before = dict(PLANNERS)
    try:
        exec(compile(body, f"README.md:{line}", "exec"), {"__name__": f"readme_{index}"})
    finally:
        PLANNERS.clear()
        PLANNERS.update(before)


LINK = re.compile(r"\]\(([^)\s#]+)(?:#[^)]*)?\)")


@pytest.mark.parametrize("doc", ["README.md", *sorted(p.relative_to(ROOT).as_posix() for p in (ROOT / "docs").glob("*.md"))])
def test_the_docs_links_and_images_point_at_files_that_exist(doc):
    path = ROOT / doc
    targets = [t for t in LINK.findall(path.read_text(encoding="utf-8")) if "://" not in t]
    missing = [t for t in targets if not (path.parent / t).exists()]
    assert not missing, f"{doc} links to missing files: {missing}"
    if doc == "README.md":
        assert "docs/placement.md" in targets  # the placement record the README summarises
