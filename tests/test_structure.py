"""The one-way structure: sim/ (the world and the robot's body) imports nothing of tidyplan (the brain)."""

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def tidyplan_imports(path: Path, root: Path = ROOT) -> list[str]:
    """Every `import tidyplan...` / `from tidyplan... import` in `path`, as 'file:line: module'."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), filename=str(path))):
        if isinstance(node, ast.Import):
            modules = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            modules = [node.module]
        else:
            continue
        found += [f"{path.relative_to(root)}:{node.lineno}: {m}" for m in modules
                  if m == "tidyplan" or m.startswith("tidyplan.")]
    return found


def test_sim_imports_nothing_of_tidyplan():
    files = sorted((ROOT / "sim").rglob("*.py"))
    assert len(files) >= 10  # the scan sees the whole package, not an empty folder
    offenders = [hit for f in files for hit in tidyplan_imports(f)]
    assert offenders == []


def test_the_scan_finds_an_import_of_tidyplan(tmp_path):
    probe = tmp_path / "probe.py"
    probe.write_text("import os, tidyplan\ndef f():\n    from tidyplan.perception import perceive\n"
                     "    from .tidyplan import x\n", encoding="utf-8")
    assert tidyplan_imports(probe, tmp_path) == ["probe.py:1: tidyplan", "probe.py:3: tidyplan.perception"]
