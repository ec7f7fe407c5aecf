"""Scenarios as files: write one as a survey CSV plus arrangement YAMLs, or read a user's own."""

from __future__ import annotations

import os
from pathlib import Path

from tidyplan.atomic import atomic_write_text
from tidyplan.errors import InputError
from tidyplan.scenarios import Scenario

SURVEY_FILE = "survey.csv"
ARRANGEMENTS_DIR = "arrangements"


def arrangement_yaml(arrangement: dict[str, list[str]], header: str = "") -> str:
    """YAML text `container: [objects]` with `header` as leading comment lines."""
    import yaml

    lines = [f"# {line}".rstrip() for line in header.splitlines()]
    body = yaml.safe_dump({c: list(objs) for c, objs in arrangement.items()}, sort_keys=False,
                          allow_unicode=True, default_flow_style=False)
    return "\n".join(lines + [body])


def write_scenario(scenario: Scenario, out_dir: str | os.PathLike) -> list[Path]:
    """Write survey.csv, arrangements/participant_NN.yaml and README.txt into `out_dir`; returns the paths."""
    out = Path(out_dir)
    written = []
    survey = out / SURVEY_FILE
    scenario.ratings.to_csv(survey)  # the CSV format has no comment lines; README.txt says "synthetic"
    written.append(survey)
    for n, arrangement in enumerate(scenario.arrangements, start=1):
        path = out / ARRANGEMENTS_DIR / f"participant_{n:02d}.yaml"
        taste = scenario.participant_tastes[n - 1] if scenario.participant_tastes else ""
        header = (f"SYNTHETIC arrangement of simulated participant {n} of the tidyplan '{scenario.name}' "
                  f"scenario (seed {scenario.seed}); not data from the paper."
                  + (f"\ntaste: {taste}" if taste else ""))
        atomic_write_text(path, arrangement_yaml(arrangement, header))
        written.append(path)
    example = "toys" if scenario.name == "toys" else "shelving"
    readme = out / "README.txt"
    atomic_write_text(readme, (
        f"{scenario.description}\n\n"
        f"{SURVEY_FILE}: user,object_a,object_b,rating (0 no, 0.5 maybe, 1 yes); "
        f"{len(scenario.ratings)} ratings.\n"
        f"{ARRANGEMENTS_DIR}/: {len(scenario.arrangements)} arrangements, YAML container -> objects.\n"
        f"Replace either with your own and point tidyplan at them, e.g.\n"
        f"  tidyplan evaluate {example} --ratings {SURVEY_FILE} --arrangements {ARRANGEMENTS_DIR}\n"))
    written.append(readme)
    return written


def scenario_from_files(ratings_csv: str | os.PathLike, arrangements_dir: str | os.PathLike | None = None,
                        name: str = "files") -> Scenario:
    """A Scenario of the user's own survey CSV and arrangement YAMLs (sorted by file name).

    InputError for a missing directory, one without *.yaml/*.yml files, or a bad file (named).
    """
    from tidyplan.preferences import Ratings
    from tidyplan.preferences.ratings import read_arrangement

    ratings = Ratings.from_csv(ratings_csv)
    arrangements = []
    if arrangements_dir is not None:
        folder = Path(arrangements_dir)
        if not folder.is_dir():
            raise InputError("no such directory of arrangement files", path=str(folder))
        files = sorted(p for p in folder.iterdir() if p.suffix in (".yaml", ".yml"))
        if not files:
            raise InputError("no *.yaml arrangement files in this directory", path=str(folder))
        arrangements = [read_arrangement(p) for p in files]
    containers = sorted({c for a in arrangements for c in a})
    objects = sorted(set(ratings.objects) | {o for a in arrangements for objs in a.values() for o in objs})
    return Scenario(name=name, ratings=ratings, objects=objects, arrangements=arrangements, synthetic=False,
                    description=f"user-supplied ratings {ratings_csv}"
                                + (f" and arrangements {arrangements_dir}" if arrangements_dir else ""),
                    containers=containers)
