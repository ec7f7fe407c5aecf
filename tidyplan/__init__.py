"""tidyplan: predict how a person organises things, plan the tidy-up in PDDL, and execute it.

The curated API (each function loads its stage when called):

- `tidyplan.fit(ratings)` → a fitted `PreferenceModel` (the paper's biased matrix factorisation)
- `tidyplan.predict(model, probes, pairs)` → a new user's pair ratings from her probes
- `tidyplan.probe(model, ...)` → the most informative pairs to ask a new user (k-means probing)
- `tidyplan.place(arrangement, objects, model=...)` → each object's container, with scores and method
- `tidyplan.plan(scene, assignment)` → a validated plan (also from a unified-planning Problem)
- `tidyplan.run_episode(...)` → one simulated tidy-up episode, scored, with its HTML report
- `tidyplan.report(dirs)` → the index page across episodes

Planners and experts from outside: `tidyplan.planning.register_planner`, entry point groups
`tidyplan.planners` and `tidyplan.experts` (`tidyplan.plugins`).
"""

__version__ = "0.1.0"

from tidyplan.api import fit, load_model, place, plan, predict, probe, report, run_episode  # noqa: E402

__all__ = ["__version__", "fit", "load_model", "place", "plan", "predict", "probe", "report", "run_episode"]
