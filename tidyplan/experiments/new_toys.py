"""New objects on the toys scenario (paper sec. VI-A): `new_objects.run` with toys as the default."""

from __future__ import annotations


def participant_columns(scenario):
    """The participants' full columns (1 same box, 0 different boxes) as a Ratings matrix: what the
    paper's new-toy experiment used, in place of the bootstrapped 325 x 750 matrix."""
    from tidyplan.preferences import Ratings
    from tidyplan.preferences.ratings import probes_from_arrangement

    return Ratings.from_records((f"participant_{n + 1:02d}", a, b, v)
                                for n, arrangement in enumerate(scenario.arrangements)
                                for (a, b), v in probes_from_arrangement(arrangement).items())


def run(scenario=None, *, protocol: str = "paper", **kwargs):
    """`tidyplan.experiments.new_objects.run` on `scenario`, by default the toys scenario.

    protocol "paper": on the 15 participants' full columns (every pair rated), as the paper did;
    protocol "ours": on the scenario's bootstrapped matrix (sparse columns, 750 users).
    """
    from dataclasses import replace

    from tidyplan.experiments.new_objects import run as run_new_objects
    from tidyplan.experiments.protocol import check_protocol
    from tidyplan.scenarios import load_scenario

    check_protocol(protocol)
    scenario = scenario if scenario is not None else load_scenario("toys", kwargs.get("seed", 0))
    if protocol == "paper" and scenario.arrangements:
        scenario = replace(scenario, ratings=participant_columns(scenario))
    return run_new_objects(scenario, protocol=protocol, **kwargs)
