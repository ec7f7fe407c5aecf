"""Every reader of an input file, by name, as path -> result (for the hostile-input tests and bench)."""

from __future__ import annotations

import signal
from contextlib import contextmanager
from pathlib import Path

HANG_GUARD = 60  # seconds; a reader still busy then is hung (a hang guard on a shared machine, not a speed goal)


@contextmanager
def no_hang(seconds: int = HANG_GUARD):
    """Fail the test (AssertionError) if the block is still running after `seconds`."""
    def fail(signum, frame):
        raise AssertionError(f"still running after {seconds} s: a hang")

    old = signal.signal(signal.SIGALRM, fail)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


def _survey(path):
    from tidyplan.preferences import Ratings

    return Ratings.from_csv(path)


def _pairs(path):
    from tidyplan.preferences import read_pairs_csv

    return read_pairs_csv(path)


def _arrangement(path):
    from tidyplan.preferences.ratings import read_arrangement

    return read_arrangement(path)


def _scene(path):
    from tidyplan.planning import Scene

    return Scene.load(path)


def _assignment(path):
    from tidyplan.planning import load_assignment

    return load_assignment(path)


def _simscene(path):
    from tidyplan.execution.files import load_scene

    return load_scene(path)


def _catalog(path):
    from tidyplan.execution.files import load_catalog

    return load_catalog(path)


def _hierarchy(path):
    from tidyplan.preferences.experts.yaml_tree import load_yaml_hierarchy

    return load_yaml_hierarchy(path)


def _taxonomy(path):
    from tidyplan.preferences.experts.google_taxonomy import load_google_taxonomy

    return load_google_taxonomy(path)


def _model(path):
    from tidyplan.preferences import PreferenceModel

    return PreferenceModel.load(path)


def _pddl(path):
    from tidyplan.planning import read_problem

    return read_problem("tidy", path)


def _answers(path):
    from tidyplan.cli.probe import read_answers

    return read_answers(str(path))


def _prior(path):
    from tidyplan.preferences.experts.choice import Prior

    return Prior.load(path)


def _votes(path):
    from tidyplan.scenarios.housekeep import read_votes

    return read_votes(path)


def _homes(path):
    from tidyplan.scenarios.homes import read_homes

    return read_homes(path)


READERS = {
    "survey": _survey, "pairs": _pairs, "arrangement": _arrangement, "scene": _scene,
    "assignment": _assignment, "simscene": _simscene, "catalog": _catalog, "hierarchy": _hierarchy,
    "taxonomy": _taxonomy, "model": _model, "tuned_model": _model, "pddl": _pddl, "answers": _answers, "prior": _prior, "votes": _votes,
    "homes": _homes,
}

HOSTILE = Path(__file__).parent / "hostile"


def hostile_cases() -> list[tuple[str, str, str]]:
    """(file, reader, expected) rows of tests/hostile/cases.tsv."""
    rows = []
    for line in (HOSTILE / "cases.tsv").read_text(encoding="utf-8").splitlines():
        if line and not line.startswith("#"):
            name, reader, expected = line.split("\t")
            rows.append((name, reader, expected))
    return rows
