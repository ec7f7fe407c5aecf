"""Shelving (paper sec. VI-B6) trained on R': the survey extended by the experts' ratings of unrated pairs."""

from __future__ import annotations


def run(scenario=None, **kwargs):
    """`shelving.run` with the training matrix extended by the scenario's experts (R', as the paper)."""
    from tidyplan.experiments.new_objects import _experts_for
    from tidyplan.experiments.shelving import run as run_shelving
    from tidyplan.preferences.experts.extend import extend_ratings
    from tidyplan.scenarios import load_scenario

    scenario = scenario if scenario is not None else load_scenario("groceries", kwargs.get("seed", 0))
    experts = _experts_for(scenario.name)

    def extend(ratings):
        return extend_ratings(ratings, experts, new_objects=scenario.objects).ratings

    result = run_shelving(scenario, extend=extend, **kwargs)
    return type(result)("shelving-experts", result.config, result.data, result.tables, result.plots,
                        synthetic=result.synthetic)
