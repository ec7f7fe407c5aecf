"""A real package: the built wheel, installed into a fresh venv outside the source tree, plans (and, in the
slow suite, runs an episode) with the simulator as tidyplan.sim and the domains as package data."""

import os
import subprocess
import sys
import sysconfig
import venv
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(venv python, a working folder outside the source tree) with only the wheel of tidyplan installed;
    its dependencies are this environment's own packages (a path, not an install: nothing is fetched)."""
    base = tmp_path_factory.mktemp("wheel")
    built = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
                            "-w", str(base / "dist"), str(ROOT)], capture_output=True, text=True, timeout=600)
    assert built.returncode == 0, built.stderr[-3000:]
    wheel = next((base / "dist").glob("tidyplan-*.whl"))
    env_dir = base / "venv"
    venv.create(env_dir, with_pip=False)
    py = env_dir / "bin" / "python"
    site = Path(subprocess.check_output([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                                        text=True).strip())
    # The dependencies: this environment's site-packages as a plain path (its .pth files, among them the
    # editable install of the source tree, are not read from there).
    (site / "deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    inst = subprocess.run([sys.executable, "-m", "pip", "--python", str(py), "install", "--no-deps", "-q", str(wheel)],
                          capture_output=True, text=True, timeout=600)
    assert inst.returncode == 0, inst.stderr[-3000:]
    work = base / "work"
    work.mkdir()
    return py, work, wheel


def _run(py, work, *args, timeout=600):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    return subprocess.run([str(py), "-m", "tidyplan", *args], cwd=work, env=env, capture_output=True, text=True,
                          timeout=timeout)


def test_the_wheel_holds_the_simulator_and_the_domains_under_tidyplan(installed):
    _, _, wheel = installed
    names = zipfile.ZipFile(wheel).namelist()
    tops = {n.split("/")[0] for n in names}
    assert tops == {"tidyplan", wheel.name.split("-")[0] + "-" + wheel.name.split("-")[1] + ".dist-info"}
    for needed in ("tidyplan/sim/world.py", "tidyplan/sim/assets/catalog.yaml", "tidyplan/domains/tidy.pddl",
                   "tidyplan/report/templates/episode.html.j2", "tidyplan/sim/scenes/groceries.yaml"):
        assert needed in names, needed


def test_the_installed_wheel_plans_outside_the_source_tree(installed):
    py, work, _ = installed
    where = subprocess.run([str(py), "-c", "import tidyplan, tidyplan.sim.world; print(tidyplan.__file__); "
                            "import importlib.util; print(importlib.util.find_spec('sim'))"],
                           cwd=work, capture_output=True, text=True, timeout=120)
    assert where.returncode == 0, where.stderr
    path, sim_spec = where.stdout.split()
    assert not Path(path).is_relative_to(ROOT) and sim_spec == "None"  # no top-level `sim` module
    (work / "scene.yaml").write_text("robot: table\nlocations: [table, shelf_1, shelf_2]\n"
                                     "objects:\n  coffee: table\n  olive oil: shelf_1\n")
    (work / "assign.yaml").write_text("coffee: shelf_2\nolive oil: shelf_2\n")
    made = _run(py, work, "problem", "--scene", "scene.yaml", "--assignment", "assign.yaml", "-o", "p.pddl")
    assert made.returncode == 0, made.stderr
    planned = _run(py, work, "plan", "tidy", "p.pddl", "--json")
    assert planned.returncode == 0, planned.stderr
    assert '"validated": true' in planned.stdout


@pytest.mark.slow
def test_the_installed_wheel_runs_an_episode(installed):
    py, work, _ = installed
    done = _run(py, work, "episode", "--objects", "2", "--out", "run", "--cache", "cache")
    assert done.returncode == 0, done.stderr[-3000:]
    assert done.stdout.startswith("episode OK") and (work / "run" / "report.html").is_file()


def test_nothing_imports_a_top_level_sim_module():
    """From the source tree `sim` would still import (the folder is there); installed, only tidyplan.sim is."""
    import ast

    offenders = []
    for folder in ("tidyplan", "tests", "bench", "sim"):
        for path in sorted((ROOT / folder).rglob("*.py")):
            for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
                names = ([a.name for a in node.names] if isinstance(node, ast.Import)
                         else [node.module] if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module
                         else [])
                offenders += [f"{path.relative_to(ROOT)}:{node.lineno}" for n in names if n == "sim" or n.startswith("sim.")]
    assert offenders == []
