"""Place objects nobody rated into an arrangement's containers with the mixture of experts."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tidyplan.errors import InputError
from tidyplan.preferences.experts.expert import RECEPTACLE, Expert
from tidyplan.preferences.experts.mixture import MixtureOfExperts


@dataclass(frozen=True)
class Placement:
    """`assignment` {object: container or None}, per-object container `scores`, and `how` each was
    decided ("mixture", "similarity only", or why it could not be placed)."""

    assignment: dict[str, str | None]
    scores: dict[str, dict[str, float]]
    how: dict[str, str]
    weights: dict[str, float]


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


def place_new_objects(arrangement: dict[str, list[str]], new_objects, experts: list[Expert], *,
                      receptacle_weight: float = 0.3, confidence_threshold: float = 0.6,
                      min_similarity: float = 0.4, temperature: float = 0.5, pair_fallback: bool = True,
                      extra_ratings=None) -> Placement:
    """Put each new object into the container whose objects (and name) it is predicted to go with.

    A container's score is the mean mixture rating of the new object with the container's objects
    (the paper's method); with `pair_fallback`, a pair the mixture abstains on takes the confident
    experts' similarity instead. Beyond the paper, `receptacle_weight` blends in the similarity of
    the object to what the container's name says it holds ("fridge", "shoe rack"); a container with
    no objects is judged by its name alone. An object no expert can ground gets None and the reason.
    `extra_ratings` {(a, b): r} (e.g. collaborative predictions for known pairs) join the probes.
    Defaults were tuned on the dev household scenarios only (temperature 0.5, receptacle_weight
    0.3); the paper's method exactly is temperature=1, receptacle_weight=0, pair_fallback=False.
    """
    if not arrangement:
        raise InputError("the arrangement has no containers")
    new_objects = list(dict.fromkeys(new_objects))
    known = {o for objs in arrangement.values() for o in objs}
    probes = arrangement_probes(arrangement)
    if extra_ratings:
        probes.update(extra_ratings)
    names = [RECEPTACLE + c for c in arrangement]
    mixture = MixtureOfExperts(experts, confidence_threshold, min_similarity, temperature).fit(
        probes, new_objects + (names if receptacle_weight > 0 else []))
    assignment, scores, how = {}, {}, {}
    for o in new_objects:
        if o in known:
            c = next(c for c, objs in arrangement.items() if o in objs)
            assignment[o], scores[o], how[o] = c, {c: 1.0}, "already placed"
            continue
        pairs = [(o, m) for c in arrangement for m in arrangement[c]]
        pred = mixture.predict(pairs) if pairs else np.array([])
        method = "mixture"
        if pair_fallback and pairs:
            pred = np.where(np.isnan(pred), mixture.similarity(pairs), pred)
        elif pairs and np.all(np.isnan(pred)):
            pred, method = mixture.similarity(pairs), "similarity only"
        per = _container_means(arrangement, pred)
        if receptacle_weight > 0:
            by_name = dict(zip(arrangement, mixture.similarity([(o, n) for n in names])))
            per = {c: _blend(per[c], by_name[c], receptacle_weight) for c in arrangement}
        valid = {c: v for c, v in per.items() if not np.isnan(v)}
        scores[o] = valid
        if not valid:
            reasons = "; ".join(e.ground(o).reason for e in experts if not e.ground(o).found)
            assignment[o], how[o] = None, "no expert knows it: " + (reasons or "no experts")
            continue
        assignment[o] = max(valid, key=lambda c: (valid[c], c))
        how[o] = method
    weights = {e.name: float(w) for e, w in zip(experts, mixture.weights_)}
    return Placement(assignment, scores, how, weights)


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
