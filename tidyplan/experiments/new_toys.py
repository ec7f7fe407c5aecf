"""New objects on the toys scenario (paper sec. VI-A): `new_objects.run` with toys as the default."""

from __future__ import annotations


def run(scenario=None, **kwargs):
    """`tidyplan.experiments.new_objects.run` on `scenario`, by default the toys scenario."""
    from tidyplan.experiments.new_objects import run as run_new_objects
    from tidyplan.scenarios import load_scenario

    return run_new_objects(scenario if scenario is not None else load_scenario("toys", kwargs.get("seed", 0)),
                           **kwargs)
