"""The curated top-level API: fit a crowd's preferences, place a person's things, plan, run an episode.

Each function imports its stage when called, so `import tidyplan` stays light (and needs no pybullet).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Iterable, Mapping


def fit(ratings, *, k: int = 3, reg: float = 0.01, seed: int = 0, **kwargs):
    """Fit the paper's biased matrix factorisation to `ratings` (a `tidyplan.preferences.Ratings`, or the
    path of a survey CSV with rows object_a,object_b,user,rating); returns the fitted
    `tidyplan.preferences.PreferenceModel` (save it with `.save(path)`). Raises InputError for a bad file.

    >>> model = tidyplan.fit("survey.csv", k=3)            # doctest: +SKIP
    """
    from tidyplan.preferences import PreferenceModel, Ratings

    if isinstance(ratings, (str, os.PathLike)):
        ratings = Ratings.from_csv(ratings)
    return PreferenceModel(k=k, reg=reg, seed=seed, **kwargs).fit(ratings)


def load_model(path: str | os.PathLike):
    """A `PreferenceModel` saved by `tidyplan fit` or `model.save()` (a `TunedPreferenceModel` for a file
    written by `tidyplan fit --tuned`); InputError if the file is not one."""
    from tidyplan.preferences import PreferenceModel

    return PreferenceModel.load(path)


def predict(model, probes: Mapping[tuple[str, str], float], pairs: Iterable[tuple[str, str]]) -> dict:
    """A new user's predicted ratings {pair: rating in [0, 1]} of `pairs`, from her `probes`
    ({(a, b): 0 / 0.5 / 1}); the model's pair factors stay fixed (the paper's new-user equation).
    Probes on pairs nobody rated are ignored; InputError if none is left."""
    from tidyplan.errors import InputError

    if isinstance(model, (str, os.PathLike)):
        model = load_model(model)
    known, _ = model.split_known(dict(probes))
    if not known:
        raise InputError("none of the probes is on a pair the model knows")
    pairs = [tuple(p) for p in pairs]
    return {p: float(v) for p, v in zip(pairs, model.predict_new_user(known, pairs))}


def probe(model, n_probes: int = 10, objects: Iterable[str] | None = None, *, strategy: str = "active",
          seed: int = 0) -> list[tuple[str, str]]:
    """The `n_probes` pairs to ask a new user about, among `objects` (default: every object the model
    knows): the paper's k-means over the pair factors ("active") or uniformly at random ("random").
    Answer them and pass {pair: rating} to `predict`."""
    from tidyplan.errors import InputError
    from tidyplan.preferences.probing import PROBING

    if isinstance(model, (str, os.PathLike)):
        model = load_model(model)
    if strategy not in PROBING:
        raise InputError(f"unknown probing strategy {strategy!r} (known: {', '.join(PROBING)})")
    wanted = set(objects) if objects is not None else None
    candidates = [p for p in model.pairs_ if wanted is None or (p[0] in wanted and p[1] in wanted)]
    return PROBING[strategy](model, n_probes, candidates, seed=seed)


def place(arrangement: Mapping[str, list[str]] | str | os.PathLike, objects: Iterable[str], *, model=None,
          experts: Iterable[str] | str = ("household",)):
    """Put `objects` into the containers of `arrangement` ({container: [objects]} or an arrangement
    YAML file), which stay as they are: by the collaborative `model` (a PreferenceModel or its file)
    where it knows the objects, by the hierarchy `experts` (sets, names or yaml:PATH) where not.
    Returns a `tidyplan.preferences.experts.Placement`: `.assignment` {object: container or None},
    `.scores` per container and `.how` each object was decided."""
    from tidyplan.preferences import read_arrangement
    from tidyplan.preferences.experts.placement import place_objects
    from tidyplan.preferences.experts.registry import resolve_voters

    if isinstance(arrangement, (str, os.PathLike)):
        arrangement = read_arrangement(arrangement)
    if isinstance(model, (str, os.PathLike)):
        model = load_model(model)
    resolved, voters = resolve_voters([experts] if isinstance(experts, str) else list(experts))
    return place_objects({c: list(v) for c, v in arrangement.items()}, list(objects), resolved, model,
                         container_voters=voters)


def plan(scene, assignment: Mapping[str, str] | None = None, *, planner: str = "fd", timeout: float | None = 60.0,
         domain: str | Path = "tidy", params: Mapping[str, str] | None = None):
    """A validated `tidyplan.planning.Plan` that tidies `scene` (a `tidyplan.planning.Scene` or a SCENE.yaml
    path) into `assignment` ({object: container}), with the named `planner`. `scene` may instead be a
    unified-planning Problem or a `TidyProblem` (then no assignment); `Plan.to_up()` gives
    unified-planning's plan. Raises the planning errors (UnsolvableError, PlannerTimeoutError, ...)."""
    from tidyplan.planning import Scene, TidyProblem, build_problem, solve

    if isinstance(scene, (str, os.PathLike)):
        scene = Scene.load(scene)
    if isinstance(scene, Scene):
        if assignment is None:
            raise TypeError("plan(scene, assignment): give the assignment {object: container}")
        problem = build_problem(scene, dict(assignment), domain=domain)
    else:
        if assignment is not None and not isinstance(scene, TidyProblem):
            raise TypeError("plan(problem): a planning problem carries its own goals; give no assignment")
        problem = scene
    return solve(problem, planner=planner, timeout=timeout, params=params)


def run_episode(config=None, out: str | Path | None = None, **options):
    """Run one simulated tidy-up episode (needs pybullet) and return its `tidyplan.episode.EpisodeResult`;
    `config` is an `EpisodeConfig`, or give its fields as keywords (scenario="groceries", user=3, seed=1,
    n_table=5, planner="fd", video="run.mp4", ...). With `out`, report.json, report.html, PDDL, plan
    and images are written there. Raises EpisodeError when a stage cannot run; a failed action is
    not an error (see `result.execution`)."""
    from tidyplan.episode import EpisodeConfig
    from tidyplan.episode import run_episode as _run

    if config is None:
        config = EpisodeConfig(**options)
    elif options:
        raise TypeError("give an EpisodeConfig or keyword options, not both")
    return _run(config, out=out)


def report(directories: Iterable[str | Path], out: str | Path = "index.html") -> Path:
    """Write each episode directory's report.html and an index page `out` across them; returns `out`."""
    from tidyplan.report import write_index

    return write_index(list(directories), out)
