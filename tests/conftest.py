"""Fixtures shared across test modules (fitted once per session), and the property tests' profile."""

import os

import pytest
from hypothesis import settings

# The property tests draw the same examples on every run, so that a clean clone's `make test` (CI) does
# not turn red by the luck of a draw and a failure reproduces; TIDYPLAN_HYPOTHESIS=explore draws afresh
# each run, for hunting new failures (then add the one found as an @example).
settings.register_profile("repeatable", derandomize=True)
settings.register_profile("explore", derandomize=False)
settings.load_profile(os.environ.get("TIDYPLAN_HYPOTHESIS", "repeatable"))


@pytest.fixture(scope="session")
def fitted_files(tmp_path_factory):
    """The preference verbs' survey (test_preferences_grouping.crowd), its fitted model and an arrangement:
    (folder, survey.csv, model.json, arrangement.yaml)."""
    from test_preferences_grouping import crowd
    from tidyplan.cli import main

    root = tmp_path_factory.mktemp("fitted")
    survey = root / "survey.csv"
    crowd().to_csv(survey)
    model = root / "model.json"
    assert main(["fit", str(survey), "-o", str(model)]) == 0
    arr = root / "arr.yaml"
    arr.write_text("shelf_1: [salt, pepper]\nshelf_2: [pasta, rice]\nshelf_3: [tea, sugar]\nshelf_4: []\n")
    return root, survey, model, arr
