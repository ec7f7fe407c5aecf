"""Place objects nobody rated into an arrangement's containers with the mixture of experts."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tidyplan.errors import InputError
from tidyplan.preferences.blas import single_threaded_blas
from tidyplan.preferences.experts.expert import RECEPTACLE, Expert
from tidyplan.preferences.experts.mixture import MixtureOfExperts


# How `place_objects` decides: "learned" fits, per home, how much each expert's votes count
# (choice.py); "paper" is the paper's mixture exactly (w = exp(-e), threshold 0.6, mean rating per
# container); "mixture" is the paper's mixture with our earlier tuning (container names, fallbacks).
METHODS = ("learned", "paper", "mixture")
PAPER_SETTINGS = dict(confidence_threshold=0.6, receptacle_weight=0.0, pair_fallback=False, keep_best=False)


@dataclass(frozen=True)
class Placement:
    """`assignment` {object: container or None}, per-object container `scores`, and `how` each was
    decided ("mixture", "similarity only", or why it could not be placed). `confidence` {object:
    probability that its container is the right one, or None where the method gives none}, `source`
    {object: "arrangement", "collaborative model", "experts", "container sizes" or "none"} and
    `votes` {object: {voter: {"weights", "votes"}}} (learned method only) say why."""

    assignment: dict[str, str | None]
    scores: dict[str, dict[str, float]]
    how: dict[str, str]
    weights: dict[str, float]
    confidence: dict[str, float | None] = field(default_factory=dict)
    source: dict[str, str] = field(default_factory=dict)
    votes: dict[str, dict] = field(default_factory=dict)
    # the learned method's: the home's temperature (choice.fit_temperature, times choice.loo_shrink where
    # no container voter speaks; choice.FEW_TEMPERATURE in a home of few examples), and {object: what its
    # logits were divided by} (ContainerChooser.temperature: the home's, or for an object no voter knows
    # the one fitted to the examples, 1 in a home of few examples)
    temperature: float = 1.0
    temperatures: dict[str, float] = field(default_factory=dict)
    # the learned method's: {start: share} of the weights the home averaged (choice.mix_starts), how
    # many leave-one-out examples the home's placed objects gave (below choice.MIN_SHARE_EXAMPLES the
    # shares are equal), and how many objects the arrangement holds
    starts: dict[str, float] = field(default_factory=dict)
    examples: int = 0
    placed: int = 0


def arrangement_probes(arrangement: dict[str, list[str]]) -> dict[tuple[str, str], float]:
    """The paper's probe ratings of an observed arrangement: 1 for two objects in one container, 0 for
    different containers. Raises InputError for an object listed in two containers."""
    where: dict[str, str] = {}
    for c, objs in arrangement.items():
        for o in objs:
            if o in where:
                raise InputError(f"object {o!r} is in two containers: {where[o]!r} and {c!r}")
            where[o] = c
    items = sorted(where)
    return {(a, b): 1.0 if where[a] == where[b] else 0.0 for i, a in enumerate(items) for b in items[i + 1:]}


# min_similarity 0.4: floor on WUP (depths in edges, root 0: stricter than with root 1); confidence_threshold
# (paper 0.6, ours 0.8): floor on w = exp(-error), whose error comes from those WUP values.
def place_new_objects(arrangement: dict[str, list[str]], new_objects, experts: list[Expert], *,
                      receptacle_weight: float = 0.15, confidence_threshold: float = 0.8,
                      min_similarity: float = 0.4, temperature: float = 1.0, pair_fallback: bool = True,
                      keep_best: bool = True,
                      extra_ratings=None) -> Placement:
    """Put each new object into the container whose objects (and name) it is predicted to go with.

    A container's score is the mean mixture rating of the new object with the container's objects
    (the paper's method); with `pair_fallback`, a pair the mixture abstains on takes the confident
    experts' similarity instead. Beyond the paper, `receptacle_weight` blends in the similarity of
    the object to what the container's name says it holds ("fridge", "shoe rack"); a container with
    no objects is judged by its name alone. An object no expert can ground gets None and the reason.
    `extra_ratings` {(a, b): r} (e.g. collaborative predictions for known pairs) join the probes.
    Defaults were tuned on the dev household scenarios only (confidence_threshold 0.8 rather than
    the paper's 0.6, receptacle_weight 0.15, keep_best); the paper's method exactly is
    confidence_threshold=0.6, receptacle_weight=0, pair_fallback=False, keep_best=False.
    """
    if not arrangement:
        raise InputError("the arrangement has no containers")
    new_objects = list(dict.fromkeys(new_objects))
    known = {o for objs in arrangement.values() for o in objs}
    probes = arrangement_probes(arrangement)
    if extra_ratings:
        probes.update(extra_ratings)
    names = [RECEPTACLE + c for c in arrangement]
    extra = sorted(known) + new_objects + (names if receptacle_weight > 0 else [])
    mixture = MixtureOfExperts(experts, confidence_threshold, min_similarity, temperature, keep_best).fit(
        probes, extra, extra_pairs=[(o, n) for o in new_objects for n in names] if receptacle_weight > 0 else [])
    # Tie-breaker, used only among containers the mixture could not tell apart: the similarity of
    # any expert that knows the object. (The mixture at the paper's threshold as a middle level was
    # tried on the dev scenarios and placed worse.)
    levels = [("mixture", mixture)]
    assignment, scores, how = {}, {}, {}
    for o in new_objects:
        if o in known:
            c = next(c for c, objs in arrangement.items() if o in objs)
            assignment[o], scores[o], how[o] = c, {c: 1.0}, "already placed"
            continue
        pairs = [(o, m) for c in arrangement for m in arrangement[c]]
        candidates, decided, first = list(arrangement), None, None
        for label, mix in levels + [("similarity of low-confidence experts", None)]:
            per = (_container_scores(mix, experts, o, arrangement, pairs, names, receptacle_weight, pair_fallback)
                   if mix is not None else _similarity_scores(mixture, experts, o, arrangement, pairs))
            valid = {c: v for c, v in per.items() if not np.isnan(v) and c in candidates}
            if first is None and valid:
                first = valid
            if not valid:
                continue
            best = max(valid.values())
            candidates = [c for c in candidates if c in valid and valid[c] > best - 1e-9]
            decided = label
            if len(candidates) == 1:
                break
        scores[o] = first or {}
        if decided is None:
            reasons = "; ".join(e.ground(o).reason for e in experts if not e.ground(o).found and e.ground(o).reason)
            assignment[o], how[o] = None, "no expert knows it: " + (reasons or "no experts")
            continue
        assignment[o] = sorted(candidates)[0]
        how[o] = decided + (" (a tie: no container preferred, the first by name taken)" if len(candidates) > 1 else "")
    weights = {e.name: float(w) for e, w in zip(experts, mixture.weights_)}
    return Placement(assignment, scores, how, weights)


def _container_scores(mixture, experts, o, arrangement, pairs, names, receptacle_weight,
                      pair_fallback) -> dict[str, float]:
    # similarities weighted by confidence; with no confidence at all (no example pairs to learn
    # from, e.g. only empty containers) every expert that knows the object counts the same
    weights = mixture.mixing_weights_ if mixture.mixing_weights_.any() else _knows(experts, o)
    pred = mixture.predict(pairs) if pairs else np.array([])
    if pair_fallback and pairs:
        pred = np.where(np.isnan(pred), mixture.similarity(pairs, weights), pred)
    elif pairs and np.all(np.isnan(pred)):
        pred = mixture.similarity(pairs, weights)
    per = _container_means(arrangement, pred)
    if receptacle_weight > 0:
        by_name = dict(zip(arrangement, mixture.similarity([(o, n) for n in names], weights)))
        per = {c: _blend(per[c], by_name[c], receptacle_weight) for c in arrangement}
    return per


def _similarity_scores(mixture, experts, o, arrangement, pairs) -> dict[str, float]:
    # Any expert that knows the object, confident or not; an attribute expert's default node for
    # names it does not know is no knowledge.
    if not pairs:
        return {c: np.nan for c in arrangement}
    return _container_means(arrangement, mixture.similarity(pairs, _knows(experts, o)))


def _knows(experts, o) -> np.ndarray:
    from tidyplan.preferences.experts.choice import knows

    return np.array([float(knows(e, o)) for e in experts])


def _blend(by_objects: float, by_name: float, beta: float) -> float:
    if np.isnan(by_name):
        return by_objects
    if np.isnan(by_objects):
        return by_name
    return (1 - beta) * by_objects + beta * by_name


def _container_means(arrangement, values) -> dict[str, float]:
    out, k = {}, 0
    for c, objs in arrangement.items():
        vals = np.asarray(values[k:k + len(objs)], dtype=float)
        k += len(objs)
        out[c] = float(np.nanmean(vals)) if np.any(~np.isnan(vals)) else np.nan
    return out


def place_objects(arrangement: dict[str, list[str]], objects, experts: list, model=None, *,
                  method: str = "learned", min_confidence: float = 0.0, prior=None, container_voters=(),
                  **kwargs) -> Placement:
    """Place `objects` into the arrangement's containers, which stay as they are.

    `method` (METHODS): "learned" (default) scores every container with each expert, the
    collaborative `model` (where it knows the pairs) and the containers' sizes, weighted as fitted on
    this arrangement by leave-one-out (`choice.ContainerChooser`, shrunk towards `prior`), plus the
    `container_voters`' logits (crowd.CrowdVoter: what crowds call a tidy place for the object, by
    container name); "paper" and "mixture" are the paper's mixture of experts (`place_mixture`),
    which container voters do not join. With `min_confidence` > 0, an
    object whose container is less likely than that comes back as None with the reason.
    Raises InputError for an unknown method or an empty arrangement.
    """
    if method not in METHODS:
        raise InputError(f"unknown placement method {method!r}; choose from {', '.join(METHODS)}")
    if not 0.0 <= min_confidence <= 1.0 or min_confidence != min_confidence:
        raise InputError(f"the minimum confidence must be within 0..1, got {min_confidence}")
    if not arrangement:
        raise InputError("the arrangement has no containers")
    with single_threaded_blas():  # small products only (see tidyplan.preferences.blas)
        if method == "learned":
            placement = place_learned(arrangement, objects, experts, model, prior=prior,
                                      container_voters=container_voters)
        else:
            settings = {**(PAPER_SETTINGS if method == "paper" else {}), **kwargs}
            placement = place_mixture(arrangement, objects, experts, model, **settings)
    if min_confidence > 0:
        for o, p in placement.confidence.items():
            if placement.assignment[o] is not None and p is not None and p < min_confidence:
                placement.assignment[o] = None
                placement.how[o] = f"confidence {p:.2f} is below the minimum {min_confidence:g} ({placement.how[o]})"
    return placement


def place_learned(arrangement: dict[str, list[str]], objects, experts: list, model=None, *, prior=None,
                  container_voters=()) -> Placement:
    """The learned method of `place_objects` (see there)."""
    from tidyplan.preferences.experts.choice import ContainerChooser, default_prior

    objects = list(dict.fromkeys(objects))
    where = {o: c for c, objs in arrangement.items() for o in objs}
    voters = list(experts)
    if model is not None:
        from tidyplan.preferences.experts.collaborative import CollaborativeVoter

        voters.append(CollaborativeVoter(model, arrangement_probes(arrangement)))
    new = [o for o in objects if o not in where]
    chooser = ContainerChooser(prior or default_prior()).fit(arrangement, voters, new, container_voters)
    out = Placement({}, {}, {}, {n: float(w) for n, w in zip(chooser.feature_names_, chooser.weights_)},
                    temperature=chooser.temperature_, starts=chooser.starts_, examples=chooser.n_examples_,
                    placed=len(where))
    for o in objects:
        if o in where:
            out.assignment[o], out.scores[o], out.how[o] = where[o], {where[o]: 1.0}, "already placed"
            out.confidence[o], out.source[o] = 1.0, "arrangement"
            continue
        probs = chooser.probabilities(o)
        out.temperatures[o] = chooser.temperature(o)
        best = max(probs, key=lambda c: (probs[c], -list(probs).index(c)))
        votes = chooser.explain(o)
        knowing = [v for v in [*voters, *container_voters] if votes[v.name]["knows"]]
        out.assignment[o], out.scores[o], out.confidence[o], out.votes[o] = best, probs, probs[best], votes
        cf = model is not None and votes[voters[-1].name]["knows"]
        if knowing:
            out.source[o] = ("collaborative model and experts" if cf and len(knowing) > 1 else
                             "collaborative model" if cf else "experts")
            out.how[o] = f"learned weights over {', '.join(v.name for v in knowing)} and container sizes"
        else:
            out.source[o] = "container sizes"
            out.how[o] = "no expert knows it: the container sizes alone (" + "; ".join(
                r for v in voters if (r := v.ground(o).reason)) + ")"
    return out


def place_mixture(arrangement: dict[str, list[str]], objects, experts: list[Expert], model=None,
                  **kwargs) -> Placement:
    """Place `objects` with a collaborative `model` where it knows them and the experts where not.

    Without a model every object goes through `place_new_objects` (the arrangement's probes and the
    experts). With one, as in the paper, the model first predicts the user's ratings of the pairs it
    knows (from the arrangement's probes); objects it knows are placed by those ratings
    (`grouping.place`, the experts standing in for pairs nobody rated), and objects nobody rated
    by the experts, who then also learn from the model's predictions.
    """
    from tidyplan.preferences.grouping import place as cf_place
    from tidyplan.preferences.ratings import pair_key

    objects = list(dict.fromkeys(objects))
    if model is None:
        return place_new_objects(arrangement, objects, experts, **kwargs)
    probes = arrangement_probes(arrangement)
    seen = [o for objs in arrangement.values() for o in objs]
    known_objects = set(model.objects_)
    rated = [o for o in objects if o in known_objects]
    unrated = [o for o in objects if o not in known_objects]
    rating = model.rating_function(probes)
    everything = sorted(set(seen) | set(rated))
    cf = {}
    for i, a in enumerate(everything):
        for b in everything[i + 1:]:
            key = pair_key(a, b)
            if key not in probes and model.knows(key):
                cf[key] = rating(a, b)
    assignment, scores, how, weights = {}, {}, {}, {}
    if unrated:
        if not experts:
            from tidyplan.errors import UnknownObjectError
            raise UnknownObjectError(f"nobody rated {', '.join(map(repr, unrated))} and no experts were given")
        placed = place_new_objects(arrangement, unrated, experts, extra_ratings=cf, **kwargs)
        assignment.update(placed.assignment)
        scores.update(placed.scores)
        how.update({o: h + " (with collaborative ratings)" for o, h in placed.how.items()})
        weights = placed.weights
    if rated:
        mixture = None
        if experts:
            mixture = MixtureOfExperts(experts, kwargs.get("confidence_threshold", 0.8),
                                       kwargs.get("min_similarity", 0.4),
                                       keep_best=True).fit({**probes, **cf}, sorted(set(seen) | set(objects)))

        def fallback(a, b):
            # a pair nobody rated, between objects the model knows separately: the experts' view
            if mixture is None:
                return 0.0
            v = mixture.predict([(a, b)])[0]
            if np.isnan(v):
                v = mixture.similarity([(a, b)])[0]
            return 0.0 if np.isnan(v) else float(v)

        rating_fb = model.rating_function(probes, fallback=fallback)
        todo = [o for o in rated if o not in set(seen)]
        for o, c in cf_place(todo, arrangement, rating_fb).items():
            assignment[o], how[o] = c, "collaborative model"
            scores[o] = {}
        for o in rated:
            if o in set(seen):
                c = next(c for c, objs in arrangement.items() if o in objs)
                assignment[o], scores[o], how[o] = c, {c: 1.0}, "already placed"
    ordered = {o: assignment[o] for o in objects}
    return Placement(ordered, {o: scores.get(o, {}) for o in objects}, {o: how[o] for o in objects}, weights)
