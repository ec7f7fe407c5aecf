"""Shelving (paper sec. VI-B6), ours, with the experts' ratings of unrated pairs added to the training set."""

from __future__ import annotations


def run(scenario=None, *, protocol: str = "paper", **kwargs):
    """`shelving.run` with the training matrix extended by the scenario's experts (R').

    protocol "ours": our shelving protocol (survey + other participants' columns, then R'); protocol
    "paper": the paper's shelving protocol, which trains on R' already (the same as `shelving`).
    """
    from tidyplan.experiments.new_objects import _experts_for
    from tidyplan.experiments.protocol import check_protocol
    from tidyplan.experiments.shelving import run as run_shelving
    from tidyplan.preferences.experts.extend import extend_ratings
    from tidyplan.scenarios import load_scenario

    check_protocol(protocol)
    scenario = scenario if scenario is not None else load_scenario("groceries", kwargs.get("seed", 0))
    experts = _experts_for(scenario.name)

    def extend(ratings):
        return extend_ratings(ratings, experts, new_objects=scenario.objects).ratings

    result = run_shelving(scenario, extend=extend, protocol=protocol, **kwargs)
    return type(result)("shelving-experts", result.config, result.data, result.tables, result.plots,
                        synthetic=result.synthetic)
